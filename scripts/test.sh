#!/usr/bin/env bash
# Installs what is missing, builds eros with its tests (Release) and runs every test.
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/
#   scripts/test.sh --tsan       ThreadSanitizer build in build-tsan/ of the tests that use threads
#                                (the pool, the server and its transports, evolutions on threads,
#                                the remote workers); any report fails
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
eros_install_packages "${EROS_PACKAGES[@]}" "${EROS_TEST_PACKAGES[@]}"
if [ "${1:-}" = "--tsan" ]; then
  dir="$EROS_ROOT/build-tsan"
  cmake -S "$EROS_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEROS_TSAN=ON -DEROS_SANITIZE=OFF >/dev/null
  cmake --build "$dir" --target eros_tests -j "$(nproc)"
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  exec "$dir/tests/eros_tests" -# --warn NoTests --order decl \
    "[#pool_test],[#server_test],[#transport_test],[#evolution_test],[#trials_test],[#extra_genes_test],[#cmaes_evolution_test],[#remote_workers_test]"
fi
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
