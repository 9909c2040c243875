#!/usr/bin/env bash
# Installs what is missing, builds eros (Release) and runs the main job on its defaults.
# For now the main job is `eros stand`: the EROS body holding its standing posture.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_install_packages
eros_build "$EROS_ROOT/build" -DCMAKE_BUILD_TYPE=Release >&2
"$EROS_ROOT/build/eros" stand "$@"
