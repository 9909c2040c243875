"""Medians over runs of `eros bench` JSON lines, per Bullet precision; and the
float/double ratio of each run pair (runs alternate double, float). Prints a Markdown
table (scripts/bench.sh writes the runs and calls this).

    /usr/bin/python3 scripts/bench_summary.py RUNS.jsonl
"""
import argparse
import statistics
import sys

from eros.io import read_json_lines


def summarise(path):
    """Prints the table of the runs in PATH."""
    runs = read_json_lines(path)
    if not runs:
        sys.exit(f"bench_summary: {path} has no runs")
    by_precision = {}
    for r in runs:
        by_precision.setdefault(r["bullet_precision"], []).append(r)
    rows = {}
    for precision, rs in sorted(by_precision.items()):
        for r in rs:
            for c in r["standing_step_cost"]:
                key = f'{c["servo"]} @ {c["physics_step_s"]:.4f} s: us/step'
                rows.setdefault(key, {}).setdefault(precision, []).append(c["us_per_step"]["median"])
            rows.setdefault("world build+teardown us", {}).setdefault(precision, []).append(
                r["world_build_teardown_us"]["median"])
            rows.setdefault("bytes per world", {}).setdefault(precision, []).append(r["bytes_per_world"]["median"])
    precisions = sorted(by_precision)
    print(f'{len(runs)} runs, {runs[0]["cpu"]}, {runs[0]["hardware_threads"]} threads, {runs[0]["date_utc"][:10]}')
    print("| figure | " + " | ".join(f"{p} (median of {len(by_precision[p])})" for p in precisions) + " | float/double |")
    print("|---|" + "---|" * (len(precisions) + 1))
    for key, values in rows.items():
        medians = {p: statistics.median(values[p]) for p in precisions if p in values}
        ratio = ""
        if "float" in values and "double" in values:
            ratio = f'{statistics.median(f / d for f, d in zip(values["float"], values["double"])):.2f}'
        print(f"| {key} | " + " | ".join(f"{medians[p]:.1f}" for p in precisions) + f" | {ratio} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", help="`eros bench` output, one JSON line per run (e.g. results/bench-precision.jsonl)")
    summarise(parser.parse_args().runs)


if __name__ == "__main__":
    main()
