#!/usr/bin/python3
"""scripts/soak_evolve.py: eros.experiments.soak_evolve run from this checkout (installed with pip: eros-soak-evolve)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.soak_evolve import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
