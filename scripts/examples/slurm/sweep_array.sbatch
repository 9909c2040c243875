#!/usr/bin/env bash
# One point of a scripts/sweep.py sweep per job-array task (resumable: a requeued task
# continues its point from the checkpoint). submit_sweep.sh submits the array with the
# right range and, after it, the summary.
#
#   SPEC=scripts/examples/sweep_small.json OUT=results/raw/sweep \
#     sbatch --array=0-$(( $(/usr/bin/python3 scripts/sweep.py "$SPEC" --count) - 1 )) \
#     scripts/examples/slurm/sweep_array.sbatch
#
# Environment: SPEC, OUT (required), EROS (default build/eros), POINT_PREFIX (to run each
# point's evolution on MPI: e.g. "srun", with --ntasks > 1). docs/scaling.md.
#SBATCH --job-name=eros-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=eros-sweep-%A_%a.log
set -euo pipefail
case "${1:-}" in -h | --help) sed -n '2,/^#SBATCH/{/^#SBATCH/d;s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac

: "${SPEC:?set SPEC to the sweep's JSON}" "${OUT:?set OUT to the sweep's folder}"
: "${SLURM_ARRAY_TASK_ID:?submit this as a job array (sbatch --array=0-N)}"
args=(--out "$OUT" --eros "${EROS:-build/eros}" --point "$SLURM_ARRAY_TASK_ID")
[ -z "${POINT_PREFIX:-}" ] || args+=(--backend-prefix "$POINT_PREFIX")
exec /usr/bin/python3 scripts/sweep.py "$SPEC" "${args[@]}"
