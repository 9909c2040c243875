#!/usr/bin/python3
"""scripts/battery.py: eros.experiments.battery run from this checkout (installed with pip: eros-battery)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.battery import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
