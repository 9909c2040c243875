#!/usr/bin/python3
"""scripts/replay.py: eros.viewer.replay run from this checkout (installed with pip: eros-replay)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.viewer.replay import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
