"""The with/without-SLS experiment (the paper's Figs. 9-11), reproducible from one command.

For every seed and push level, the same evolved genome walks 9 s in three arms that meet
exactly the same disturbances (pushes and sensor-noise stream come from the seed alone):
  off    no SLS (the evolved gait with the walk's fixed feedback only)
  sls    the SLS: Eq. (11) feedback, gains q learned online by the Elman network
  fixed  the SLS feedback with learning switched off (eta = 0): what the learning adds
Then the SLS variants that the paper leaves open (waiting time, learning rates) at the
middle push level. Everything goes to OUT: summary.json, summary.md, fig9_distance.png,
fig10_angular_velocity.png, fig11_tilt.png (one representative seed) and summary_bars.png.
The episodes run through one `eros serve` (per-request episode settings, docs/server.md);
the two traced episodes of the figures through `eros eval --trace`.

    /usr/bin/python3 scripts/sls_experiment.py [--eros build/eros] [--genome S1,..,S7 |
        --evolution results/evolution_5seeds.json] [--seeds 20] [--out results/sls] [--jobs N]
"""
import argparse
import json
import math
import os
import statistics
import sys
import tempfile

from eros.checkout import REPO
from eros.client import add_eros_argument, EvalError, require_eros, run_eval, Server, ServerError
from eros.io import trace as trace_io
from eros.plots.mpl import pyplot

plt = pyplot()

# The disturbances, fixed before any SLS result was seen except the push-level calibration
# of docs/sls.md (levels chosen so that the off arm ranges from no falls to most falling).
PUSH_FORCES_N = [0.0, 2.0, 4.0]
DISTURBANCE = {"push_count": 3, "push_duration_s": 0.1, "push_start_s": 3.0,
               "tilt_noise_rad": 0.005, "rate_noise_rad_s": 0.05, "sole_noise_n": 0.3}
FROZEN = {"eta_w": 0.0, "eta_v": 0.0, "eta_u": 0.0}
ARMS = {"off": None, "sls": {}, "fixed": FROZEN}
VARIANT_FORCE_N = 2.0
VARIANTS = {
    "waiting 10 ms": {"learning_period_s": 0.01},
    "waiting 50 ms": {"learning_period_s": 0.05},
    "waiting 100 ms": {"learning_period_s": 0.1},
    "rates x10": {"eta_w": 0.1, "eta_v": 0.2, "eta_u": 0.2},
    "rates x100": {"eta_w": 1.0, "eta_v": 2.0, "eta_u": 2.0},
    "scales x2": {"tilt_scale_rad": 0.1, "rate_scale_rad_s": 1.0, "sole_scale_n": 14.72},
    "gyro low-pass 20 ms": {"rate_filter_s": 0.02},
    "gyro low-pass 20 ms, learning off": dict(FROZEN, rate_filter_s=0.02),
}
METRICS = [("distance_m", "distance at 9 s (m)"), ("rms_pitch_rate_rad_s", "RMS pitch rate (rad/s)"),
           ("rms_roll_rate_rad_s", "RMS roll rate (rad/s)"), ("rms_pitch_rad", "RMS pitch (rad)"),
           ("rms_roll_rad", "RMS roll (rad)")]


def default_genome(evolution_path):
    with open(evolution_path) as f:
        runs = json.load(f)
    best = min(runs, key=lambda r: r["best_fitness"]["total"])
    name = os.path.relpath(evolution_path, REPO)
    return best["best_genome"], f"{name}: best of seed {best['seed']}"


def settings_for(seed, force_n, sls):
    settings = {"disturbance": dict(DISTURBANCE, seed=seed, push_force_n=force_n)}
    if sls is not None:
        settings["sls"] = dict(sls, enabled=True)
    return settings


def run_episodes(eros, genome, settings, jobs):
    """The flat result of GENOME under each of SETTINGS (eval --settings overrides), through eros serve."""
    threads = jobs or os.cpu_count() or 1
    with Server(eros, threads=threads, connections=2 * threads) as server:
        return [flatten(r) for r in server.evaluate_episodes([(genome, {"episode": s}) for s in settings])]


def run_traced(eros, genome, settings, trace):
    """One episode through `eros eval --trace TRACE` (the server does not trace)."""
    return flatten(run_eval(eros, genome, settings=settings, trace=trace))


