#!/usr/bin/python3
"""scripts/sls_experiment.py: eros.experiments.sls_experiment run from this checkout (installed with pip: eros-sls-experiment)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.sls_experiment import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
