#!/usr/bin/python3
"""scripts/physics_agreement.py: eros.experiments.physics_agreement run from this checkout (installed with pip: eros-physics-agreement)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.physics_agreement import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
