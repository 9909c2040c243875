"""A small search for a robust walker: CMA-ES over a genome and the balance pathways' gains.

Starts from a genome file ({name, genome, episode}, as scripts/battery.py reads) and searches
its genes (S1..S7 in [1, 2.5] and its extra genes in their ranges) together with the balance
pathways (feedback.*) and a few gait settings (PARAMETERS below), in the unit cube, with the
CMA-ES of Debian's python3-cmaes. Every generation all candidates meet the same conditions,
drawn anew each generation from its number (Milano et al.'s changing environments): --trials
rough grounds (roughness cycling through --roughness, friction in [0.6, 1.0], one push up to
0.4 N*s, the battery's sensor noise) and one flat walk without push or noise for the speed.

Score (lower is better): 10 x the share of rough time lost to falls + rough falls
+ 10 x the flat speed's shortfall under --min-speed as a fraction of it (+5 if the flat walk
falls): walking in place costs as much as falling. Conditions never use the battery's seeds
(they are drawn from the generation's own random stream).

    /usr/bin/python3 scripts/balance_search.py START.json --out DIR [--generations 150]
        [--trials 8] [--roughness 0.004,0.007,0.01,0.01] [--min-speed 0.3] [--sigma 0.15]
        [--seed 7] [--threads N] [--eros build/eros]

Writes into DIR after every generation: search.jsonl (one line per generation: its best
score and what it measured, the population's mean score), mean.json and best.json (genome
files of the distribution's mean and of the best candidate so far, with the settings they
need). Same inputs, same lines. Exit 2 on a bad input.
"""

import argparse
import concurrent.futures
import copy
import json
import os
import random
import sys

from eros.client import default_eros, EvalError, run_eval

# (setting, low, high, start when the start file does not set it)
PARAMETERS = [
    ("feedback.hip_roll_per_roll_rate", -0.15, 0.15, 0.0),
    ("feedback.ankle_roll_per_roll_rate", -0.1, 0.15, 0.0),
    ("feedback.ankle_roll_per_torso_roll", -1.0, 1.0, 0.0),
    ("feedback.ankle_roll_stiffness_stance", 0.1, 2.0, 1.0),
    ("feedback.ankle_roll_stiffness_swing", 0.1, 2.0, 1.0),
    ("feedback.ankle_pitch_stiffness", 0.5, 2.0, 1.0),
    ("feedback.knee_per_pitch_rate", -0.1, 0.1, 0.0),
    ("feedback.ankle_pitch_per_pitch_rate", -0.1, 0.1, 0.0),
    ("feedback.cpg_input_per_torso_roll", -3.0, 3.0, 0.0),
    ("feedback.cpg_input_per_load_balance", -1.0, 1.0, 0.0),
    ("feedback.hip_roll_per_capture_m", -3.0, 3.0, 0.0),
    ("walking.hip_roll_gain", 0.03, 0.18, 0.1124),
    ("walking.ankle_roll_gain", -0.18, 0.0, -0.1179),
    ("walking.hip_roll_per_torso_roll", -1.0, 0.3, -0.2707),
    ("walking.swing_lift_rad", 0.0, 0.2, 0.0),
    ("walking.hip_roll_posture_rad", -0.05, 0.15, 0.0),
    ("walking.shoulder_roll_posture_rad", 0.0, 0.6, 0.2),
]
NOISE = {"tilt_noise_rad": 0.01, "rate_noise_rad_s": 0.05, "sole_noise_n": 0.5}  # the battery's
SECONDS = 9.0


def fail(message):
    print(f"balance_search: {message}", file=sys.stderr)
    sys.exit(2)


def get(tree, path):
    for key in path.split("."):
        if not isinstance(tree, dict) or key not in tree:
            return None
        tree = tree[key]
    return tree


def put(tree, path, value):
    keys = path.split(".")
    for key in keys[:-1]:
        tree = tree.setdefault(key, {})
    tree[keys[-1]] = value


def merge(base, top):
    out = copy.deepcopy(base)
    for k, v in top.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def conditions(generation, trials, roughness):
    draw = random.Random(1000 + generation)  # common to the generation, new every generation
    out = []
    for i in range(trials):
        out.append({"terrain": {"roughness_m": roughness[i % len(roughness)], "seed": draw.randrange(1, 10**6)},
                    "world": {"ground_friction": draw.uniform(0.6, 1.0)},
                    "disturbance": dict(NOISE, seed=draw.randrange(1, 10**6), push_count=1,
                                        push_force_n=draw.uniform(0.0, 4.0), push_duration_s=0.1)})
    out.append({})  # flat, no push, no noise: the speed
    return out


