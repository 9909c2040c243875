#!/usr/bin/env bash
# Installs what is missing, builds eros (Release) and runs the with/without-SLS experiment
# (Figs. 9–11) into results/sls/; arguments go to scripts/sls_experiment.py (--seeds,
# --genome, --out, --jobs).
#   scripts/sls_experiment.sh [--seeds 20]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_install_packages
eros_build "$EROS_ROOT/build" -DCMAKE_BUILD_TYPE=Release >&2
exec /usr/bin/python3 "$EROS_ROOT/scripts/sls_experiment.py" --eros "$EROS_ROOT/build/eros" "$@"
