"""Choose the SLS's feedback strength on development seeds (docs/sls.md, "Its strength").

Every candidate scales the Eq. (11) gains (or the normalisation scales) of the SLS and walks
the same pushed, noisy episodes as scripts/sls_experiment.py, but on development seeds of
their own (default 1000..1019, apart from the experiment's 0..19); the table gives falls,
mean RMS roll and pitch and mean distance, with the walk without SLS first.

    /usr/bin/python3 scripts/sls_strength.py [--eros build/eros] [--genome S1,..,S7 |
        --evolution results/evolution_5seeds.json] [--seeds 20] [--seed-base 1000]
        [--jobs N] [--out FILE.md]

The gains a candidate scales are those of the binary's defaults at the time the table was
made; the candidates are fixed below. Standard library only; exit 2 on a bad input.
"""

import argparse
import concurrent.futures
import os
import statistics
import sys

from eros.checkout import REPO
from eros.client import default_eros, EvalError, run_eval
from eros.experiments import sls_experiment  # the experiment's disturbances and genome choice

EARLIER_GAINS = {"pitch_tilt_gain_rad": -0.05, "roll_tilt_gain_rad": 0.05, "pitch_rate_gain_rad": -0.03,
                 "roll_rate_gain_rad": 0.03, "sole_gain_rad": 0.02}  # chosen on the earlier physics
SCALES = {"tilt_scale_rad": 0.05, "rate_scale_rad_s": 0.5, "sole_scale_n": 7.36}


def scaled(factor, **changes):
    gains = {k: v * factor for k, v in EARLIER_GAINS.items()}
    gains.update(changes)
    return gains


CANDIDATES = [
    ("no SLS", None),
    ("earlier gains (x1)", scaled(1.0)),
    ("gains x0.5 (the default)", scaled(0.5)),
    ("gains x0.25", scaled(0.25)),
    ("gains x0.5, soles off", scaled(0.5, sole_gain_rad=0.0)),
    ("gains x0.25, soles off", scaled(0.25, sole_gain_rad=0.0)),
    ("roll channels only, x0.5", scaled(0.5, pitch_tilt_gain_rad=0.0, pitch_rate_gain_rad=0.0, sole_gain_rad=0.0)),
    ("gains x0.5, roll rate's sign flipped", scaled(0.5, roll_rate_gain_rad=-0.015)),
    ("earlier gains, normalisation x2", dict(EARLIER_GAINS, **{k: 2 * v for k, v in SCALES.items()})),
    ("earlier gains, normalisation x4", dict(EARLIER_GAINS, **{k: 4 * v for k, v in SCALES.items()})),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__.split("\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--eros", default=default_eros())
    parser.add_argument("--genome", help="S1..S7, comma-separated (default: the best of --evolution)")
    parser.add_argument("--evolution", default=os.path.join(REPO, "results", "evolution_5seeds.json"))
    parser.add_argument("--seeds", type=int, default=20, help="development seeds (default 20)")
    parser.add_argument("--seed-base", type=int, default=1000, help="the first development seed (default 1000)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", help="also write the table to this Markdown file")
    a = parser.parse_args()
    if a.seeds < 1 or a.jobs < 1:
        sys.exit("sls_strength: --seeds and --jobs must be at least 1")
    if not os.access(a.eros, os.X_OK):
        sys.exit(f"sls_strength: '{a.eros}' is not an executable eros (build it first)")
    try:
        genome = [float(v) for v in a.genome.split(",")] if a.genome else sls_experiment.default_genome(a.evolution)[0]
    except (ValueError, OSError) as e:
        print(f"sls_strength: {e}", file=sys.stderr)
        sys.exit(2)
    seeds = range(a.seed_base, a.seed_base + a.seeds)
    lines = [f"SLS strength on development seeds {seeds.start}..{seeds.stop - 1}, pushes "
             f"{sls_experiment.PUSH_FORCES_N} N ({sls_experiment.DISTURBANCE['push_count']} each), genome "
             f"{', '.join(f'{g:.4g}' for g in genome)}", "",
             "| candidate | falls | mean RMS roll (rad) | mean RMS pitch (rad) | mean distance (m) |", "|---|---|---|---|---|"]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for name, sls in CANDIDATES:
            jobs = []
            for force in sls_experiment.PUSH_FORCES_N:
                for seed in seeds:
                    settings = {"disturbance": dict(sls_experiment.DISTURBANCE, seed=seed, push_force_n=force)}
                    settings["sls"] = dict(sls, enabled=True) if sls is not None else {"enabled": False}
                    jobs.append(settings)
            try:
                results = list(pool.map(lambda s: run_eval(a.eros, genome, settings=s), jobs))
            except EvalError as e:
                print(f"sls_strength: eros eval failed: {e}", file=sys.stderr)
                sys.exit(1)
            mean = lambda key: statistics.mean(r["oscillation"][key] for r in results)
            lines.append(f"| {name} | {sum(r['fell'] for r in results)}/{len(results)} | {mean('rms_roll_rad'):.4f} | "
                         f"{mean('rms_pitch_rad'):.4f} | {statistics.mean(r['distance_m'] for r in results):.3f} |")
            print(lines[-1], flush=True)
    if a.out:
        with open(a.out, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
