"""How a genome walks on uneven ground: for each roughness and each slope, the episodes on
--seeds different grounds (terrain.seed 1..N), how many stayed upright, and their mean
distance and fitness. The episodes go through one `eros serve` (its thread pool).

    scripts/terrain_survey.py [--eros build/eros] [--genome S1,...,S7] [--seconds 9]
        [--roughness 0,0.001,0.002,0.003,0.005] [--slopes 0] [--cell 0.05] [--seeds 5]
        [--settings JSON] [--json FILE]

Prints a Markdown table (one row per roughness and slope); --json writes every episode's
result beside it. Standard library only."""
import argparse
import json
import statistics
import sys

from eros.client import add_eros_argument, RequestError, require_eros, Server, ServerError
from eros.paper import PAPER_BEST_GENOME

DEFAULT_GENOME = PAPER_BEST_GENOME  # eros eval's default genome


def numbers(text, what):
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        sys.exit(f"terrain_survey: {what} must be numbers separated by commas, got '{text}'")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(p)
    p.add_argument("--genome", help="S1,...,S7 (default: eros eval's default genome)")
    p.add_argument("--seconds", type=float, default=9.0, help="episode length (s, default 9)")
    p.add_argument("--roughness", default="0,0.001,0.002,0.003,0.005", help="terrain.roughness_m values (m)")
    p.add_argument("--slopes", default="0", help="terrain.slope_deg values")
    p.add_argument("--cell", type=float, default=0.05, help="terrain.cell_m (m, default 0.05)")
    p.add_argument("--seeds", type=int, default=5, help="grounds per roughness (terrain.seed 1..N, default 5)")
    p.add_argument("--settings", default="{}", help="further episode settings, as for eros eval --settings")
    p.add_argument("--jobs", type=int, default=0, help="eros serve worker threads (default: all cores)")
    p.add_argument("--json", help="write every episode's result to this file")
    a = p.parse_args()
    require_eros(a.eros, "terrain_survey")
    genome = numbers(a.genome, "--genome") if a.genome else DEFAULT_GENOME
    if len(genome) != 7:
        sys.exit(f"terrain_survey: --genome needs 7 genes, got {len(genome)}")
    if a.seeds < 1:
        sys.exit("terrain_survey: --seeds must be at least 1")
    try:
        extra = json.loads(a.settings)
    except json.JSONDecodeError as e:
        sys.exit(f"terrain_survey: --settings is not JSON: {e}")
    if not isinstance(extra, dict):
        sys.exit("terrain_survey: --settings must be a JSON object")
    cells = [(r, s) for r in numbers(a.roughness, "--roughness") for s in numbers(a.slopes, "--slopes")]
    episodes = []
    for roughness, slope in cells:
        # A flat ground is the same for every seed: one episode is enough.
        for seed in (range(1, a.seeds + 1) if roughness > 0 else [1]):
            terrain = {"roughness_m": roughness, "slope_deg": slope, "cell_m": a.cell, "seed": seed}
            settings = dict(extra, seconds=a.seconds, terrain=dict(extra.get("terrain", {}), **terrain))
            episodes.append(((roughness, slope, seed), settings))
    try:
        with Server(a.eros, threads=a.jobs, connections=2) as server:
            answers = server.evaluate_episodes([(genome, {"episode": s}) for _, s in episodes], errors="return")
    except ServerError as e:
        sys.exit(f"terrain_survey: {e}")
    by_cell = {}
    records = []
    for (key, settings), answer in zip(episodes, answers):
        if isinstance(answer, RequestError):
            sys.exit(f"terrain_survey: eros refused {json.dumps(settings['terrain'])}: {answer.message}")
        by_cell.setdefault(key[:2], []).append(answer)
        records.append({"roughness_m": key[0], "slope_deg": key[1], "seed": key[2], "result": answer})
    print(f"genome {','.join(f'{g:g}' for g in genome)}, {a.seconds:g} s episodes, cells of {a.cell:g} m\n")
    print("| roughness (mm) | slope (°) | grounds | upright | mean distance (m) | mean fitness | first fall (s) |")
    print("|---|---|---|---|---|---|---|")
    for roughness, slope in cells:
        rows = by_cell[(roughness, slope)]
        falls = [r["fall_time_s"] for r in rows if r["fell"]]
        print(f"| {roughness * 1000:g} | {slope:g} | {len(rows)} | {sum(not r['fell'] for r in rows)} | "
              f"{statistics.mean(r['distance_m'] for r in rows):.2f} | "
              f"{statistics.mean(r['fitness']['total'] for r in rows):.3f} | "
              f"{min(falls):.1f} |" if falls else
              f"| {roughness * 1000:g} | {slope:g} | {len(rows)} | {len(rows)} | "
              f"{statistics.mean(r['distance_m'] for r in rows):.2f} | "
              f"{statistics.mean(r['fitness']['total'] for r in rows):.3f} | none |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(records, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
