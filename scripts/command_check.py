#!/usr/bin/python3
"""scripts/command_check.py: eros.experiments.command_check run from this checkout (installed with pip: eros-command-check)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.command_check import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
