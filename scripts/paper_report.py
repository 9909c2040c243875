#!/usr/bin/python3
"""scripts/paper_report.py: eros.reports.paper_report run from this checkout (installed with pip: eros-paper-report)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.reports.paper_report import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
