#!/usr/bin/python3
"""scripts/landscape.py: eros.experiments.landscape run from this checkout (installed with pip: eros-landscape)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.landscape import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