def score(results, min_speed):
    *rough, flat = results
    kept = sum(r["fall_time_s"] / SECONDS if r["fell"] else 1.0 for r in rough) / len(rough)
    falls = sum(bool(r["fell"]) for r in rough)
    speed = flat["distance_m"] / SECONDS
    value = 10 * (1 - kept) + falls + 10 * max(0.0, min_speed - speed) / min_speed + (5 if flat["fell"] else 0)
    return value, {"rough_falls": falls, "rough_time_kept": round(kept, 4), "flat_speed_mps": round(speed, 4),
                   "flat_fell": flat["fell"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__.split("\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("start", help="genome file to start from")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--generations", type=int, default=150)
    parser.add_argument("--trials", type=int, default=8, help="rough trials per candidate and generation")
    parser.add_argument("--roughness", default="0.004,0.007,0.01,0.01", help="bump heights cycled through (m)")
    parser.add_argument("--min-speed", type=float, default=0.3, help="flat speed below which the score grows (m/s)")
    parser.add_argument("--sigma", type=float, default=0.15, help="CMA-ES step size in the unit cube")
    parser.add_argument("--seed", type=int, default=7, help="CMA-ES seed")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--eros", default=default_eros())
    a = parser.parse_args()
    try:
        import numpy as np
        from cmaes import CMA
    except ImportError:
        fail("needs Debian's python3-cmaes (apt-get install python3-cmaes)")
    try:
        roughness = [float(v) for v in a.roughness.split(",")]
        start = json.load(open(a.start, encoding="utf-8"))
        genome0 = [float(g) for g in start["genome"]]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"{a.start}: not a genome file ({e})")
    if a.generations < 1 or a.trials < 1 or a.threads < 1 or not 0 < a.min_speed < 10 or not 0 < a.sigma < 1:
        fail("--generations, --trials and --threads must be at least 1, --min-speed in (0, 10), --sigma in (0, 1)")
    if not all(0 <= r <= 0.05 for r in roughness):
        fail("--roughness values must be in [0, 0.05] m")
    if not os.access(a.eros, os.X_OK):
        fail(f"'{a.eros}' is not an executable eros (build it first)")
    base = start.get("episode", {})
    extra = get(base, "genes.extra") or []
    extra_paths = {e["path"] for e in extra}
    params = [p for p in PARAMETERS if p[0] not in extra_paths]  # an extra gene already sets it
    lower = [1.0] * 7 + [e["min"] for e in extra] + [p[1] for p in params]
    upper = [2.5] * 7 + [e["max"] for e in extra] + [p[2] for p in params]
    first = genome0 + [get(base, p[0]) if isinstance(get(base, p[0]), (int, float)) else p[3] for p in params]
    if len(genome0) != 7 + len(extra):
        fail(f"{a.start}: {len(genome0)} genes for {7 + len(extra)} (S1..S7 and the extra genes)")
    lower, upper = np.array(lower), np.array(upper)
    unit0 = np.clip((np.array(first) - lower) / (upper - lower), 0, 1)
    n_genes = len(genome0)

    def candidate(unit):
        x = lower + np.clip(unit, 0, 1) * (upper - lower)
        episode = copy.deepcopy(base)
        for (path, *_), v in zip(params, x[n_genes:]):
            put(episode, path, float(v))
        return [float(v) for v in x[:n_genes]], episode

    def evaluate(job):
        genome, settings = job
        return run_eval(a.eros, genome, settings=settings)

    os.makedirs(a.out, exist_ok=True)
    optimiser = CMA(mean=unit0, sigma=a.sigma, bounds=np.array([[0.0, 1.0]] * len(unit0)), seed=a.seed)
    best = None
    with concurrent.futures.ThreadPoolExecutor(a.threads) as pool, \
            open(os.path.join(a.out, "search.jsonl"), "w", encoding="utf-8") as log:
        for generation in range(a.generations):
            trial_settings = conditions(generation, a.trials, roughness)
            units = [optimiser.ask() for _ in range(optimiser.population_size)]
            jobs = [(candidate(u)[0], merge(candidate(u)[1], c)) for u in units for c in trial_settings]
            try:
                results = list(pool.map(evaluate, jobs))
            except EvalError as e:
                fail(f"eros eval refused a candidate: {e}")
            k = len(trial_settings)
            scored = [score(results[i * k:(i + 1) * k], a.min_speed) for i in range(len(units))]
            optimiser.tell([(u, s[0]) for u, s in zip(units, scored)])
            i = min(range(len(units)), key=lambda j: scored[j][0])
            if best is None or scored[i][0] < best[0]:
                best = (scored[i][0], candidate(units[i]), scored[i][1], generation)
            line = {"generation": generation, "best_score": round(scored[i][0], 4), "best": scored[i][1],
                    "mean_score": round(sum(s[0] for s in scored) / len(scored), 4)}
            log.write(json.dumps(line) + "\n")
            log.flush()
            print(json.dumps(line), file=sys.stderr, flush=True)
            genome, episode = candidate(optimiser._mean)
            name = start.get("name", os.path.basename(a.start))
            for file, g, e, what in (("mean.json", genome, episode, f"the search's mean after generation {generation}"),
                                     ("best.json", best[1][0], best[1][1],
                                      f"the best candidate (generation {best[3]}, {best[2]})")):
                with open(os.path.join(a.out, file), "w", encoding="utf-8") as f:
                    json.dump({"name": f"balance search from {name}: {what}", "genome": g, "episode": e}, f, indent=1)


if __name__ == "__main__":
    main()
