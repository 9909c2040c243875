#!/usr/bin/python3
"""scripts/plot_episode.py: eros.plots.episode run from this checkout (installed with pip: eros-plot-episode)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.plots.episode import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
