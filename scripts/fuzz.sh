#!/usr/bin/env bash
# Builds the libFuzzer targets of the readers of outside input with clang (build-fuzz/) and
# fuzzes each for SECONDS (default 60), starting from its corpus in tests/fuzz/corpus/NAME
# (copied: the repository's corpus stays as it is): the server's requests (request_parser),
# episode settings (settings), evolve configs (config), checkpoints (checkpoint), genome and
# events files of `eval --from` and `evolve --resume` (genome_source); and, in Python, the
# viewer's trace reader (trace: tests/fuzz/trace_reader_fuzz.py, no libFuzzer). A crash, leak
# or hang leaves its input in build-fuzz/ and exits non-zero. Each target's last line of
# statistics (runs, corpus) is printed.
#   scripts/fuzz.sh [SECONDS] [NAME...]       (default: every target)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(request_parser settings config checkpoint genome_source trace)
build=()  # each libFuzzer target and its replay_NAME (tests/fuzz/replay_main.cpp), so both stay built
for name in "${targets[@]}"; do [ "$name" = trace ] || build+=(--target "fuzz_$name" --target "replay_$name"); done
eros_install_packages
eros_install_packages clang libclang-rt-14-dev
dir="$EROS_ROOT/build-fuzz"
CXX=clang++ cmake -S "$EROS_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEROS_FUZZ=ON -DEROS_BUILD_TESTS=OFF >/dev/null
[ ${#build[@]} -eq 0 ] || cmake --build "$dir" "${build[@]}" -j "$(nproc)"
cd "$dir"
for name in "${targets[@]}"; do
  if [ "$name" = trace ]; then
    echo "fuzz: trace for ${seconds} s"
    /usr/bin/python3 "$EROS_ROOT/tests/fuzz/trace_reader_fuzz.py" --seconds "$seconds" --workers "$(nproc)" \
      --findings "$dir/trace-findings" || { echo "fuzz: trace found a failure; its input is in $dir/trace-findings" >&2; exit 1; }
    continue
  fi
  dict="$EROS_ROOT/tests/fuzz/readers.dict"
  [ "$name" = request_parser ] && dict="$EROS_ROOT/tests/fuzz/request.dict"
  rm -rf "corpus/$name"
  mkdir -p corpus
  cp -r "$EROS_ROOT/tests/fuzz/corpus/$name" "corpus/$name"
  echo "fuzz: $name for ${seconds} s"
  ./fuzz/"fuzz_$name" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
    -dict="$dict" -print_final_stats=1 "corpus/$name" 2>"fuzz_$name.log" || {
    tail -40 "fuzz_$name.log" >&2
    echo "fuzz: $name found a failure; its input is in $dir" >&2
    exit 1
  }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "fuzz_$name.log" | tr '\n' ' '
  echo "corpus: $(ls "corpus/$name" | wc -l) inputs"
done
