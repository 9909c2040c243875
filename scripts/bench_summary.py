#!/usr/bin/python3
"""scripts/bench_summary.py: eros.reports.bench_summary run from this checkout (installed with pip: eros-bench-summary)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.reports.bench_summary import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
