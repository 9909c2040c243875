#!/usr/bin/env bash
# What an eros binary does, written to files without its timings, so that two builds (before
# and after a restructuring) can be compared byte for byte with `diff -r`: eval on the
# default walk and under every physics flag, on rough ground with a push, with the SLS, of
# a genome file, with a trace; bad flags' messages; the settings list; stand; model; a short
# evolution's events and checkpoint (the SSGA, 2 runs, 2 threads); the server's
# answers to good and bad requests; every verb's --help.
#   scripts/behaviour_snapshot.sh EROS OUT_DIR
#   e.g.  scripts/behaviour_snapshot.sh old/eros /tmp/before
#         scripts/behaviour_snapshot.sh build/eros /tmp/after && diff -r /tmp/before /tmp/after
set -uo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
if [ $# -ne 2 ] || [ ! -x "$1" ]; then
  echo "usage: $0 EROS OUT_DIR (EROS: an eros binary)" >&2
  exit 2
fi
eros="$1"
out="$2"
results="$EROS_ROOT/results"
mkdir -p "$out" && rm -f "$out"/*
# Timing fields, the build's commit and the start time differ between any two runs.
untimed() {
  /usr/bin/python3 -c '
import json, sys
TIMING = {"wall_ms", "wall_s", "elapsed_s", "evaluations_per_s", "started_utc", "commit"}
def strip(v):
    if isinstance(v, dict): return {k: strip(x) for k, x in v.items() if k not in TIMING}
    if isinstance(v, list): return [strip(x) for x in v]
    return v
for line in sys.stdin:
    try: print(json.dumps(strip(json.loads(line)), sort_keys=True))
    except ValueError: print(line, end="")
'
}
n=0
eval_case() {
  n=$((n + 1))
  "$eros" eval "$@" 2>"$out/eval$n.err" | untimed >"$out/eval$n.json"
  echo "exit ${PIPESTATUS[0]}" >>"$out/eval$n.json"
}
eval_case
eval_case --seconds 3 --friction 0.8
eval_case --seconds 3 --physics-step 0.002
eval_case --seconds 2 --solver sequential_impulse --servo motor
eval_case --seconds 2 --settings "@$results/physics/reference.json"
eval_case --seconds 4 --sls on
eval_case --seconds 3 --settings '{"terrain":{"roughness_m":0.01,"cell_m":0.05,"seed":3},"disturbance":{"push_count":1,"push_force_n":4,"push_start_s":1.5}}'
eval_case --genome "@$results/robust/balance/robust_ssga_timing_best.json" --seconds 3
eval_case --seconds 2 --trace "$out/trace.jsonl"
eval_case --solver bogus
eval_case --servo bogus
eval_case --physics-step -1
eval_case --friction x
eval_case --solver-iterations 2.5
eval_case --list-settings
"$eros" eval --list-settings=markdown >"$out/settings.md"
"$eros" stand --seconds 2 2>&1 | untimed >"$out/stand.json"
"$eros" stand --servo pd --seconds 1 2>&1 | untimed >"$out/stand_pd.json"
"$eros" model | untimed >"$out/model.json"
echo '{"episode":{"seconds":1}}' >"$out/evolve_config.json"
"$eros" evolve --seed 7 --generations 3 --population 6 --offspring 2 --runs 2 --threads 2 --quiet \
  --config "$out/evolve_config.json" --out "$out/evolve.jsonl" --overwrite 2>"$out/evolve.err"
untimed <"$out/evolve.jsonl" >"$out/evolve_events.json"
# The checkpoint without what fingerprints the (timed) events file.
/usr/bin/python3 -c '
import json, sys
checkpoint = json.load(open(sys.argv[1]))
for key in ("checksum", "events_bytes", "events_fnv1a"): checkpoint.pop(key)
print(json.dumps(checkpoint, sort_keys=True))' "$out/evolve.jsonl.checkpoint.json" >"$out/evolve_checkpoint.json"
rm -f "$out/evolve.jsonl" "$out/evolve.jsonl.checkpoint.json"
# The server's answers, sorted: two threads finish in either order.
printf '%s\n' \
  '{"type":"evaluate","id":1,"genomes":[[1.546,1.23,1.901,1.676,2.158,1.39,1.12],[1.2,2.4,1.7,1.1,2.0,1.5,1.9]],"settings":{"seconds":1}}' \
  '{"type":"evaluate","id":2,"genomes":[[1,2]]}' 'not json' \
  '{"type":"evaluate","id":3,"genomes":[[1.5,1.5,1.5,1.5,1.5,1.5,1.5]],"settings":{"seconds":1.5,"sls":true}}' \
  '{"type":"evaluate","id":4,"genomes":[[1.5,1.5,1.5,1.5,1.5,1.5,1.5]],"settings":{"episode":{"servos":{"mode":"torque"}}}}' |
  "$eros" serve --threads 2 2>"$out/serve.err" | untimed | sort >"$out/serve.json"
for verb in model stand eval evolve serve bench; do "$eros" "$verb" --help >"$out/help_$verb.txt" 2>&1; done
# Where each binary finds its model is not behaviour.
sed -i 's#[^" ]*/share/eros/eros.urdf#URDF#g' "$out"/*
echo "$out: $(ls "$out" | wc -l) files"
