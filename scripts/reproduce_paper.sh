#!/usr/bin/env bash
# Reproduces, from scratch, every figure of the paper's experiments that we can (Figs. 8-13)
# and results/REPORT.md, each claim of the paper against our numbers over seeds:
#   1. the paper's evolution on five seeds (eros evolve --runs 5 --seed 1): Fig. 8,
#      fig8_5seeds.png and evolution_5seeds.json;
#   2. the with/without-SLS experiment on its best (scripts/sls_experiment.py, 20 seeds):
#      Figs. 9-11 in sls/;
#   3. the paper's best individual walking (eros eval --trace): Fig. 12 (default_walk/cpg.png),
#      Fig. 13 (default_walk/strip.png, walk.gif, replay.html), default_walk.json, its gait;
#   4. REPORT.md (scripts/paper_report.py), with how long each step took.
# About 3 to 4 minutes on 2 cores after the build. Installs what is missing and builds eros
# (Release) first.
#   scripts/reproduce_paper.sh [--out DIR] [--quick] [--eros BINARY]
# --out: where it all goes (default results/; events and traces in DIR/raw/). --quick: two
# seeds of 60 generations and 10 SLS seeds, to check the pipeline in a minute (the report
# says so). --eros: use this binary and build nothing.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"

out="$EROS_ROOT/results"
eros=""
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a folder}"; shift 2 ;;
    --eros) eros="${2:?--eros needs a binary}"; shift 2 ;;
    --quick) quick=1; shift ;;
    *) echo "reproduce_paper: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ "$quick" -eq 1 ] && [ "$out" = "$EROS_ROOT/results" ]; then
  echo "reproduce_paper: --quick needs --out DIR (it would replace the full results in results/)" >&2
  exit 2
fi
if [ -z "$eros" ]; then
  eros_install_packages
  eros_build "$EROS_ROOT/build" -DCMAKE_BUILD_TYPE=Release >&2
  eros="$EROS_ROOT/build/eros"
fi
[ -x "$eros" ] || { echo "reproduce_paper: '$eros' is not an executable eros" >&2; exit 2; }
py=/usr/bin/python3
scripts="$EROS_ROOT/scripts"
mkdir -p "$out/raw" "$out/sls" "$out/default_walk"
timings="$out/raw/reproduce_timings.json"
echo "{}" > "$timings"
stage() {  # stage NAME COMMAND...: runs it, and records its wall time in $timings
  local name="$1"
  shift
  echo "reproduce_paper: $name" >&2
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  $py -c "import json, sys; t = json.load(open(sys.argv[1])); t[sys.argv[2]] = float(sys.argv[4]) - float(sys.argv[3]); json.dump(t, open(sys.argv[1], 'w'))" \
    "$timings" "$name" "$start" "$end"
}

if [ "$quick" -eq 1 ]; then
  evolve_args=(--runs 2 --seed 1 --generations 60)
  sls_seeds=10
else
  evolve_args=(--runs 5 --seed 1)
  sls_seeds=20
fi
events="$out/raw/paper5.jsonl"
stage "evolution" "$eros" evolve "${evolve_args[@]}" --out "$events" --overwrite --progress-every 60
$py "$scripts/evolution_summary.py" "$events" --json "$out/evolution_5seeds.json" > "$out/raw/evolution_5seeds_table.md"
$py "$scripts/plot_fitness.py" "$events" --out "$out/fig8_5seeds.png"

stage "SLS experiment" $py "$scripts/sls_experiment.py" --eros "$eros" --evolution "$out/evolution_5seeds.json" \
  --seeds "$sls_seeds" --out "$out/sls" > /dev/null

trace="$out/raw/paper_best.trace"
walk() {
  "$eros" eval --trace "$trace" > "$out/default_walk.json"
  $py "$scripts/plot_episode.py" "$trace" --out "$out/default_walk" > /dev/null
  $py "$scripts/gait_metrics.py" "$trace" > "$out/default_walk_gait.json"
  $py "$scripts/replay.py" "$trace" --out "$out/default_walk/replay.html" --title "The paper's best individual"
  $py "$scripts/animate.py" "$trace" --out "$out/default_walk/walk.gif" --from 3 --to 6
}
stage "the paper's best walking" walk

$py "$scripts/paper_report.py" --evolution "$events" --sls "$out/sls/summary.json" --trace "$trace" \
  --timings "$timings" --out "$out/REPORT.md"
[ "$quick" -eq 0 ] || printf '\n(--quick: two seeds of 60 generations and %d SLS seeds, not the paper'"'"'s settings.)\n' \
  "$sls_seeds" >> "$out/REPORT.md"
echo "reproduce_paper: $out/REPORT.md" >&2
