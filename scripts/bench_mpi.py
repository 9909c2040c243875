#!/usr/bin/python3
"""scripts/bench_mpi.py: eros.experiments.bench_mpi run from this checkout (installed with pip: eros-bench-mpi)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from eros.experiments.bench_mpi import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
