#!/usr/bin/python3
"""scripts/soak_server.py: eros.experiments.soak_server run from this checkout (installed with pip: eros-soak-server)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.soak_server import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