def flatten(result):
    flat = {"distance_m": result["distance_m"], "fell": result["fell"], "fall_time_s": result["fall_time_s"]}
    flat.update(result["oscillation"])
    if result["sls"]:
        flat["final_q"] = result["sls"]["final_q"]
        flat["mean_error"] = result["sls"]["mean_error"]
    return flat


def summarise(rows):
    out = {"episodes": len(rows), "falls": sum(r["fell"] for r in rows)}
    for key, _ in METRICS:
        values = [r[key] for r in rows]
        out[key] = {"mean": statistics.fmean(values), "sd": statistics.stdev(values) if len(values) > 1 else 0.0}
    if rows and "mean_error" in rows[0]:
        out["mean_error"] = statistics.fmean(r["mean_error"] for r in rows)
    return out


def read_trace(path):
    return trace_io.read_trace(path)[1]  # the ticks


def figure_pair(traces, series, ylabels, title, path):
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 2.6 * len(series)), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, extract, ylabel in zip(axes, series, ylabels):
        for arm, style, width in (("sls", "tab:blue", 0.9), ("off", "black", 0.6)):  # off on top, thin
            ticks = traces[arm]
            ax.plot([t["t"] for t in ticks], [extract(t) for t in ticks], color=style, lw=width,
                    label="without SLS" if arm == "off" else "with SLS")
        pushes = [t["t"] for t in traces["off"] if any(abs(v) > 0 for v in t["push_force_n"])]
        for p in pushes[::25]:
            ax.axvline(p, color="tab:red", alpha=0.15, lw=3)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper left")
    axes[0].set_title(title)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def bars(summary, path):
    fig, axes = plt.subplots(1, len(METRICS) + 1, figsize=(18, 3.6))
    forces = [str(f) for f in PUSH_FORCES_N]
    width = 0.27
    for i, arm in enumerate(ARMS):
        xs = [k + (i - 1) * width for k in range(len(forces))]
        for ax, (key, label) in zip(axes, METRICS):
            ax.bar(xs, [summary["arms"][f][arm][key]["mean"] for f in forces], width,
                   yerr=[summary["arms"][f][arm][key]["sd"] for f in forces], capsize=2, label=arm)
            ax.set_title(label, fontsize=9)
        axes[-1].bar(xs, [summary["arms"][f][arm]["falls"] for f in forces], width, label=arm)
    axes[-1].set_title(f"falls of {summary['seeds']}", fontsize=9)
    for ax in axes:
        ax.set_xticks(range(len(forces)))
        ax.set_xticklabels([f"{f} N" for f in forces])
        ax.set_xlabel("push force")
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"without (off) vs with SLS (sls) vs SLS feedback without learning (fixed): mean ± sd over "
                 f"{summary['seeds']} seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markdown(summary):
    def cells(s):
        return f"{s['falls']}/{s['episodes']} | " + " | ".join(
            f"{s[key]['mean']:.4f} ± {s[key]['sd']:.4f}" for key, _ in METRICS) + " |"

    header = " | ".join(label for _, label in METRICS)
    lines = [f"genome: {summary['genome']} ({summary['genome_source']}); {summary['seeds']} seeds; "
             f"disturbances: {json.dumps(summary['disturbance'])}", "",
             f"| push (N) | arm | falls | {header} |", "|---|---|---|" + "---|" * len(METRICS)]
    for force, arms in summary["arms"].items():
        lines += [f"| {force} | {arm} | " + cells(s) for arm, s in arms.items()]
    lines += ["", f"SLS variants at {VARIANT_FORCE_N} N (compare with the sls arm above):", "",
              f"| variant | falls | {header} |", "|---|---|" + "---|" * len(METRICS)]
    lines += [f"| {name} | " + cells(s) for name, s in summary["variants"].items()]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(parser)
    parser.add_argument("--genome", help="S1..S7, comma-separated (default: the best of --evolution)")
    parser.add_argument("--evolution", default=os.path.join(REPO, "results", "evolution_5seeds.json"),
                        help="evolution summary (scripts/evolution_summary.py --json) whose best genome walks "
                             "(default results/evolution_5seeds.json)")
    parser.add_argument("--seeds", type=int, default=20, help="disturbance seeds 0..N-1 (at least 10; default 20)")
    parser.add_argument("--out", default=os.path.join(REPO, "results", "sls"),
                        help="output folder (default results/sls)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="eros serve worker threads (default: all cores)")
    args = parser.parse_args()
    if args.seeds < 2:
        sys.exit("--seeds must be at least 2 (the issue asks for at least 10)")
    require_eros(args.eros, "sls_experiment")
    if args.genome:
        genome, source = [float(g) for g in args.genome.split(",")], "--genome"
        if len(genome) != 7:
            sys.exit("--genome needs 7 numbers")
    else:
        genome, source = default_genome(args.evolution)
    os.makedirs(args.out, exist_ok=True)

    jobs = [(str(f), arm, seed, settings_for(seed, f, sls)) for f in PUSH_FORCES_N for arm, sls in ARMS.items()
            for seed in range(args.seeds)]
    jobs += [(str(VARIANT_FORCE_N), name, seed, settings_for(seed, VARIANT_FORCE_N, sls))
             for name, sls in VARIANTS.items() for seed in range(args.seeds)]
    print(f"sls_experiment: {len(jobs)} episodes through eros serve on {args.jobs} threads", file=sys.stderr)
    try:
        results = run_episodes(args.eros, genome, [job[3] for job in jobs], args.jobs)
    except ServerError as e:
        sys.exit(f"sls_experiment: {e}")
    rows = {}
    for (force, arm, seed, _), result in zip(jobs, results):
        rows.setdefault((force, arm), []).append(dict(result, seed=seed))

    summary = {"genome": genome, "genome_source": source, "seeds": args.seeds,
               "disturbance": dict(DISTURBANCE, push_forces_n=PUSH_FORCES_N),
               "arms": {str(f): {arm: summarise(rows[(str(f), arm)]) for arm in ARMS} for f in PUSH_FORCES_N},
               "variants": {name: summarise(rows[(str(VARIANT_FORCE_N), name)]) for name in VARIANTS},
               "per_episode": {f"{force} N {arm}": r for (force, arm), r in rows.items()},
               "command": "scripts/sls_experiment.sh"}
    # Paired differences (same seed, same disturbances): sls − off.
    summary["paired_sls_minus_off"] = {}
    for f in PUSH_FORCES_N:
        off, sls = rows[(str(f), "off")], rows[(str(f), "sls")]
        diffs = {key: [b[key] - a[key] for a, b in zip(off, sls)] for key, _ in METRICS}
        summary["paired_sls_minus_off"][str(f)] = {
            key: {"mean": statistics.fmean(d), "sd": statistics.stdev(d),
                  "seeds_better": sum((x > 0) if key == "distance_m" else (x < 0) for x in d)}
            for key, d in diffs.items()}
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write(markdown(summary))

    # Figures 9-11: the representative seed (seed 0) at the variant push level, both arms.
    traces = {}
    with tempfile.TemporaryDirectory() as tmp:
        for arm in ("off", "sls"):
            path = os.path.join(tmp, f"{arm}.jsonl")
            try:
                run_traced(args.eros, genome, settings_for(0, VARIANT_FORCE_N, ARMS[arm]), path)
            except EvalError as e:
                sys.exit(f"sls_experiment: {e}")
            traces[arm] = read_trace(path)
    start_x = {arm: ticks[0]["torso_position_m"][0] for arm, ticks in traces.items()}
    figure_pair(traces, [lambda t: t["torso_position_m"][0] - start_x["off"]], ["forward distance (m)"],
                f"Fig. 9 style: walking length, seed 0, pushes {VARIANT_FORCE_N} N (red)",
                os.path.join(args.out, "fig9_distance.png"))
    figure_pair(traces, [lambda t: t["angular_velocity_rad_s"][0], lambda t: t["angular_velocity_rad_s"][1]],
                ["roll rate (rad/s)", "pitch rate (rad/s)"], "Fig. 10 style: torso angular velocity",
                os.path.join(args.out, "fig10_angular_velocity.png"))
    figure_pair(traces, [lambda t: t["torso_roll_rad"], lambda t: t["torso_pitch_rad"]],
                ["roll (rad)", "pitch (rad)"], "Fig. 11 style: torso tilt", os.path.join(args.out, "fig11_tilt.png"))
    bars(summary, os.path.join(args.out, "summary_bars.png"))
    print(markdown(summary))
    if any(math.isnan(v["mean"]) for arms in summary["arms"].values() for s in arms.values()
           for k, v in s.items() if isinstance(v, dict)):
        sys.exit("sls_experiment: a metric is NaN")


if __name__ == "__main__":
    main()
