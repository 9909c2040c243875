#!/usr/bin/python3
"""scripts/gait_metrics.py: eros.plots.gait_metrics run from this checkout (installed with pip: eros-gait-metrics)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.plots.gait_metrics import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
