#!/usr/bin/env bash
# Installs the build into a fresh prefix and runs the installed binary from elsewhere: it
# must find its model under PREFIX/share/eros and walk as the build tree's binary does.
#   tests/scripts/install_check.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/lib.sh"
eros_usage "$0" "$@"
build="$(cd "$1" && pwd)"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
test -x "$prefix/bin/eros" && test -f "$prefix/share/eros/eros.urdf"
cd /
installed="$("$prefix/bin/eros" eval --seconds 1)"
built="$("$build/eros" eval --seconds 1)"
# Same walk, apart from the wall-clock field.
strip() { sed -E 's/"wall_ms":[0-9.e+-]+//'; }
if [ "$(strip <<<"$installed")" != "$(strip <<<"$built")" ]; then
  echo "install_check: the installed binary walks differently" >&2
  echo "installed: $installed" >&2
  echo "built:     $built" >&2
  exit 1
fi
echo "install_check: $prefix/bin/eros found its model and walks as the build does"
