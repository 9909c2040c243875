"""How far the pool on Open MPI scales from this machine: the figures behind the model in
docs/scaling.md. Each figure is an `eros evolve` of a few generations with many offspring
each, timed from its own events (evaluations per second between the end of generation 1
and the last, so neither mpirun's start nor generation 0 is in it), medians of --repeats.

1. The same evolution (--offspring episodes of --seconds per generation) with `--threads 2`
   and on `mpirun -n 3 ... --backend mpi` (two workers), alternating: evaluations per
   second, and the median of the pairs' ratios.
2. What rank 0 sustains: near-zero episodes (0.008 s: two control ticks) over 1, 2 and 4
   worker ranks (--oversubscribe): jobs per second, against the thread pool's; and the
   bytes of a job and of a result message.

    /usr/bin/python3 scripts/bench_mpi.py [--eros build/eros] [--repeats 3] [--offspring 64] [--seconds 2]

Prints one JSON object.
"""
import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile

from eros.client import add_eros_argument, require_eros
from eros.io import read_json_lines

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
GENES = 7


def evolve_rate(command, offspring, seconds, generations, work):
    """Evaluations per second of one evolution, from its generation events."""
    config = os.path.join(work, "config.json")
    with open(config, "w") as f:
        json.dump({"ga": {"population": 16, "offspring": offspring, "generations": generations},
                   "episode": {"seconds": seconds}}, f)
    out = os.path.join(work, "events.jsonl")
    launch, options = command  # e.g. (["mpirun", "-n", "3", "eros"], ["--backend", "mpi"])
    done = subprocess.run(launch + ["evolve"] + options + ["--config", config, "--out", out, "--overwrite"],
                          capture_output=True,
                          text=True, env=ENV, timeout=3600)
    if done.returncode != 0:
        sys.exit(f"bench_mpi: {' '.join(launch + options)} exited {done.returncode}: {done.stderr}")
    gens = [e for e in read_json_lines(out) if e["event"] == "generation"]
    first, last = gens[0], gens[-1]  # cumulative evaluations = rate x time, both since the evolution began
    evaluations = last["evaluations_per_s"] * last["wall_s"] - first["evaluations_per_s"] * first["wall_s"]
    return evaluations / (last["wall_s"] - first["wall_s"])


def median_rate(command, offspring, seconds, generations, repeats, work):
    return statistics.median(evolve_rate(command, offspring, seconds, generations, work) for _ in range(repeats))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(ap)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--offspring", type=int, default=64, help="episodes per generation of figure 1")
    ap.add_argument("--seconds", type=float, default=2.0, help="episode length of figure 1")
    ap.add_argument("--short-offspring", type=int, default=1000, help="episodes per generation of figure 2")
    args = ap.parse_args()
    require_eros(args.eros, "bench_mpi")
    eros = os.path.abspath(args.eros)
    mpirun = ["mpirun", "--oversubscribe"]
    work = tempfile.mkdtemp(prefix="bench_mpi_")
    # Alternating, the ratio taken pair by pair: the machine's speed drifts.
    pairs = []
    for _ in range(args.repeats):
        pairs.append((evolve_rate(([eros], ["--threads", "2"]), args.offspring, args.seconds, 4, work),
                      evolve_rate((mpirun + ["-n", "3", eros], ["--backend", "mpi"]), args.offspring, args.seconds, 4,
                                  work)))
    threads = statistics.median(t for t, _ in pairs)
    over_mpi = statistics.median(m for _, m in pairs)
    ratio = statistics.median(m / t for t, m in pairs)
    driver = {}
    for workers in (1, 2, 4):
        driver[str(workers)] = median_rate((mpirun + ["-n", str(workers + 1), eros], ["--backend", "mpi"]),
                                           args.short_offspring, 0.008, 4, args.repeats, work)
    short_threads = median_rate(([eros], ["--threads", "2"]), args.short_offspring, 0.008, 4, args.repeats, work)

    # The messages' sizes, from the settings a job carries (the run event holds the same JSON).
    probe = os.path.join(work, "probe.jsonl")
    subprocess.run([eros, "evolve", "--threads", "1", "--generations", "0", "--population", "2", "--out", probe,
                    "--overwrite"], capture_output=True, check=True, env=ENV)
    with open(probe) as f:
        run_event = json.loads(f.readline())
    shutil.rmtree(work)
    settings_bytes = len(json.dumps(run_event["settings"]["episode"], separators=(",", ":")))
    genes = GENES
    print(json.dumps({
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count()},
        "evolution": {"offspring": args.offspring, "seconds": args.seconds, "population": 16, "generations": 4,
                      "repeats": args.repeats},
        "threads2_evaluations_per_s": threads,
        "mpi_2_workers_evaluations_per_s": over_mpi,
        "mpi_over_threads_median_of_pairs": ratio,
        "short_episodes_s": 0.008,
        "short_threads2_evaluations_per_s": short_threads,
        "driver_jobs_per_s_by_workers": driver,
        # As evaluator/mpi_pool/wire.cpp lays them out (an evolution's: no SLS, no CPG check).
        "job_message_bytes": 4 + 8 + 8 + 8 * genes + 8 + settings_bytes + 1,
        "result_message_bytes": 4 + 8 + 8 + 1 + 8 + 8 * genes + 6 * 8 + 3 * 8 + 1 + 9 + 1 + 8 + 8 + 4 * 8 + 1 + 1,
        "heartbeats_per_rank_per_s": 0.5,
    }, indent=1))


if __name__ == "__main__":
    main()
