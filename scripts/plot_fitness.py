#!/usr/bin/python3
"""Fig. 8 from `eros evolve` events: the best individual's total fitness per generation
with its stability part (ε1·σ̄_pitch + ε2·σ̄_roll) and speed part (ε3·v̄′), for one run, or
the mean and spread (min–max band) over several runs (every run in every file given).
With --follow it re-reads growing files and refreshes the PNG until interrupted, for
overnight runs.

    /usr/bin/python3 scripts/plot_fitness.py EVENTS.jsonl [MORE.jsonl ...] --out fig8.png [--follow [SECONDS]]
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import eroslib  # noqa: E402

plt = eroslib.pyplot()


def read_runs(paths):
    """{(path, run_id): {"eps": (e1, e2, e3), "generations": {g: best_fitness}}}; partial last lines are skipped."""
    runs = {}
    for path in paths:
        try:
            events = eroslib.read_json_lines(path, growing=True)  # a line still being written is left out
        except OSError as e:
            sys.exit(f"plot_fitness: cannot read {path}: {e.strerror}")
        except ValueError as e:
            sys.exit(f"plot_fitness: {e}")
        for event in events:
            key = (path, event.get("run_id", 0))
            if event.get("event") == "run":
                f = event["settings"]["episode"]["fitness"]
                runs[key] = {"eps": (f["epsilon_pitch"], f["epsilon_roll"], f["epsilon_velocity"]), "generations": {}}
            elif event.get("event") == "generation" and key in runs:
                runs[key]["generations"][event["generation"]] = event["best_fitness"]
    return {k: v for k, v in runs.items() if v["generations"]}


def parts(run):
    e1, e2, e3 = run["eps"]
    gens = sorted(run["generations"])
    best = [run["generations"][g] for g in gens]
    total = [b["total"] for b in best]
    stability = [e1 * b["tilt_pitch"] + e2 * b["tilt_roll"] for b in best]
    speed = [e3 * b["velocity_shortfall"] for b in best]
    return gens, total, stability, speed


def plot(paths, out):
    runs = read_runs(paths)
    if not runs:
        print("plot_fitness: no generation events yet", file=sys.stderr)
        return False
    fig, ax = plt.subplots(figsize=(8, 5))
    colours = {"total": "k", "stability": "tab:blue", "speed": "tab:red"}
    labels = {"total": "total fitness f", "stability": "stability ε1·σ̄pitch + ε2·σ̄roll", "speed": "speed ε3·v̄′"}
    series = [parts(r) for r in runs.values()]
    if len(series) == 1:
        gens, total, stability, speed = series[0]
        for name, values in (("total", total), ("stability", stability), ("speed", speed)):
            ax.plot(gens, values, color=colours[name], label=labels[name])
        title = "best individual per generation"
    else:
        common = min(len(s[0]) for s in series)
        gens = series[0][0][:common]
        for k, name in ((1, "total"), (2, "stability"), (3, "speed")):
            columns = list(zip(*[s[k][:common] for s in series]))
            mean = [sum(c) / len(c) for c in columns]
            ax.plot(gens, mean, color=colours[name], label=labels[name] + " (mean)")
            ax.fill_between(gens, [min(c) for c in columns], [max(c) for c in columns], color=colours[name], alpha=0.15)
        title = f"best individual per generation, mean and range over {len(series)} runs"
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (lower is better)")
    ax.set_title(f"Fitness over the evolution (cf. Fig. 8): {title}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, out)  # a viewer never sees half a PNG
    return True


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("events", nargs="+", help="`eros evolve` events files (JSON lines, may be growing)")
    p.add_argument("--out", required=True, help="the PNG to write")
    p.add_argument("--follow", nargs="?", type=float, const=30.0, default=None, metavar="SECONDS",
                   help="refresh every SECONDS (default 30) until interrupted")
    a = p.parse_args()
    if a.follow is None:
        if not plot(a.events, a.out):
            sys.exit(1)
        print(f"wrote {a.out}")
        return
    try:
        while True:
            plot(a.events, a.out)
            time.sleep(a.follow)
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
