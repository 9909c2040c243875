#!/usr/bin/env bash
# Installs what is missing, builds eros with its tests (Release) and runs every test.
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
eros_install_packages "${EROS_PACKAGES[@]}" "${EROS_TEST_PACKAGES[@]}"
if [ "${1:-}" = "--sanitize" ]; then
  dir="$EROS_ROOT/build-sanitize"
  eros_build "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEROS_SANITIZE=ON
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  dir="$EROS_ROOT/build"
  eros_build "$dir" -DCMAKE_BUILD_TYPE=Release -DEROS_SANITIZE=OFF
fi
cd "$dir"
ctest --output-on-failure -j "$(nproc)"
