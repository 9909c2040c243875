#!/usr/bin/env bash
# Builds the request parser's libFuzzer target with clang (build-fuzz/) and fuzzes it for
# SECONDS (default 60), starting from tests/fuzz/corpus (copied: the repository's corpus
# stays as it is). A crash leaves its input in build-fuzz/ and exits non-zero.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
seconds="${1:-60}"
eros_install_packages
eros_install_packages clang libclang-rt-14-dev
dir="$EROS_ROOT/build-fuzz"
CXX=clang++ cmake -S "$EROS_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEROS_FUZZ=ON -DEROS_BUILD_TESTS=OFF >/dev/null
cmake --build "$dir" --target fuzz_request_parser -j "$(nproc)"
rm -rf "$dir/corpus"
cp -r "$EROS_ROOT/tests/fuzz/corpus" "$dir/corpus"
cd "$dir"
./evaluator/server/fuzz_request_parser -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -dict="$EROS_ROOT/tests/fuzz/request.dict" -print_final_stats=1 corpus
