"""Two algorithms on the same problem, run by run: for each seed, the best fitness over
evaluations of each events file, the final best of the first (the reference, e.g. the
SSGA), and how many evaluations the second (e.g. CMA-ES) needed to reach it. Prints a
Markdown table and the medians, and draws the curves (best so far against evaluations,
every run of both) into a PNG.

    /usr/bin/python3 scripts/algorithm_race.py REFERENCE.jsonl CHALLENGER.jsonl --out race.png
        [--names SSGA CMA-ES] [--json race.json]

Runs are paired by their index (run r of both files; use the same --seed and --runs).
"""
import argparse
import json
import statistics
import sys

from eros.io import read_json_lines
from eros.plots.mpl import pyplot


def curves(path):
    """{run_id: [(evaluations, best so far)]}, from the generation events."""
    try:
        events = read_json_lines(path, growing=True)
    except (OSError, ValueError) as e:
        sys.exit(f"algorithm_race: {path}: {e}")
    runs = {}
    for e in events:
        if e.get("event") == "generation":
            runs.setdefault(e["run_id"], []).append((e["evaluations"], e["best_fitness"]["total"]))
    if not runs:
        sys.exit(f"algorithm_race: {path} has no generation events")
    for points in runs.values():  # the best so far (the SSGA's best never worsens; be sure for both)
        for i in range(1, len(points)):
            points[i] = (points[i][0], min(points[i][1], points[i - 1][1]))
    return runs


def reached(points, target):
    return next((n for n, best in points if best <= target), None)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("reference", help="events of the reference algorithm (its final best is the target)")
    p.add_argument("challenger", help="events of the other algorithm")
    p.add_argument("--names", nargs=2, default=["SSGA", "CMA-ES"], metavar=("REFERENCE", "CHALLENGER"))
    p.add_argument("--out", required=True, help="the PNG to write")
    p.add_argument("--json", help="also write the table as JSON")
    a = p.parse_args()
    ref, other = curves(a.reference), curves(a.challenger)
    rows = []
    for run_id in sorted(set(ref) & set(other)):
        target = ref[run_id][-1][1]
        rows.append({"run_id": run_id, "reference_final": target, "reference_evaluations": ref[run_id][-1][0],
                     "challenger_final": other[run_id][-1][1], "challenger_evaluations": other[run_id][-1][0],
                     "challenger_to_reach": reached(other[run_id], target),
                     "reference_to_reach": reached(ref[run_id], target)})
    if not rows:
        sys.exit("algorithm_race: the files have no run in common")
    r, c = a.names
    print(f"| run | {r} final best (evaluations) | {c} final best (evaluations) | {c} evaluations to reach {r}'s final | "
          f"{r} evaluations to reach it |")
    print("|---|---|---|---|---|")
    for row in rows:
        print(f"| {row['run_id']} | {row['reference_final']:.4f} ({row['reference_evaluations']}) | "
              f"{row['challenger_final']:.4f} ({row['challenger_evaluations']}) | "
              f"{row['challenger_to_reach'] if row['challenger_to_reach'] is not None else 'not reached'} | "
              f"{row['reference_to_reach']} |")
    budget = max(row["challenger_evaluations"] for row in rows)
    to_reach = [row["challenger_to_reach"] if row["challenger_to_reach"] is not None else float("inf") for row in rows]
    median = statistics.median(to_reach)
    print(f"\nmedian over {len(rows)} runs: {c} reaches {r}'s final best in "
          f"{median if median != float('inf') else 'more than ' + str(budget)} evaluations; "
          f"{r} took {statistics.median(row['reference_to_reach'] for row in rows)}; final best medians "
          f"{statistics.median(row['reference_final'] for row in rows):.4f} ({r}) and "
          f"{statistics.median(row['challenger_final'] for row in rows):.4f} ({c})")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    for runs, name, colour in ((ref, r, "tab:blue"), (other, c, "tab:red")):
        for k, run_id in enumerate(sorted(runs)):
            xs, ys = zip(*runs[run_id])
            ax.step(xs, ys, where="post", color=colour, alpha=0.7, label=name if k == 0 else None)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("best total fitness so far (lower is better)")
    ax.set_yscale("log")
    ax.set_title(f"{r} and {c}, run by run", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
