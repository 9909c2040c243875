#!/usr/bin/env bash
# Installs what is missing, builds eros (Release) and runs the with/without-SLS experiment
# (Figs. 9–11) into results/sls/; arguments go to scripts/sls_experiment.py (--seeds,
# --genome, --out, --jobs).
#   scripts/sls_experiment.sh [--seeds 20]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
if [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then  # this script's usage, then the experiment's options
  sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"
  echo
  exec /usr/bin/python3 "$EROS_ROOT/scripts/sls_experiment.py" --help
fi
eros_install_packages
eros_build "$EROS_ROOT/build" -DCMAKE_BUILD_TYPE=Release >&2
exec /usr/bin/python3 "$EROS_ROOT/scripts/sls_experiment.py" --eros "$EROS_ROOT/build/eros" "$@"
