"""How well cheaper physics settings agree with the converged reference, on a fixed sample
of genomes: the default genome, the five evolved bests of results/evolution_5seeds.json and
random genomes drawn uniformly in [h_min, h_max]^7 (seeded), each a 9 s episode.

For the reference itself it first checks convergence: the reference against the same with
the step halved and the solver iterations doubled (distance of the default walk within
2 %, no fall verdict changed). Then, for every candidate setting, against the reference:
  verdicts   share of genomes whose fell/upright verdict is the reference's;
  distance   of the genomes that walk in both (upright, >= 0.3 m), the share within 10 %
             of the reference distance, and the largest relative difference;
  rank       Spearman's rank correlation of the fitness totals;
  ms         median wall ms per episode in the server (a guide only: CPU time is
             measured with `eros eval`, docs/benchmarks.md).
Every episode goes through one `eros serve`. Writes agreement.json and agreement.md to
--out and prints the table.

    scripts/physics_agreement.py [--base @SETTINGS.json] [--reference 0.5:400:js:1e-9]
                                 [--candidates 1:80:si,4:200:js:1e-6] [--genomes 40] [--seed 7] [--out DIR]

A setting is STEP_MS:ITERATIONS, then si (Bullet's sequential-impulse solver) or js (the
joint-space solver, ITERATIONS its most contact sweeps) and for js a tolerance in N·s.
"""
import argparse
import json
import os
import random
import statistics
import sys

from eros.checkout import REPO
from eros.client import add_eros_argument, require_eros, Server
from eros.paper import PAPER_BEST_GENOME

WALK_M = 0.3  # a genome "walks" when it stays upright and goes at least this far


def world(step_s, iterations, solver=None, tolerance=None):
    out = {"world": {"time_step_s": step_s, "solver_iterations": iterations}}
    if solver:
        out["world"]["solver"] = solver
    if tolerance is not None:
        out["world"]["solver_tolerance_ns"] = tolerance
    return out


DEFAULT_REFERENCE = "0.5:400:js:1e-9"
DEFAULT_CANDIDATES = "1:80:si,2:40:si,4:20:si,2:200:js:1e-6,3:200:js:1e-6,4:200:js:1e-6,4:50:js:1e-6,4:30:js:1e-6,5:200:js:1e-6"


SOLVERS = {"si": "sequential_impulse", "js": "joint_space"}


def physics(spec):
    """"STEP_MS:ITERATIONS[:si|js[:TOLERANCE_NS]]" -> (label, world overrides); js: the
    joint-space solver, whose iterations are its most contact sweeps per step."""
    parts = spec.split(":")
    if not 2 <= len(parts) <= 4 or (len(parts) >= 3 and parts[2] not in SOLVERS) or (len(parts) == 4 and parts[2] != "js"):
        raise ValueError(f"'{spec}' is not STEP_MS:ITERATIONS[:si|js[:TOLERANCE_NS]]")
    step_ms, iterations = float(parts[0]), int(parts[1])
    if len(parts) >= 3 and parts[2] == "js":
        tolerance = float(parts[3]) if len(parts) == 4 else None
        label = (f"{step_ms:g} ms joint-space" + (f", {tolerance:g} N·s" if tolerance is not None else "") +
                 f", ≤ {iterations} sweeps")
        return label, world(step_ms / 1000, iterations, SOLVERS["js"], tolerance)
    return f"{step_ms:g} ms / {iterations}", world(step_ms / 1000, iterations, SOLVERS.get(parts[2]) if len(parts) == 3 else None)


