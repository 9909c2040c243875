#!/usr/bin/python3
"""scripts/robustness.py: eros.experiments.robustness run from this checkout (installed with pip: eros-robustness)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.robustness import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
