#!/usr/bin/python3
"""scripts/animate.py: eros.viewer.animate run from this checkout (installed with pip: eros-animate)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.viewer.animate import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
