#!/usr/bin/python3
"""Runs `eros eval` for design variants over a set of perturbed conditions and prints,
per variant, how many episodes stayed upright and how far they walked.

    scripts/robustness.py VARIANTS.json [--eros build/eros] [--seconds 9] [--jobs N]

VARIANTS.json: {"name": {settings overrides as for eros eval --settings}, ...}.
The conditions: the physics step --dt and half of it at friction 1.0, and friction 0.8
and 1.2 at --dt; with --genomes K also K genomes around the default (x U(0.97, 1.03),
fixed seed) at --dt. Standard library only."""
import argparse
import concurrent.futures
import json
import os
import random
import subprocess
import sys

DEFAULT_GENOME = [1.546, 1.230, 1.901, 1.676, 2.158, 1.390, 1.120]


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


def run(eros, seconds, overrides, genome):
    cmd = [eros, "eval", "--seconds", str(seconds), "--settings", json.dumps(overrides)]
    if genome:
        cmd += ["--genome", ",".join(f"{g:.6f}" for g in genome)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        return {"error": done.stderr.strip()}
    return json.loads(done.stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("variants")
    p.add_argument("--eros", default=os.path.join(os.path.dirname(__file__), "..", "build", "eros"))
    p.add_argument("--seconds", type=float, default=9)
    p.add_argument("--jobs", type=int, default=os.cpu_count())
    p.add_argument("--genomes", type=int, default=0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--dt", type=float, default=0.002, help="physics step (s)")
    a = p.parse_args()
    variants = json.load(open(a.variants))
    conds = conditions(a.genomes, a.seed, a.dt)
    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for name, overrides in variants.items():
            for cname, cover, genome in conds:
                jobs[(name, cname)] = pool.submit(run, a.eros, a.seconds, merge(overrides, cover), genome)
    for name in variants:
        rows = [(c, jobs[(name, c)].result()) for c, _, _ in conds]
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
