#!/usr/bin/python3
"""scripts/plot_fitness.py: eros.plots.fitness run from this checkout (installed with pip: eros-plot-fitness)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.plots.fitness import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
