"""Does a walk converge as the physics is refined? One genome (default: the default
genome), 9 s episodes under SETTINGS (an `eros eval --settings` object, inline or @FILE),
over a grid of physics steps and solver iterations, at ground friction 0.8, 1.0 and 1.2.
Prints a Markdown table: distance (m) and lateral drift, or the fall time, per cell.

    scripts/physics_convergence.py [--settings @results/physics/servo_walk_round1.json]
                                   [--grid 4:20,2:40,1:80] [--friction 0.8,1.0,1.2]
"""
import argparse
import json
import sys

from eros.client import add_eros_argument, require_eros, Server
from eros.paper import PAPER_BEST_GENOME

DEFAULT_GRID = "8:30,8:100,5:50,4:50,4:100,2:10,2:60,2:120,1:60,1:120,1:240,0.5:240"


def load_settings(text):
    if text.startswith("@"):
        with open(text[1:]) as f:
            return json.load(f)
    return json.loads(text)


def cell(result):
    if result["fell"]:
        return f"fell {result['fall_time_s']:.1f} s"
    return f"{result['distance_m']:.3f} ({result['lateral_drift_m']:+.2f})"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(p)
    p.add_argument("--settings", default="{}", help="episode settings, JSON inline or @FILE (default: none)")
    p.add_argument("--genome", default=",".join(f"{g:.3f}" for g in PAPER_BEST_GENOME), help="S1..S7, comma-separated")
    p.add_argument("--grid", default=DEFAULT_GRID, help="STEP_MS:ITERATIONS,... (default: %(default)s)")
    p.add_argument("--friction", default="0.8,1.0,1.2", help="ground friction values, comma-separated")
    p.add_argument("--threads", type=int, default=0, help="server threads (default: all cores)")
    args = p.parse_args()
    require_eros(args.eros, "physics_convergence")
    try:
        base = load_settings(args.settings)
        genome = [float(g) for g in args.genome.split(",")]
        grid = [(float(s) / 1000, int(i)) for s, i in (item.split(":") for item in args.grid.split(","))]
        frictions = [float(f) for f in args.friction.split(",")]
    except (ValueError, OSError) as e:
        sys.exit(f"physics_convergence: {e}")
    episodes = []
    for step_s, iterations in grid:
        for friction in frictions:
            world = dict(base.get("world", {}), time_step_s=step_s, solver_iterations=iterations,
                         ground_friction=friction)
            episodes.append((genome, {"episode": dict(base, world=world)}))
    with Server(args.eros, threads=args.threads) as server:
        results = server.evaluate_episodes(episodes)
    print("| step / iterations | " + " | ".join(f"friction {f:g}: m (drift)" for f in frictions) + " |")
    print("|---|" + "---|" * len(frictions))
    for k, (step_s, iterations) in enumerate(grid):
        row = results[k * len(frictions):(k + 1) * len(frictions)]
        print(f"| {step_s * 1000:g} ms / {iterations} | " + " | ".join(cell(r) for r in row) + " |")


if __name__ == "__main__":
    main()
