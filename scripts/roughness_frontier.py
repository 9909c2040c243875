#!/usr/bin/python3
"""scripts/roughness_frontier.py: eros.experiments.roughness_frontier run from this checkout (installed with pip: eros-roughness-frontier)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.roughness_frontier import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
