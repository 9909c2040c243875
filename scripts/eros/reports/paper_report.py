"""results/REPORT.md: each claim of the paper's experiments (Sect. 5, Figs. 8-13), our figure,
our numbers over seeds, and whether we agree, with the reason where not. Every number is
computed here from the files the experiments wrote (scripts/reproduce_paper.sh runs them all
and then this):

    /usr/bin/python3 scripts/paper_report.py --evolution EVENTS.jsonl --sls SLS/summary.json \\
        --trace PAPER_BEST.trace --out results/REPORT.md [--timings TIMINGS.json]

EVENTS.jsonl: `eros evolve --runs 5 --seed 1` (the paper's settings); SLS/summary.json:
scripts/sls_experiment.py; PAPER_BEST.trace: `eros eval --trace` of the paper's best
individual (the default genome). Figures are linked relative to the report's folder, where
reproduce_paper.sh puts them (fig8_5seeds.png, sls/, default_walk/).
"""
import argparse
import json
import math
import os
import statistics
import sys
import time

from eros.io import fig8_parts, fitness_weights, read_json_lines, read_trace
from eros.paper import PAPER_BEST_GENOME

# Fig. 12's joint pairs: (paper's name, Table 1 index right, left, the phase the paper gives).
FIG12_PAIRS = [("hip-x", 1, 3, 180), ("knee", 2, 4, 180), ("ankle-x", 7, 8, 180),
               ("hip-y", 5, 6, 0), ("ankle-y", 9, 10, 0)]
PHASE_TOLERANCE_DEG = 30  # as episode_test.cpp checks Fig. 12 on the walking body
EARLY_GENERATION = 50      # "the fitness total decreased significantly until 50-th generation"


def fail(message):
    sys.exit(f"paper_report: {message}")


def read_runs(path):
    """{run_id: {"run": run event, "generations": [generation events], "evaluations": {index: event}}}."""
    try:
        events = read_json_lines(path)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    runs = {}
    for e in events:
        r = runs.setdefault(e.get("run_id", 0), {"generations": [], "evaluations": {}})
        kind = e.get("event")
        if kind == "run":
            r["run"] = e
        elif kind == "generation":
            r["generations"].append(e)
        elif kind == "evaluation":
            r["evaluations"][e["index"]] = e
        elif kind == "done":
            r["done"] = e
    runs = {k: r for k, r in runs.items() if r["generations"] and "run" in r}
    if not runs:
        fail(f"{path}: no run with generations")
    return runs


def share_of_drop_by(values, generations, by):
    """The part of the whole drop (first - last) reached by generation `by` (1: all of it)."""
    drop = values[0] - values[-1]
    if drop <= 0:
        return None
    at = [v for g, v in zip(generations, values) if g <= by][-1]
    return (values[0] - at) / drop


def fig8(runs):
    rows = []
    for run_id, r in sorted(runs.items()):
        gens = r["generations"]
        g = [e["generation"] for e in gens]
        total = [e["best_fitness"]["total"] for e in gens]
        mean = [e["mean_fitness"] for e in gens]
        weights = fitness_weights(r["run"])
        stab, speed = zip(*(fig8_parts(weights, e["best_fitness"]) for e in gens))
        best = r["evaluations"][gens[-1]["best_id"]]
        at_early = [e for e in gens if e["generation"] <= EARLY_GENERATION][-1]
        early_best = r["evaluations"].get(at_early["best_id"])
        rows.append({"seed": r["run"]["seed"], "generations": g[-1], "total": (total[0], total[-1]),
                     "total_share_early": share_of_drop_by(total, g, EARLY_GENERATION),
                     "mean": (mean[0], mean[-1]), "mean_share_early": share_of_drop_by(mean, g, EARLY_GENERATION),
                     "stability": (stab[0], stab[-1]), "speed": (speed[0], speed[-1]),
                     "distance_early": early_best["distance_m"] if early_best else None,
                     "distance_final": best["distance_m"], "fell": best["fell"], "genome": best["genome"]})
    return rows


