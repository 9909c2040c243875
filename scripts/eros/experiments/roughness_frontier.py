"""The roughness each walker survives: upright episodes of 10 grounds per bump height.

For every genome file and every bump height (terrain.roughness_m, 5 cm cells), the walker
walks its episode (9 s unless the file says otherwise) on --grounds terrains (seeds
--seed-base ..), without push or noise; the table gives how many of them it stays up on,
and its flat speed. A way to see progress before the battery's ±1 cm goal is met
(BALANCE_NOTES-style: the roughness survived against the speed).

    /usr/bin/python3 scripts/roughness_frontier.py GENOME.json ... [--grounds 10]
        [--seed-base 7000] [--heights-mm 1,2,3,4,6,8,10] [--jobs N] [--eros build/eros] [--out FILE.md]

Standard library only; exit 2 on a bad input, 1 when eros fails.
"""

import argparse
import concurrent.futures
import copy
import json
import os
import sys

from eros.client import default_eros, EvalError, run_eval


def fail(message, code=2):
    print(f"roughness_frontier: {message}", file=sys.stderr)
    sys.exit(code)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__.split("\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("genomes", nargs="+", metavar="GENOME.json")
    parser.add_argument("--grounds", type=int, default=10, help="terrains per height (default 10)")
    parser.add_argument("--seed-base", type=int, default=7000, help="the first terrain seed (default 7000)")
    parser.add_argument("--heights-mm", default="1,2,3,4,6,8,10", help="bump heights, mm (default 1,2,3,4,6,8,10)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--eros", default=default_eros())
    parser.add_argument("--out", help="also write the table to this Markdown file")
    a = parser.parse_args()
    try:
        heights = [float(h) for h in a.heights_mm.split(",")]
    except ValueError:
        fail(f"--heights-mm must be numbers separated by commas, got '{a.heights_mm}'")
    if a.grounds < 1 or a.jobs < 1 or not all(0 < h <= 50 for h in heights):
        fail("--grounds and --jobs must be at least 1, heights in (0, 50] mm")
    if not os.access(a.eros, os.X_OK):
        fail(f"'{a.eros}' is not an executable eros (build it first)")
    genomes = []
    for path in a.genomes:
        try:
            with open(path, encoding="utf-8") as f:
                g = json.load(f)
            genomes.append((g.get("name", os.path.basename(path)), [float(v) for v in g["genome"]], g.get("episode", {})))
        except (OSError, ValueError, KeyError, TypeError) as e:
            fail(f"{path}: not a genome file ({e})")
    lines = [f"Upright on {a.grounds} grounds (terrain seeds {a.seed_base}..{a.seed_base + a.grounds - 1}, 5 cm cells, "
             "no push, no noise) per bump height", "",
             "| walker | flat speed (m/s) | " + " | ".join(f"{h:g} mm" for h in heights) + " |",
             "|---|---|" + "---|" * len(heights)]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for name, genome, episode in genomes:
            jobs = [copy.deepcopy(episode)]
            for h in heights:
                for s in range(a.grounds):
                    settings = copy.deepcopy(episode)
                    settings.setdefault("terrain", {}).update({"roughness_m": h / 1000, "cell_m": 0.05,
                                                               "seed": a.seed_base + s})
                    jobs.append(settings)
            try:
                results = list(pool.map(lambda s: run_eval(a.eros, genome, settings=s), jobs))
            except EvalError as e:
                fail(f"{name}: eros eval failed: {e}", 1)
            flat, rough = results[0], results[1:]
            upright = [sum(not r["fell"] for r in rough[i * a.grounds:(i + 1) * a.grounds]) for i in range(len(heights))]
            lines.append(f"| {name} | {flat['mean_velocity_mps']:.3f} | " + " | ".join(map(str, upright)) + " |")
            print(lines[-1], flush=True)
    if a.out:
        with open(a.out, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
