#!/usr/bin/python3
"""scripts/algorithm_race.py: eros.reports.algorithm_race run from this checkout (installed with pip: eros-algorithm-race)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.reports.algorithm_race import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
