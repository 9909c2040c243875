#!/usr/bin/env bash
# Installs what is missing, builds eros (Release) and runs the main job on its defaults:
# the paper's evolution (SSGA, population 16, 500 generations, 9 s episodes, seed 1).
# Writes results/raw/evolution.jsonl (events), its checkpoint, and results/raw/fig8.png.
# An unfinished evolution there (killed, interrupted) is resumed instead of restarted; a
# finished one is kept under a dated name.
# Extra arguments go to `eros evolve` for a new evolution (e.g. --seed 3 --runs 5).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
eros_install_packages
eros_build "$EROS_ROOT/build" -DCMAKE_BUILD_TYPE=Release >&2
out="$EROS_ROOT/results/raw/evolution.jsonl"
mkdir -p "$(dirname "$out")"
if [ $# -eq 0 ] && [ -f "$out.checkpoint.json" ] && ! tail -n 1 "$out" | grep -q '"status":"finished"'; then
  echo "eros: resuming the unfinished evolution in $out" >&2
  echo "eros: watch it live with /usr/bin/python3 scripts/dashboard.py $out (then open http://127.0.0.1:8765)" >&2
  "$EROS_ROOT/build/eros" evolve --resume "$out"
else
  if [ -f "$out" ]; then  # a finished (or foreign) evolution: keep it under a dated name
    kept="${out%.jsonl}-$(date -u +%Y%m%dT%H%M%SZ).jsonl"
    mv "$out" "$kept"
    [ -f "$out.checkpoint.json" ] && mv "$out.checkpoint.json" "$kept.checkpoint.json"
    echo "eros: kept the previous evolution as $kept" >&2
  fi
  echo "eros: watch it live with /usr/bin/python3 scripts/dashboard.py $out (then open http://127.0.0.1:8765)" >&2
  "$EROS_ROOT/build/eros" evolve --out "$out" "$@"
fi
/usr/bin/python3 "$EROS_ROOT/scripts/plot_fitness.py" "$out" --out "$EROS_ROOT/results/raw/fig8.png"
tail -n 1 "$out"
