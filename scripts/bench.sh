#!/usr/bin/env bash
# Builds eros against Bullet's double and float builds and runs `eros bench` from each,
# alternating, ROUNDS times (default 5), so that both see the same machine load.
# Writes one JSON line per run to OUT (default results/bench-precision.jsonl) and prints
# the median of each figure per precision.
#   scripts/bench.sh [ROUNDS] [OUT]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
rounds="${1:-5}"
out="${2:-$EROS_ROOT/results/bench-precision.jsonl}"
eros_install_packages
eros_build "$EROS_ROOT/build" -DCMAKE_BUILD_TYPE=Release -DEROS_DOUBLE_PRECISION=ON >&2
eros_build "$EROS_ROOT/build-float" -DCMAKE_BUILD_TYPE=Release -DEROS_DOUBLE_PRECISION=OFF -DEROS_BUILD_TESTS=OFF >&2
: > "$out"
for ((i = 1; i <= rounds; i++)); do
  echo "round $i/$rounds" >&2
  "$EROS_ROOT/build/eros" bench --repeats 3 >> "$out"
  "$EROS_ROOT/build-float/eros" bench --repeats 3 >> "$out"
done
/usr/bin/python3 "$EROS_ROOT/scripts/bench_summary.py" "$out"
