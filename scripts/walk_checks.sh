#!/usr/bin/env bash
# The walking acceptance runs: the default genome for 9 s and 30 s, at ground friction
# 0.8 and 1.2, with the physics step halved and quartered, and under the converged
# reference (results/physics/reference.json) at friction 0.8, 1.0 and 1.2. One Markdown
# table row per run.
#   scripts/walk_checks.sh [EROS]     (default: $EROS, else build/eros)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
eros_usage "$0" "$@"
eros="${1:-${EROS:-$EROS_ROOT/build/eros}}"
run() {
  local label="$1"
  shift
  "$eros" eval "$@" | /usr/bin/python3 -c "
import json, sys
d = json.load(sys.stdin)
print(f\"| $label | {d['distance_m']:.3f} | {d['lateral_drift_m']:+.3f} | {d['fell']} | {d['fitness']['total']:.4f} | {d['wall_ms']:.0f} |\")"
}
echo "| run | distance (m) | lateral drift (m) | fell | fitness | wall ms |"
echo "|---|---|---|---|---|---|"
reference="$EROS_ROOT/results/physics/reference.json"
run "default, 9 s, 4 ms step"
run "30 s" --seconds 30
run "friction 0.8" --friction 0.8
run "friction 1.2" --friction 1.2
run "physics step halved (2 ms)" --physics-step 0.002
run "physics step quartered (1 ms)" --physics-step 0.001
run "reference (0.5 ms, converged)" --settings "@$reference"
run "reference, friction 0.8" --settings "@$reference" --friction 0.8
run "reference, friction 1.2" --settings "@$reference" --friction 1.2
