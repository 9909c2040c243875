"""Runs design variants over a set of perturbed conditions and prints, per variant, how
many episodes stayed upright and how far they walked. The episodes go through one
`eros serve` (its thread pool, batches on several connections at once).

    scripts/robustness.py VARIANTS.json [--eros build/eros] [--seconds 9] [--jobs N]

VARIANTS.json: {"name": {settings overrides as for eros eval --settings}, ...}.
The conditions: the physics step --dt and half of it at friction 1.0, and friction 0.8
and 1.2 at --dt; with --genomes K also K genomes around the default (x U(0.97, 1.03),
fixed seed) at --dt. An episode whose settings eros refuses prints as ERROR with the
message of `eros eval`. Needs an eros whose server takes per-request episode settings
(`settings.episode`, docs/server.md). Standard library only."""
import argparse
import json
import os
import random
import sys

from eros.client import add_eros_argument, EvalError, RequestError, require_eros, run_eval, Server, ServerError, six_decimals
from eros.paper import PAPER_BEST_GENOME

DEFAULT_GENOME = PAPER_BEST_GENOME  # eros eval's default genome


def conditions(genomes, seed, dt):
    at = {"time_step_s": dt}
    out = [(f"dt {dt * 500:g} ms", {"world": {"time_step_s": dt / 2}}, None),
           (f"dt {dt * 1000:g} ms", {"world": at}, None),
           ("mu 0.8", {"world": dict(at, ground_friction=0.8)}, None),
           ("mu 1.2", {"world": dict(at, ground_friction=1.2)}, None)]
    rng = random.Random(seed)
    for k in range(genomes):
        g = [min(2.5, max(1.0, s * rng.uniform(0.97, 1.03))) for s in DEFAULT_GENOME]
        out.append((f"genome {k}", {"world": at}, g))
    return out


def merge(a, b):
    out = json.loads(json.dumps(a))
    for key, value in b.items():
        if isinstance(value, dict):
            out[key] = merge(out.get(key, {}), value)
        else:
            out[key] = value
    return out


def run_all(eros, seconds, episodes, jobs):
    """episodes: [(overrides, genome or None)] -> one eval-style result, or {"error": stderr}, each."""
    requests = []
    for overrides, genome in episodes:
        # As `eros eval --seconds S --settings OVERRIDES`: the overrides come after --seconds.
        requests.append((six_decimals(genome) if genome else DEFAULT_GENOME,
                         {"episode": merge({"seconds": seconds}, overrides)}))
    with Server(eros, threads=jobs, connections=max(2, 2 * (jobs or os.cpu_count() or 1))) as server:
        answers = server.evaluate_episodes(requests, errors="return")
    results = []
    for (overrides, genome), answer in zip(episodes, answers):
        if isinstance(answer, RequestError):
            if answer.code == "unknown_field" and "'settings.episode'" in answer.message:
                raise answer  # an eros without per-request episode settings
            # Refused: the cell shows what `eros eval` makes of this episode (its error, as it
            # always has; or its result, should eval take what the server refuses).
            try:
                answer = run_eval(eros, six_decimals(genome) if genome else None, seconds=seconds,
                                          settings=overrides)
            except EvalError as e:
                answer = {"error": e.stderr}
        results.append(answer)
    return results


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("variants", help="JSON file: {name: settings overrides}")
    add_eros_argument(p)
    p.add_argument("--seconds", type=float, default=9, help="episode length (s, default 9)")
    p.add_argument("--jobs", type=int, default=os.cpu_count(), help="eros serve worker threads (default: all cores)")
    p.add_argument("--genomes", type=int, default=0, help="genomes around the default, as extra conditions (default 0)")
    p.add_argument("--seed", type=int, default=1, help="seed of those genomes (default 1)")
    p.add_argument("--dt", type=float, default=0.002, help="physics step (s, default 0.002)")
    a = p.parse_args()
    require_eros(a.eros, "robustness")
    with open(a.variants) as f:
        variants = json.load(f)
    conds = conditions(a.genomes, a.seed, a.dt)
    keys = [(name, cname) for name in variants for cname, _, _ in conds]
    episodes = [(merge(overrides, cover), genome) for overrides in variants.values() for _, cover, genome in conds]
    try:
        results = dict(zip(keys, run_all(a.eros, a.seconds, episodes, a.jobs or 0)))
    except ServerError as e:
        sys.exit(f"robustness: {e}")
    for name in variants:
        rows = [(c, results[(name, c)]) for c, _, _ in conds]
        upright = sum(1 for _, r in rows if "error" not in r and not r["fell"])
        cells = []
        for c, r in rows:
            if "error" in r:
                cells.append(f"{c}: ERROR {r['error'][:60]}")
            else:
                cells.append(f"{c}: {r['distance_m']:.2f}m" + (f" fell@{r['fall_time_s']:.1f}" if r["fell"] else "")
                             + f" y{r['lateral_drift_m']:+.2f}")
        print(f"{name}: upright {upright}/{len(rows)} | " + " | ".join(cells))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
