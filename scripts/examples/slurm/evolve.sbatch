#!/usr/bin/env bash
# An overnight evolution on a Slurm cluster, on the pool on Open MPI: rank 0 drives the GA
# (events, checkpoints), every other rank evaluates. Requeued or restarted, it resumes from
# its checkpoint; near the time limit it stops cleanly and requeues itself.
#
#   sbatch scripts/examples/slurm/evolve.sbatch [EVOLVE FLAGS...]   (from the project root)
#   OUT=results/raw/night.jsonl CONFIG=my.json sbatch scripts/examples/slurm/evolve.sbatch --runs 5
#
# Environment: OUT (events file, default results/raw/cluster/evolution.jsonl), CONFIG (an
# `eros evolve --config` file), EROS (the binary, default build/eros), EROS_LAUNCH (how
# ranks start, default srun; e.g. "mpirun" where srun has no PMIx). docs/scaling.md.
#SBATCH --job-name=eros-evolve
#SBATCH --nodes=1
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=08:00:00
#SBATCH --requeue
#SBATCH --signal=B:USR1@300
#SBATCH --open-mode=append
#SBATCH --output=eros-evolve-%j.log
set -uo pipefail
case "${1:-}" in -h | --help) sed -n '2,/^#SBATCH/{/^#SBATCH/d;s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac

EROS="${EROS:-build/eros}"
OUT="${OUT:-results/raw/cluster/evolution.jsonl}"
read -r -a LAUNCH <<<"${EROS_LAUNCH:-srun}"
if [ -f "$OUT" ]; then
  # A requeued or restarted job: the checkpoint (or, before the first, the run events) says where.
  command=("$EROS" evolve --backend mpi --resume "$OUT")
else
  mkdir -p "$(dirname "$OUT")"
  command=("$EROS" evolve --backend mpi --out "$OUT" ${CONFIG:+--config "$CONFIG"} "$@")
fi
echo "eros-evolve: $(date -u +%FT%TZ) ${LAUNCH[*]} ${command[*]}"

# Slurm sends USR1 to this shell 300 s before the time limit: pass it on to the ranks
# (srun and mpirun forward it); rank 0 finishes its generation, checkpoints, exits 130.
"${LAUNCH[@]}" "${command[@]}" &
launched=$!
trap 'echo "eros-evolve: time limit near: stopping at the end of the generation"; kill -USR1 "$launched"' USR1
while :; do
  wait "$launched"
  status=$?
  # wait returns early (status > 128) when the trap ran; the ranks are still finishing.
  kill -0 "$launched" 2>/dev/null || break
done
echo "eros-evolve: $(date -u +%FT%TZ) exit $status"
if [ "$status" -eq 130 ] && [ -n "${SLURM_JOB_ID:-}" ] && command -v scontrol >/dev/null; then
  scontrol requeue "$SLURM_JOB_ID" && echo "eros-evolve: requeued; it resumes from $OUT.checkpoint.json"
fi
exit "$status"