def phase_deg(a, b, dt):
    """Phase of b relative to a (degrees, -180..180] at a's strongest frequency."""
    import numpy  # python3-numpy comes with python3-matplotlib
    a = numpy.asarray(a) - numpy.mean(a)
    b = numpy.asarray(b) - numpy.mean(b)
    fa, fb = numpy.fft.rfft(a), numpy.fft.rfft(b)
    k = int(numpy.argmax(numpy.abs(fa[1:]))) + 1
    return math.degrees(numpy.angle(fb[k] / fa[k])), k / (len(a) * dt)


def fig12(trace_path, t0=4.0):
    header, ticks, result = read_trace(trace_path)
    late = [k for k in ticks if k["t"] >= t0]
    if len(late) < 100:
        fail(f"{trace_path}: fewer than 100 ticks after {t0} s")
    dt = late[1]["t"] - late[0]["t"]
    rows = []
    for name, right, left, expected in FIG12_PAIRS:
        phase, frequency = phase_deg([k["theta"][right - 1] for k in late], [k["theta"][left - 1] for k in late], dt)
        off = abs((abs(phase) - expected + 180) % 360 - 180)
        rows.append({"joint": name, "phase_deg": phase, "expected_deg": expected, "frequency_hz": frequency,
                     "agree": off <= PHASE_TOLERANCE_DEG})
    return rows, result, ticks


def mean_sd(values):
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def verdict(ok):
    return "**agree**" if ok else "**disagree**"


def verdict_of(agreeing, cases):
    """agree in every case, disagree in none, partly in between."""
    return "**agree**" if agreeing == cases else "**disagree**" if agreeing == 0 else "**partly**"


def degrees(x):
    return f"{round(x) + 0:+d}°"  # + 0: no "-0°"


