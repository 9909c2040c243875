#!/usr/bin/python3
"""scripts/terrain_survey.py: eros.experiments.terrain_survey run from this checkout (installed with pip: eros-terrain-survey)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.terrain_survey import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
