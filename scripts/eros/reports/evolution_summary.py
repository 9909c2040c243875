"""Summary of an `eros evolve` events file (one or more runs): per run the seed, the best
individual's genome and walk (distance in the episode, fell, lateral drift, from its own
evaluation event), the total fitness at generation 0 and at the end, and the generation by
which 90 % of the total drop in best fitness was reached. Writes JSON and prints a
Markdown table.

    /usr/bin/python3 scripts/evolution_summary.py EVENTS.jsonl [--json OUT.json]
"""
import argparse
import json
import sys

from eros.io import read_json_lines, run_genes


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("events", help="`eros evolve` events file (JSON lines; one still being written is fine)")
    p.add_argument("--json", metavar="OUT.json", help="also write the summary as JSON")
    a = p.parse_args()
    runs = {}
    try:
        events = read_json_lines(a.events, growing=True)
    except (OSError, ValueError) as e:
        sys.exit(f"evolution_summary: {e}")
    for e in events:
        r = runs.setdefault(e.get("run_id", 0), {"evaluations": {}, "generations": []})
        if e["event"] == "run":
            r["seed"] = e["seed"]
            r["seconds"] = e.get("settings", {}).get("episode", {}).get("seconds")
            r["genes"] = [name for name, _, _ in run_genes(e)]
        elif e["event"] == "evaluation":
            r["evaluations"][e["index"]] = e
        elif e["event"] == "generation":
            r["generations"].append(e)
        elif e["event"] == "done":
            r["done"] = e
    summary = []
    for run_id, r in sorted(runs.items()):
        gens = r["generations"]
        first, last = gens[0]["best_fitness"]["total"], gens[-1]["best_fitness"]["total"]
        drop = first - last
        g90 = next((g["generation"] for g in gens if first - g["best_fitness"]["total"] >= 0.9 * drop), None) if drop > 0 else 0
        best = r["evaluations"][gens[-1]["best_id"]]
        summary.append({"run_id": run_id, "seed": r.get("seed"), "generations": gens[-1]["generation"],
                        "status": r.get("done", {}).get("status", "running"),
                        "best_genome": best["genome"], "best_fitness": best["fitness"],
                        "episode_seconds": r.get("seconds"),
                        "distance_m": best["distance_m"], "fell": best["fell"],
                        "lateral_drift_m": best["lateral_drift_m"],
                        "fitness_generation_0": first, "fitness_final": last,
                        "generation_90_percent_of_drop": g90})
    if a.json:
        with open(a.json, "w") as f:
            json.dump(summary, f, indent=1)
    lengths = sorted({f"{s['episode_seconds']:g} s" for s in summary if s["episode_seconds"] is not None})
    episode = " or ".join(lengths) if lengths else "the episode"
    names = runs[min(runs)].get("genes", []) if runs else []
    span = f"{names[0]}..{names[-1]}" if names else "S1..S7"
    print(f"| seed | generations | best genome ({span}) | distance in {episode} (m) | fell | drift (m) | "
          "fitness gen 0 → end | 90 % of drop by gen |")
    print("|---|---|---|---|---|---|---|---|")
    for s in summary:
        genome = ", ".join(f"{x:.3f}" for x in s["best_genome"])
        print(f"| {s['seed']} | {s['generations']} | {genome} | {s['distance_m']:.3f} | {s['fell']} | "
              f"{s['lateral_drift_m']:+.3f} | {s['fitness_generation_0']:.4f} → {s['fitness_final']:.4f} | "
              f"{s['generation_90_percent_of_drop']} |")
    ok = sum(1 for s in summary if s["distance_m"] >= 1.5 and not s["fell"])
    print(f"\n{ok} of {len(summary)} runs: best walks >= 1.5 m without falling")


if __name__ == "__main__":
    main()