def report(args):
    runs = read_runs(args.evolution)
    try:
        with open(args.sls) as f:
            sls = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{args.sls}: {e}")
    timings = {}
    if args.timings:
        try:
            with open(args.timings) as f:
                timings = json.load(f)
        except (OSError, ValueError) as e:
            fail(f"{args.timings}: {e}")
    e8 = fig8(runs)
    phases, walk, _ = fig12(args.trace)
    if walk is None:
        fail(f"{args.trace}: no trace_result line (a trace cut short?)")
    settings = runs[min(runs)]["run"]["settings"]
    ga, episode = settings["ga"], settings["episode"]
    n = len(e8)
    out = []
    w = out.append
    w("# The paper, reproduced")
    w("")
    w("Each claim of the paper's experiments (Sect. 5, Figs. 8–13) against this rebuild: our figure, "
      "our numbers over seeds, and whether we agree. Written by `scripts/paper_report.py` from the "
      "files `scripts/reproduce_paper.sh` makes; rerun that to regenerate every figure and this report.")
    w("")
    w(f"Settings (Table 4): population {ga['population']}, {ga['generations']} generations, "
      f"{episode['seconds']:g} s episodes, ε1, ε2, ε3 = {episode['fitness']['epsilon_pitch']:g}, "
      f"{episode['fitness']['epsilon_roll']:g}, {episode['fitness']['epsilon_velocity']:g}; "
      f"{n} seeds ({', '.join(str(r['seed']) for r in e8)}); the default physics (docs/physics.md). "
      "The robot, network and fitness are the readings of docs/paper.md.")
    if timings:
        total = sum(timings.values())
        w("")
        w(f"Reproduced on {time.strftime('%Y-%m-%d', time.gmtime())} in {total / 60:.1f} min on "
          f"{os.cpu_count()} cores after the build (" + ", ".join(f"{k} {v:.0f} s" for k, v in timings.items()) + ").")
    w("")
    w("| # | the paper says | figure | we measure | verdict |")
    w("|---|---|---|---|---|")

    # Claim 1: Fig. 8, steep drop until generation 50.
    total0 = [r["total"][0] for r in e8]
    total1 = [r["total"][1] for r in e8]
    rel_drop = [(a - b) / a for a, b in zip(total0, total1)]
    early = [r["total_share_early"] for r in e8 if r["total_share_early"] is not None]
    early_mean = [r["mean_share_early"] for r in e8 if r["mean_share_early"] is not None]
    m0 = [r["mean"][0] for r in e8]
    m1 = [r["mean"][1] for r in e8]
    significant = statistics.median(rel_drop) >= 0.2 and early and statistics.median(early) >= 0.8
    mean_shape = early_mean and statistics.median(early_mean) >= 0.8
    w(f"| 1 | Fig. 8: the total fitness falls significantly until generation {EARLY_GENERATION}, then levels | "
      "[fig8_5seeds.png](fig8_5seeds.png) | best: "
      f"{min(total0):.3f}–{max(total0):.3f} → {min(total1):.3f}–{max(total1):.3f} "
      f"(median drop {100 * statistics.median(rel_drop):.0f} %), "
      f"{100 * statistics.median(early):.0f} % of it (median) by generation {EARLY_GENERATION}; "
      f"population mean: {min(m0):.2f}–{max(m0):.2f} → {min(m1):.3f}–{max(m1):.3f}, "
      f"{100 * statistics.median(early_mean):.0f} % of its drop by generation {EARLY_GENERATION} | "
      f"{verdict(significant)} for the best"
      f"{'; the population mean has the paper shape' if mean_shape and not significant else ''} |")

    # Claim 2: stability and speed parts both decrease.
    stab_down = sum(r["stability"][1] < r["stability"][0] for r in e8)
    speed_down = sum(r["speed"][1] < r["speed"][0] for r in e8)
    w("| 2 | Fig. 8: the stability and the speed fitness also decrease | [fig8_5seeds.png](fig8_5seeds.png) | "
      f"speed part lower at the end in {speed_down}/{n} runs "
      f"({statistics.median([r['speed'][0] for r in e8]):.3f} → {statistics.median([r['speed'][1] for r in e8]):.3f},"
      f" medians); stability part lower in {stab_down}/{n} "
      f"({statistics.median([r['stability'][0] for r in e8]):.4f} → "
      f"{statistics.median([r['stability'][1] for r in e8]):.4f}) | "
      f"{verdict(speed_down == n and stab_down == n)} |")

    # Claim 3: a good walk by generation 50.
    ok_early = [r for r in e8 if r["distance_early"] is not None]
    d_early = [r["distance_early"] for r in ok_early]
    d_final = [r["distance_final"] for r in e8]
    near = sum(a >= 0.9 * b for a, b in zip(d_early, d_final))
    w(f"| 3 | a good walking pattern is reached by generation {EARLY_GENERATION} | [fig8_5seeds.png](fig8_5seeds.png) "
      f"| the best at generation {EARLY_GENERATION} walks {min(d_early):.2f}–{max(d_early):.2f} m in "
      f"{episode['seconds']:g} s, the final best {min(d_final):.2f}–{max(d_final):.2f} m; within 90 % of the final "
      f"distance in {near}/{len(d_early)} runs | {verdict(near == len(d_early))} |")

    # Claim 4: the paper's best individual walks.
    w(f"| 4 | the best individual S1–S7 = {', '.join(f'{g:.3f}' for g in PAPER_BEST_GENOME)} is the robot's walk | "
      "[default_walk/strip.png](default_walk/strip.png), [walk.gif](default_walk/walk.gif) | "
      f"walks {walk['distance_m']:.2f} m in {walk['sim_seconds']:g} s, "
      f"{'falls' if walk['fell'] else 'upright'}, drift {walk['lateral_drift_m']:+.2f} m, fitness "
      f"{walk['fitness']['total']:.4f}; our evolutions find better ({statistics.median(total1):.4f}, "
      f"{statistics.median(d_final):.2f} m): the genome is tied to the paper's network, which Fig. 4 lost | "
      f"{verdict(not walk['fell'] and walk['distance_m'] > 1.0)} (it walks; not the optimum here) |")

    # Claims 5-7: the SLS (Figs. 9-11), from the paired seeds of sls_experiment.
    paired = sls["paired_sls_minus_off"]
    seeds = sls["seeds"]
    pushes = sorted(paired, key=float)

    def paired_text(key, digits):
        return "; ".join(f"{float(p):g} N: {paired[p][key]['mean']:+.{digits}f} ({paired[p][key]['seeds_better']}/"
                         f"{seeds} seeds better)" for p in pushes)

    def better_at(key):
        return sum(paired[p][key]["seeds_better"] > seeds / 2 for p in pushes)

    def where(key):
        good = [f"{float(p):g} N" for p in pushes if paired[p][key]["seeds_better"] > seeds / 2]
        return f" (better at {', '.join(good)})" if 0 < len(good) < len(pushes) else ""

    falls = "; ".join(f"{float(p):g} N: {sls['arms'][p]['off']['falls']} → {sls['arms'][p]['sls']['falls']}"
                      for p in pushes)
    w("| 5 | Fig. 9: with the SLS the robot walks farther | [sls/fig9_distance.png](sls/fig9_distance.png) | "
      f"distance, SLS − without, paired over {seeds} disturbance seeds (a seed is better with the SLS when it "
      f"walks farther): {paired_text('distance_m', 3)} m; falls without → with: {falls} | "
      f"{verdict_of(better_at('distance_m'), len(pushes))}{where('distance_m')} |")
    for number, figure, name, keys, unit in (
            (6, "fig10_angular_velocity", "Fig. 10: with the SLS the angular velocity oscillates less (roll and pitch)",
             (("pitch rate", "rms_pitch_rate_rad_s"), ("roll rate", "rms_roll_rate_rad_s")), "rad/s"),
            (7, "fig11_tilt", "Fig. 11: with the SLS the tilt oscillates less (roll and pitch)",
             (("pitch", "rms_pitch_rad"), ("roll", "rms_roll_rad")), "rad")):
        measured = "; ".join(f"RMS {label}: {paired_text(key, 4)} {unit}" for label, key in keys)
        agreeing = sum(better_at(key) for _, key in keys)
        detail = ", ".join(f"{label} {'smaller' if better_at(key) == len(pushes) else 'not smaller' if better_at(key) == 0 else 'mixed'}"
                           for label, key in keys)
        w(f"| {number} | {name} | [sls/{figure}.png](sls/{figure}.png) | {measured} | "
          f"{verdict_of(agreeing, len(keys) * len(pushes))}: {detail} |")
    arms = sls["arms"]
    learned_better = sum(arms[p]["sls"]["distance_m"]["mean"] > arms[p]["fixed"]["distance_m"]["mean"] and
                         arms[p]["sls"]["falls"] <= arms[p]["fixed"]["falls"] for p in pushes)
    w("| 8 | the SLS is effective because its weights are learned online | [sls/summary_bars.png](sls/summary_bars.png) | "
      "distance (falls) without feedback / the same feedback with its gains frozen / learning: "
      + "; ".join(f"{float(p):g} N: {arms[p]['off']['distance_m']['mean']:.3f} ({arms[p]['off']['falls']}) / "
                  f"{arms[p]['fixed']['distance_m']['mean']:.3f} ({arms[p]['fixed']['falls']}) / "
                  f"{arms[p]['sls']['distance_m']['mean']:.3f} ({arms[p]['sls']['falls']}) m" for p in pushes)
      + f"; learning is farther without more falls at {learned_better} of {len(pushes)} push levels | "
      f"{verdict_of(learned_better, len(pushes))} |")

    # Claim 9: Fig. 12 phases.
    ok12 = all(p["agree"] for p in phases)
    w("| 9 | Fig. 12: hip-x, knee and ankle-x 180° apart between the legs; hip-y and ankle-y in phase | "
      "[default_walk/cpg.png](default_walk/cpg.png) | the coupled neurons' outputs θ while walking (t ≥ 4 s): "
      + ", ".join(f"{p['joint']} {degrees(p['phase_deg'])}" for p in phases)
      + f" (right vs left, at {phases[0]['frequency_hz']:.2f} Hz) | {verdict(ok12)} (±{PHASE_TOLERANCE_DEG}°) |")

    # Claim 10: Fig. 13.
    w("| 10 | Fig. 13: the robot walks in the simulation | [default_walk/strip.png](default_walk/strip.png), "
      "[default_walk/walk.gif](default_walk/walk.gif), `default_walk/replay.html` (3D) | the paper's best in Bullet: "
      f"{walk['distance_m']:.2f} m, {walk['mean_velocity_mps']:.3f} m/s | "
      f"{verdict(not walk['fell'])} (Bullet, not ODE) |")
    table = [line for line in out if line.startswith("| ") and line[2].isdigit()]
    counts = {v: sum(f"**{v}**" in line for line in table) for v in ("agree", "partly", "disagree")}
    out.insert(out.index("| # | the paper says | figure | we measure | verdict |"),
               f"Of the paper's {len(table)} claims here we agree with {counts['agree']}, partly with "
               f"{counts['partly']}, and disagree with {counts['disagree']}.\n")
    w("")
    w("## Per seed (Fig. 8)")
    w("")
    w("| seed | best fitness gen 0 → end | share of drop by gen 50 | mean fitness gen 0 → end | "
      "stability part | speed part | distance at gen 50 → end (m) | best genome |")
    w("|---|---|---|---|---|---|---|---|")
    for r in e8:
        share = "—" if r["total_share_early"] is None else f"{100 * r['total_share_early']:.0f} %"
        de = "—" if r["distance_early"] is None else f"{r['distance_early']:.3f}"
        w(f"| {r['seed']} | {r['total'][0]:.4f} → {r['total'][1]:.4f} | {share} | {r['mean'][0]:.3f} → "
          f"{r['mean'][1]:.4f} | {r['stability'][0]:.4f} → {r['stability'][1]:.4f} | {r['speed'][0]:.4f} → "
          f"{r['speed'][1]:.4f} | {de} → {r['distance_final']:.3f} | {', '.join(f'{g:.3f}' for g in r['genome'])} |")
    w("")
    w("## Where we disagree, and why")
    w("")
    w("- **Fig. 8's steep early drop** (claim 1): a random population of S1–S7 in the paper's range "
      "[1.0, 2.5] under our reading of the lost Fig. 4 network already holds walkers, so the best starts "
      "near a good walk and the GA refines its speed; the population's mean, which starts among falls, "
      "drops the way the paper's curve does (docs/evolution.md, \"Why our Fig. 8 is flatter\").")
    w("- **The paper's genome is not our optimum** (claim 4): the seven weights only mean what the "
      "paper's network makes of them; ours is a checked reading (docs/paper.md part two), and the "
      "evolutions under it push S2, S7 to the range's minimum and S3–S5 to its maximum.")
    w("- **The SLS** (claims 5–8): what steadies the walk is the Eq. 11 feedback of tilt and angular "
      "velocity into the joints, at the strength chosen for the converged physics on development seeds "
      "(docs/sls.md, \"Its strength\"; twice that strength, chosen on the earlier physics, raised the roll). "
      "Its gains frozen at their start steady it as much; the learning adds distance, not steadiness. The "
      "learning rule (Eqs. 14–18) is the gradient of the network's own output error with the sensor reading "
      "in its place; it would lower a sensor's oscillation only if raising a gain q_k lowered sensor k, but "
      "through Eq. 11 a gain acts on joints, not on its own sensor (docs/sls.md, docs/paper.md §6).")
    w("- **ODE vs Bullet**: the paper simulated in ODE; our physics is Bullet with the servos' PD law "
      "and the contacts solved to convergence, checked against a 0.5 ms reference (docs/physics.md).")
    w("")
    w("Inputs (`raw/` is not kept in git; reproduce_paper.sh makes it): `" + "`, `".join(os.path.relpath(p, os.path.dirname(os.path.abspath(args.out)))
                              for p in (args.evolution, args.sls, args.trace)) + "`.")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--evolution", required=True, help="events of the paper's evolution (several seeds)")
    p.add_argument("--sls", required=True, help="scripts/sls_experiment.py's summary.json")
    p.add_argument("--trace", required=True, help="`eros eval --trace` of the paper's best individual")
    p.add_argument("--out", required=True, help="the report (Markdown)")
    p.add_argument("--timings", help="JSON {stage: seconds} to say how long reproducing took")
    args = p.parse_args()
    text = report(args)  # everything read and checked before the report is opened
    temp = f"{args.out}.{os.getpid()}.tmp"
    try:
        with open(temp, "w") as f:
            f.write(text)
        os.replace(temp, args.out)
    except OSError as e:
        fail(f"cannot write {args.out}: {e.strerror}")
    print(f"paper_report: wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
