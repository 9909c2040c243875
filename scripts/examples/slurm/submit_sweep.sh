#!/usr/bin/env bash
# Submits a sweep as a Slurm job array (one task per point, sweep_array.sbatch) and, once
# every task has ended, a job that writes the summary (summary.csv, .json, .png; its log
# is OUT_DIR/summary-JOBID.log).
#
#   scripts/examples/slurm/submit_sweep.sh SPEC.json OUT_DIR [SBATCH FLAGS...]
set -euo pipefail
case "${1:-}" in -h | --help | "") sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0" | sed '/^!/d'; exit 0 ;; esac
spec="$1" out="$2"
shift 2
here="$(dirname "$0")"
count="$(/usr/bin/python3 scripts/sweep.py "$spec" --count)"
mkdir -p "$out"
array="$(SPEC="$spec" OUT="$out" sbatch --parsable --array="0-$((count - 1))" "$@" "$here/sweep_array.sbatch")"
summary="$(sbatch --parsable --dependency="afterany:$array" --job-name=eros-sweep-summary \
  --output="$out/summary-%j.log" --wrap "/usr/bin/python3 scripts/sweep.py '$spec' --out '$out' --summary-only")"
echo "eros-sweep: $count points in job array $array; the summary follows as job $summary"
