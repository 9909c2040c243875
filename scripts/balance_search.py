#!/usr/bin/python3
"""scripts/balance_search.py: eros.experiments.balance_search run from this checkout (installed with pip: eros-balance-search)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.balance_search import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
