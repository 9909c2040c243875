"""Does a walker walk where told? The goals of docs/controller.md ("Walk where told"), on
flat ground with sensor noise, on --seeds noise seeds from --seed (seeds no one tuned on):

  turn    a ±90° turn command (0.4 rad/s after 3 s of straight walking): the heading within
          10° of it 10 s after the command, no fall;
  arc     0.2 m/s at ±0.2 rad/s (a 1 m radius) for 15 s after 3 s: the radius of the walked
          arc (a circle fitted to the torso's track) within 25 % of 1 m, no fall;
  go_to   the points 2 m away at 0°, ±45°, ±90°: within 0.2 m of the point at 15 s, no fall;
  straight  told to walk straight (0.27 m/s, no turn) for 9 s: at least 0.2 m/s, at least
          95 % of the paper's best genome's distance (its own walk, the same noise), and a
          lateral drift of at most 5 % of the distance.

    scripts/command_check.py GENOME_FILE [--eros build/eros] [--seeds 3] [--seed 91000]
        [--json FILE] [--markdown FILE] [--require]

GENOME_FILE is {name, genome, episode} (results/command/); its episode settings (extra genes)
apply to every check. Prints a Markdown table; --require exits 1 unless every goal is met.
The episodes go through one `eros serve`, the arcs through `eros eval --trace`."""
import argparse
import json
import math
import os
import sys
import tempfile

from eros.client import add_eros_argument, require_eros, run_eval, Server, ServerError, EvalError
from eros.experiments.battery import merge
from eros.io import GenomeFileError, read_genome_file, read_trace
from eros.paper import PAPER_BEST_GENOME

NOISE = {"tilt_noise_rad": 0.01, "rate_noise_rad_s": 0.05, "sole_noise_n": 0.5}  # as the battery's
TURN_RATE = 0.4
POINTS_DEG = (0, 45, -45, 90, -90)


def follow(schedule):
    return {"kind": "follow", "schedule": [{"start_s": s, "forward_mps": v, "turn_rate_rad_s": w} for s, v, w in schedule]}


def turn_task(sign):
    end = 3 + (math.pi / 2) / TURN_RATE
    return follow([(0, 0.2, 0), (3, 0.2, sign * TURN_RATE), (end, 0.2, 0)])


def arc_task(sign):
    return follow([(0, 0.2, 0), (3, 0.2, sign * 0.2)])


