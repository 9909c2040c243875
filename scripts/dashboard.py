#!/usr/bin/python3
"""scripts/dashboard.py: eros.viewer.dashboard.app run from this checkout (installed with pip: eros-dashboard)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.viewer.dashboard.app import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
