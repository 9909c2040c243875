#!/usr/bin/python3
"""scripts/sweep.py: eros.experiments.sweep run from this checkout (installed with pip: eros-sweep)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.sweep import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