def fitted_radius(points):
    """The radius of the least-squares circle through POINTS [(x, y)] (the algebraic fit:
    x² + y² + D x + E y + F = 0), from the normal equations by Cramer's rule."""
    sums = [[0.0] * 3 for _ in range(3)]
    rhs = [0.0] * 3
    for x, y in points:
        row, b = (x, y, 1.0), -(x * x + y * y)
        for i in range(3):
            rhs[i] += row[i] * b
            for j in range(3):
                sums[i][j] += row[i] * row[j]

    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(sums)
    if abs(d) < 1e-12:
        return math.inf  # a straight line
    solved = []
    for k in range(3):
        m = [row[:] for row in sums]
        for i in range(3):
            m[i][k] = rhs[i]
        solved.append(det(m) / d)
    D, E, F = solved
    return math.sqrt(max(0.0, D * D / 4 + E * E / 4 - F))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("genome_file", help="the walker: {name, genome, episode}")
    add_eros_argument(p)
    p.add_argument("--seeds", type=int, default=3, help="noise seeds per check (default 3)")
    p.add_argument("--seed", type=int, default=91000, help="the first noise seed (default 91000)")
    p.add_argument("--threads", type=int, default=0, help="eros serve worker threads (default: all cores)")
    p.add_argument("--json", help="write every check's numbers to this file")
    p.add_argument("--markdown", help="write the table to this file too")
    p.add_argument("--require", action="store_true", help="exit 1 unless every goal is met")
    a = p.parse_args()
    if a.seeds < 1 or a.seed < 0 or a.threads < 0:
        sys.exit("command_check: --seeds must be at least 1, --seed and --threads at least 0")
    eros = require_eros(a.eros, "command_check")
    try:
        walker = read_genome_file(a.genome_file)
    except GenomeFileError as e:
        sys.exit(f"command_check: {e}")
    seeds = range(a.seed, a.seed + a.seeds)

    def episode(task, seed, seconds):
        return merge(walker["episode"], {"seconds": seconds, "disturbance": dict(NOISE, seed=seed), "task": task})

    rows = []
    try:
        with Server(eros, threads=a.threads) as server:
            checks = [(f"turn {'+' if s > 0 else '-'}90°", turn_task(s), 13.0, s) for s in (1, -1)]
            checks += [(f"go_to {d:+d}°", {"kind": "go_to", "target_x_m": 2 * math.cos(math.radians(d)),
                                          "target_y_m": 2 * math.sin(math.radians(d))}, 15.0, d) for d in POINTS_DEG]
            jobs = [(walker["genome"], {"episode": episode(task, seed, seconds)}) for _, task, seconds, _ in checks for seed in seeds]
            told = episode(follow([(0, 0.27, 0)]), 0, 9.0)
            straight = [(g, {"episode": merge(e, {"seconds": 9.0, "disturbance": dict(NOISE, seed=seed)})})
                        for g, e in ((walker["genome"], told), (PAPER_BEST_GENOME, {})) for seed in seeds]
            results = server.evaluate_episodes(jobs + straight)
    except (ServerError, OSError) as e:
        sys.exit(f"command_check: {e}")
    n = a.seeds
    for c, (name, task, seconds, what) in enumerate(checks):
        runs = results[c * n:(c + 1) * n]
        fell = sum(r["fell"] for r in runs)
        if name.startswith("turn"):
            errors = [abs(math.degrees(r["task"]["final_heading_rad"]) - 90 * what) for r in runs]
            rows.append({"check": name, "falls": fell, "value": max(errors), "unit": "° heading error at 10 s (worst)",
                         "met": fell == 0 and max(errors) <= 10})
        else:
            left = [r["task"]["distance_left_m"] for r in runs]
            rows.append({"check": name, "falls": fell, "value": max(left), "unit": "m left at 15 s (worst)",
                         "met": fell == 0 and max(left) <= 0.2})
    for sign in (1, -1):
        radii, falls = [], 0
        for seed in seeds:
            with tempfile.TemporaryDirectory() as tmp:
                trace = os.path.join(tmp, "arc.trace")
                try:
                    r = run_eval(eros, walker["genome"], seconds=18, trace=trace,
                                 settings=episode(arc_task(sign), seed, 18.0))
                except EvalError as e:
                    sys.exit(f"command_check: {e}")
                _, ticks, _ = read_trace(trace)
            falls += r["fell"]
            radii.append(fitted_radius([t["torso_position_m"][:2] for t in ticks if t["t"] >= 4.0]))
        worst = max(abs(r - 1) for r in radii)
        rows.append({"check": f"arc {'left' if sign > 0 else 'right'} (1 m)", "falls": falls, "value": max(radii, key=lambda r: abs(r - 1)),
                     "unit": "m fitted radius (farthest from 1 m)", "met": falls == 0 and worst <= 0.25})
    mine, paper = results[len(jobs):len(jobs) + n], results[len(jobs) + n:]
    speed = min(r["distance_m"] / 9.0 for r in mine)
    paper_mean = sum(r["distance_m"] for r in paper) / n
    straight_enough = all(abs(r["lateral_drift_m"]) <= 0.05 * max(r["distance_m"], 1e-9) for r in mine)
    rows.append({"check": "straight (told to)", "falls": sum(r["fell"] for r in mine), "value": speed, "unit": "m/s (slowest)",
                 "met": (speed >= 0.2 and min(r["distance_m"] for r in mine) >= 0.95 * paper_mean and straight_enough
                         and not any(r["fell"] for r in mine)),
                 "distance_m": [r["distance_m"] for r in mine], "drift_m": [r["lateral_drift_m"] for r in mine],
                 "paper_distance_m": [r["distance_m"] for r in paper], "paper_drift_m": [r["lateral_drift_m"] for r in paper]})
    table = [f"Walker: {walker['name']} ({a.genome_file}); noise seeds {a.seed}..{a.seed + n - 1}; "
             f"sensor noise {NOISE['tilt_noise_rad']} rad, {NOISE['rate_noise_rad_s']} rad/s, {NOISE['sole_noise_n']} N.", "",
             "| check | falls | measured | goal met |", "|---|---|---|---|"]
    for r in rows:
        table.append(f"| {r['check']} | {r['falls']}/{n} | {r['value']:.3f} {r['unit']} | {'yes' if r['met'] else 'no'} |")
    s = rows[-1]
    table += ["", f"Told to walk straight, 9 s: distance {', '.join(f'{d:.2f}' for d in s['distance_m'])} m, drift "
              f"{', '.join(f'{d:+.3f}' for d in s['drift_m'])} m; the paper's best on the same noise: "
              f"{', '.join(f'{d:.2f}' for d in s['paper_distance_m'])} m, drift {', '.join(f'{d:+.3f}' for d in s['paper_drift_m'])} m."]
    text = "\n".join(table) + "\n"
    print(text, end="")
    for path, content in ((a.markdown, text), (a.json, json.dumps({"walker": walker["name"], "seeds": list(seeds), "rows": rows}, indent=1) + "\n")):
        if path:
            try:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(content)
            except OSError as e:
                sys.exit(f"command_check: cannot write '{path}': {e.strerror}")
    return 1 if a.require and not all(r["met"] for r in rows) else 0