def merge(a, b):
    out = json.loads(json.dumps(a))
    for key, value in b.items():
        out[key] = merge(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


def refined(overrides):
    """The same settings with half the step and twice the solver iterations."""
    w = overrides.get("world", {})
    return merge(overrides, world(w.get("time_step_s", 0.002) / 2, w.get("solver_iterations", 10) * 2, w.get("solver"),
                                  w.get("solver_tolerance_ns")))


def sample(count, seed):
    default = list(PAPER_BEST_GENOME)
    genomes, names = [default], ["default"]
    best_path = os.path.join(REPO, "results", "evolution_5seeds.json")
    if os.path.exists(best_path):
        with open(best_path) as f:
            for run in json.load(f):
                genomes.append(run["best_genome"])
                names.append(f"best of seed {run['seed']}")
    rng = random.Random(seed)
    while len(genomes) < count:
        genomes.append([round(rng.uniform(1.0, 2.5), 6) for _ in range(7)])
        names.append(f"random {len(genomes) - 1}")
    return genomes, names


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    out = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            out[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return out


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ma, mb = statistics.fmean(ra), statistics.fmean(rb)
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    var = (sum((x - ma) ** 2 for x in ra) * sum((y - mb) ** 2 for y in rb)) ** 0.5
    return cov / var if var > 0 else 1.0


def walks(r):
    return not r["fell"] and r["valid"] and r["distance_m"] >= WALK_M


def compare(reference, candidate):
    n = len(reference)
    verdicts = sum(r["fell"] == c["fell"] for r, c in zip(reference, candidate)) / n
    both = [(r, c) for r, c in zip(reference, candidate) if walks(r) and walks(c)]
    errors = [abs(c["distance_m"] - r["distance_m"]) / r["distance_m"] for r, c in both]
    return {
        "verdicts_agree": verdicts,
        "walk_in_both": len(both),
        "distance_within_10pct": (sum(e <= 0.10 for e in errors) / len(errors)) if errors else None,
        "distance_max_rel_error": max(errors) if errors else None,
        "fitness_rank_correlation": spearman([r["fitness"]["total"] for r in reference],
                                             [c["fitness"]["total"] for c in candidate]),
        "upright": sum(not c["fell"] for c in candidate),
        "median_wall_ms": statistics.median(c["wall_ms"] for c in candidate),
    }


def row(name, m, default):
    pct = lambda v: "–" if v is None else f"{100 * v:.0f} %"  # noqa: E731
    return (f"| {name} | {pct(m['verdicts_agree'])} | {m['upright']} | {m['walk_in_both']} | "
            f"{pct(m['distance_within_10pct'])} | {pct(m['distance_max_rel_error'])} | "
            f"{m['fitness_rank_correlation']:.3f} | {default['distance_m']:.3f} {'fell' if default['fell'] else 'up'} | "
            f"{m['median_wall_ms']:.0f} |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(p)
    p.add_argument("--genomes", type=int, default=40, help="sample size, the default and evolved bests included (default 40)")
    p.add_argument("--seed", type=int, default=7, help="of the random genomes (default 7)")
    p.add_argument("--threads", type=int, default=0, help="server threads (default: all cores)")
    p.add_argument("--base", default="{}",
                   help="episode settings under every run, JSON inline or @FILE (default: none), e.g. "
                        "@results/physics/legacy_2ms10.json")
    p.add_argument("--reference", default=DEFAULT_REFERENCE, help="STEP_MS:ITERATIONS[:si|js[:TOLERANCE_NS]] (default %(default)s; js: the joint-space solver)")
    p.add_argument("--candidates", default=DEFAULT_CANDIDATES,
                   help="STEP_MS:ITERATIONS[:si|js[:TOLERANCE_NS]],... (default %(default)s)")
    p.add_argument("--out", default=os.path.join(REPO, "results", "physics"), help="output folder (default %(default)s)")
    args = p.parse_args()
    require_eros(args.eros, "physics_agreement")
    if args.genomes < 7:
        sys.exit("physics_agreement: --genomes must be at least 7")
    try:
        if args.base.startswith("@"):
            with open(args.base[1:]) as f:
                base = json.load(f)
        else:
            base = json.loads(args.base)
        ref_name, ref = physics(args.reference)
        candidates = [physics(c) for c in args.candidates.split(",")]
    except (ValueError, OSError) as e:
        sys.exit(f"physics_agreement: {e}")
    genomes, names = sample(args.genomes, args.seed)
    settings = [("reference " + ref_name, merge(base, ref)), ("refined (½ step, 2× iterations)", merge(base, refined(ref)))]
    settings += [(name, merge(base, c)) for name, c in candidates]
    with Server(args.eros, threads=args.threads) as server:
        results = server.evaluate_many([(genomes, {"episode": s}) for _, s in settings])
    reference = results[0]
    lines = ["| setting | verdicts agree | upright | walk in both | distance within 10 % | largest distance difference | "
             "fitness rank correlation | default genome (m) | median ms per episode |",
             "|---|---|---|---|---|---|---|---|---|"]
    table = []
    for (name, s), res in zip(settings, results):
        m = compare(reference, res)
        table.append({"setting": name, "overrides": s, "metrics": m, "default": res[0]})
        lines.append(row(name, m, res[0]))
    default_ref, default_fine = results[0][0], results[1][0]
    change = abs(default_fine["distance_m"] - default_ref["distance_m"]) / max(1e-9, abs(default_ref["distance_m"]))
    flips = sum(a["fell"] != b["fell"] for a, b in zip(results[0], results[1]))
    summary = (f"Reference {ref_name}: the default genome goes {default_ref['distance_m']:.3f} m "
               f"({'fell' if default_ref['fell'] else 'upright'}); halving the step and doubling the iterations "
               f"changes that by {100 * change:.1f} % and flips {flips} of {len(genomes)} fall verdicts.")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "agreement.json"), "w") as f:
        json.dump({"genomes": [{"name": n, "genome": g} for n, g in zip(names, genomes)], "base": base,
                   "reference": ref_name, "summary": summary, "settings": table,
                   "episodes": [{"setting": name, "results": [{k: r[k] for k in ("distance_m", "fell", "fitness")}
                                                                 for r in res]}
                                for (name, _), res in zip(settings, results)]}, f, indent=1)
    text = summary + "\n\n" + "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "agreement.md"), "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
