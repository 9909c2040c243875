"""Fig. 8 from `eros evolve` events: the best individual's total fitness per generation
with its stability part (ε1·σ̄_pitch + ε2·σ̄_roll) and speed part (ε3·v̄′), and the
population's mean fitness (what the population learned, not only its best), for one run, or
the mean and spread (min–max band) over several runs (every run in every file given).
Below, the best individual's genes per generation, each as its place in its own range
(0: its min, 1: its max), named as the run event names them (S1..S7, then extra genes).
With --follow it re-reads growing files and refreshes the PNG until interrupted, for
overnight runs.

    /usr/bin/python3 scripts/plot_fitness.py EVENTS.jsonl [MORE.jsonl ...] --out fig8.png [--follow [SECONDS]]
"""
import argparse
import os
import sys
import time

from eros.io import fig8_parts, fitness_weights, read_json_lines, run_genes
from eros.plots.mpl import pyplot

plt = pyplot()


def read_runs(paths):
    """{(path, run_id): {"eps": (e1, e2, e3), "genes": [(name, lo, hi)], "generations": {g: generation event}}};
    partial last lines are skipped."""
    runs = {}
    for path in paths:
        try:
            events = read_json_lines(path, growing=True)  # a line still being written is left out
        except OSError as e:
            sys.exit(f"plot_fitness: cannot read {path}: {e.strerror}")
        except ValueError as e:
            sys.exit(f"plot_fitness: {e}")
        for event in events:
            key = (path, event.get("run_id", 0))
            if event.get("event") == "run":
                runs[key] = {"eps": fitness_weights(event), "genes": run_genes(event),
                             "generations": {}}
            elif event.get("event") == "generation" and key in runs:
                runs[key]["generations"][event["generation"]] = event
    return {k: v for k, v in runs.items() if v["generations"]}


def parts(run):
    gens = sorted(run["generations"])
    best = [run["generations"][g]["best_fitness"] for g in gens]
    total = [b["total"] for b in best]
    stability, speed = zip(*(fig8_parts(run["eps"], b) for b in best))
    population_mean = [run["generations"][g]["mean_fitness"] for g in gens]
    return gens, total, stability, speed, population_mean


def draw_genes(ax, run):
    """The best's genes per generation, each scaled to its range."""
    gens = sorted(run["generations"])
    for i, (name, lo, hi) in enumerate(run["genes"]):
        ax.plot(gens, [(run["generations"][g]["best_genome"][i] - lo) / (hi - lo) for g in gens], label=name, lw=1.2)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("generation")
    ax.set_ylabel("best's gene in its range")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=min(5, len(run["genes"])), loc="upper center", bbox_to_anchor=(0.5, -0.25))


def plot(paths, out):
    runs = read_runs(paths)
    if not runs:
        print("plot_fitness: no generation events yet", file=sys.stderr)
        return False
    fig, (ax, gene_ax) = plt.subplots(2, 1, figsize=(8, 8), gridspec_kw={"height_ratios": [3, 2]})
    colours = {"total": "k", "stability": "tab:blue", "speed": "tab:red", "population": "tab:gray"}
    labels = {"total": "total fitness f", "stability": "stability ε1·σ̄pitch + ε2·σ̄roll", "speed": "speed ε3·v̄′",
              "population": "population's mean f"}
    series = [parts(r) for r in runs.values()]
    if len(series) == 1:
        gens, total, stability, speed, population = series[0]
        for name, values in (("total", total), ("stability", stability), ("speed", speed), ("population", population)):
            ax.plot(gens, values, color=colours[name], label=labels[name], ls="--" if name == "population" else "-")
        title = "best individual per generation"
    else:
        common = min(len(s[0]) for s in series)
        gens = series[0][0][:common]
        for k, name in ((1, "total"), (2, "stability"), (3, "speed"), (4, "population")):
            columns = list(zip(*[s[k][:common] for s in series]))
            mean = [sum(c) / len(c) for c in columns]
            ax.plot(gens, mean, color=colours[name], label=labels[name] + " (mean over runs)",
                    ls="--" if name == "population" else "-")
            ax.fill_between(gens, [min(c) for c in columns], [max(c) for c in columns], color=colours[name], alpha=0.15)
        title = f"best individual per generation, mean and range over {len(series)} runs"
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (lower is better)")
    ax.set_title(f"Fitness over the evolution (cf. Fig. 8): {title}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    first = next(iter(runs.values()))
    draw_genes(gene_ax, first)
    gene_ax.set_title("genes of the best individual" + (" (first run)" if len(runs) > 1 else ""), fontsize=9)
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
