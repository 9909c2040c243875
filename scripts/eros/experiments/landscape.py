"""The fitness landscape the GA starts from: N genomes drawn uniformly in [h_min, h_max]^7
(seeded), their episodes run as one batch through `eros serve` (its CPG check, which the
server does not compute, through a short `eros eval` per genome). Reports the share whose
CPG oscillates, the share that stays upright for the episode, the share that walks
forward at least 0.3 m, and the fitness distribution; writes a summary JSON (OUT.json) and
a histogram PNG (OUT.png), and prints the main figures.

    /usr/bin/python3 scripts/landscape.py [--genomes 200] [--seed 42] [--out results/landscape]
"""
import argparse
import concurrent.futures
import json
import os
import random
import sys

from eros.checkout import REPO
from eros.client import add_eros_argument, EvalError, require_eros, run_eval, Server, ServerError, six_decimals
from eros.plots.mpl import pyplot

plt = pyplot()

CPG_CHECK_SECONDS = 0.002  # `eros eval` analyses the CPG alone whatever the episode length: one step suffices


def evaluate(eros, genomes, seconds, jobs):
    """The `eros eval` result of each genome (wall_ms aside), sent as --genome with 6 decimals."""
    genomes = [six_decimals(g) for g in genomes]
    with Server(eros, threads=jobs or 0, settings={"seconds": seconds}) as server:
        results = server.evaluate(genomes)
    if any("cpg" not in r for r in results):
        with concurrent.futures.ThreadPoolExecutor(jobs or None) as pool:
            cpgs = list(pool.map(lambda g: run_eval(eros, g, seconds=CPG_CHECK_SECONDS)["cpg"], genomes))
        results = [dict(r, cpg=c) for r, c in zip(results, cpgs)]
    return [dict(sorted(r.items())) for r in results]  # eval's key order (best is written whole)


def quantiles(values):
    values = sorted(values)
    pick = lambda q: values[min(len(values) - 1, int(q * len(values)))]
    return {"min": values[0], "p10": pick(0.1), "p25": pick(0.25), "median": pick(0.5), "p75": pick(0.75),
            "p90": pick(0.9), "max": values[-1]}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--genomes", type=int, default=200, help="random genomes (default 200)")
    p.add_argument("--seed", type=int, default=42, help="seed of the genome draw (default 42)")
    p.add_argument("--h-min", type=float, default=1.0, help="lowest gene value (default 1.0)")
    p.add_argument("--h-max", type=float, default=2.5, help="highest gene value (default 2.5)")
    p.add_argument("--seconds", type=float, default=9.0, help="episode length (s, default 9)")
    p.add_argument("--jobs", type=int, default=os.cpu_count(),
                   help="eros serve worker threads, and CPG checks at once (default: all cores)")
    add_eros_argument(p)
    p.add_argument("--out", default=os.path.join(REPO, "results", "landscape"),
                   help="output path without extension: OUT.json, OUT.png (default results/landscape)")
    a = p.parse_args()
    if a.genomes < 1:
        p.error("--genomes must be at least 1")
    require_eros(a.eros, "landscape")
    rng = random.Random(a.seed)
    genomes = [[rng.uniform(a.h_min, a.h_max) for _ in range(7)] for _ in range(a.genomes)]
    try:
        results = evaluate(a.eros, genomes, a.seconds, a.jobs)
    except (ServerError, EvalError) as e:
        sys.exit(f"landscape: {e}")

    n = len(results)
    oscillating = [r for r in results if r["cpg"]["oscillates"]]
    upright = [r for r in results if not r["fell"] and r["valid"]]
    walkers = [r for r in upright if r["distance_m"] >= 0.3]
    fall_times = [r["fall_time_s"] for r in results if r["fell"]]
    summary = {
        "genomes": n, "seed": a.seed, "gene_range": [a.h_min, a.h_max], "seconds": a.seconds,
        "cpg_oscillates_share": len(oscillating) / n,
        "upright_share": len(upright) / n,
        "forward_0_3m_upright_share": len(walkers) / n,
        "forward_0_3m_any_share": sum(1 for r in results if r["distance_m"] >= 0.3) / n,
        "invalid": sum(1 for r in results if not r["valid"]),
        "fitness_total": quantiles([r["fitness"]["total"] for r in results]),
        "fitness_total_upright": quantiles([r["fitness"]["total"] for r in upright]) if upright else None,
        "distance_m_upright": quantiles([r["distance_m"] for r in upright]) if upright else None,
        "fall_time_s": quantiles(fall_times) if fall_times else None,
        "best": min(results, key=lambda r: r["fitness"]["total"]),
    }
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out + ".json", "w") as f:
        json.dump(summary, f, indent=1)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    left.hist([r["fitness"]["total"] for r in upright], bins=20, alpha=0.7, label="upright 9 s")
    left.hist([r["fitness"]["total"] for r in results if r["fell"]], bins=20, alpha=0.7, label="fell")
    left.set_xlabel("fitness total (Eq. 10, lower is better)")
    left.set_ylabel("genomes")
    left.legend()
    right.scatter([r["fall_time_s"] if r["fell"] else a.seconds for r in results], [r["distance_m"] for r in results],
                  s=10, c=["tab:orange" if r["fell"] else "tab:blue" for r in results])
    right.set_xlabel("time upright (s)")
    right.set_ylabel("forward distance (m)")
    fig.suptitle(f"{n} random genomes in [{a.h_min}, {a.h_max}]^7 (seed {a.seed})")
    fig.tight_layout()
    fig.savefig(a.out + ".png", dpi=90)
    print(json.dumps({k: summary[k] for k in ("cpg_oscillates_share", "upright_share", "forward_0_3m_upright_share",
                                              "fitness_total", "distance_m_upright", "fall_time_s")}, indent=1))


if __name__ == "__main__":
    main()
