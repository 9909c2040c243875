#!/usr/bin/python3
"""scripts/sls_strength.py: eros.experiments.sls_strength run from this checkout (installed with pip: eros-sls-strength)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.sls_strength import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
