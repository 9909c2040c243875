#!/usr/bin/python3
"""scripts/evolution_summary.py: eros.reports.evolution_summary run from this checkout (installed with pip: eros-evolution-summary)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.reports.evolution_summary import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
