"""Parameter sweeps through `eros evolve`: a grid (or a list) of settings, one evolution
per point, the cores used without oversubscribing them, resumable.

    /usr/bin/python3 scripts/sweep.py SPEC.json --out DIR [--eros build/eros] [--jobs N]
    /usr/bin/python3 scripts/sweep.py SPEC.json --count                  # how many points
    /usr/bin/python3 scripts/sweep.py SPEC.json --out DIR --point K      # point K only (a job-array task)
    /usr/bin/python3 scripts/sweep.py SPEC.json --out DIR --summary-only # summarise what the points wrote

SPEC.json (see scripts/examples/sweep_small.json):
    {"base": {...an `eros evolve --config` object: seed, runs, ga {...}, episode {...}},
     "grid": {"ga.population": [8, 16], "episode.fitness.epsilon_velocity": [0.7, 1.0], "seed": [1, 2]},
     "points": [{"ga.offspring": 2}, ...],        # instead of, or as well as, "grid"
     "threads_per_point": 1}
Keys are dotted paths into the config ("seed", "runs", "algorithm", "ga.<field>", "cmaes.<field>",
"episode.<section>.<field>", "trials.<field>", the names of docs/evolution.md and docs/controller.md). The grid is the product of its lists.

DIR gets points/NNN.config.json and points/NNN.jsonl (the events, docs/events.md) per point,
summary.csv, summary.json and summary.png (best fitness per point, and the fitness curves).
Progress goes to stderr (points done, generations done of all, episodes/s, the best so far,
ETA): one refreshing line on a terminal, a plain line every --progress-every seconds (30)
otherwise; --quiet silences it. Run it again after a kill: finished points are skipped, unfinished ones resumed from their
checkpoints. A DIR that holds a different sweep is refused. On a cluster, one job-array task
per point (`--point K`, K from 0 to `--count` - 1) and then `--summary-only`
(scripts/examples/slurm/sweep_array.sbatch, docs/scaling.md); each point's evolution can
itself run on MPI with `--backend-prefix` (e.g. "srun" or "mpirun -n 4", adding
`--backend mpi` to its eros evolve).
"""
import argparse
import csv
import copy
import itertools
import json
import os
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from eros.client import add_eros_argument, require_eros
from eros.io import read_json_lines
from eros.plots.mpl import pyplot

plt = pyplot()


def fail(message):
    sys.exit(f"sweep: {message}")


def set_path(config, path, value):
    parts = path.split(".")
    if parts[0] not in ("seed", "runs", "algorithm", "ga", "cmaes", "episode", "trials"):
        fail(f"unknown parameter '{path}': it must be seed, runs or algorithm, or start with ga., cmaes., episode. or trials.")
    if parts[0] in ("seed", "runs", "algorithm") and len(parts) != 1:
        fail(f"'{path}': seed, runs and algorithm have no fields")
    if parts[0] in ("ga", "cmaes", "episode", "trials") and len(parts) < 2:
        fail(f"'{path}': name a field, e.g. ga.population")
    node = config
    for part in parts[:-1]:
        node = node.setdefault(part, {})
        if not isinstance(node, dict):
            fail(f"'{path}' crosses a value that is not an object")
    node[parts[-1]] = value


def points_of(spec):
    points = []
    grid = spec.get("grid", {})
    if not isinstance(grid, dict) or any(not isinstance(v, list) or not v for v in grid.values()):
        fail("'grid' must map each parameter to a non-empty list of values")
    if grid:
        keys = sorted(grid)
        points += [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]
    listed = spec.get("points", [])
    if not isinstance(listed, list) or any(not isinstance(p, dict) for p in listed):
        fail("'points' must be a list of objects")
    points += listed
    if not points:
        fail("the spec has neither 'grid' nor 'points'")
    return points


def load_spec(path):
    try:
        with open(path) as f:
            spec = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        fail(f"cannot read the spec '{path}': {e}")
    if not isinstance(spec, dict):
        fail("the spec must be a JSON object")
    unknown = set(spec) - {"base", "grid", "points", "threads_per_point"}
    if unknown:
        fail(f"unknown spec field(s): {', '.join(sorted(unknown))}")
    threads = spec.get("threads_per_point", 1)
    if not isinstance(threads, int) or threads < 1:
        fail("'threads_per_point' must be a positive integer")
    return spec


def read_events(path):
    if not os.path.exists(path):
        return []
    try:
        return read_json_lines(path, growing=True)  # a line cut by a kill: the checkpoint knows where to resume
    except ValueError as e:
        fail(str(e))


def finished(events, runs):
    return sum(1 for e in events if e.get("event") == "done" and e.get("status") == "finished") == runs


def run_point(eros, events_path, config_path, runs, threads, prefix=()):
    events = read_events(events_path)
    if finished(events, runs):
        return "skipped"
    checkpoint = events_path + ".checkpoint.json"
    backend = ["--backend", "mpi"] if prefix else []
    if os.path.exists(checkpoint):
        command = [eros, "evolve", "--resume", events_path, "--threads", str(threads), "--quiet"] + backend
    else:
        command = [eros, "evolve", "--config", config_path, "--out", events_path, "--overwrite", "--threads",
                   str(threads), "--quiet"] + backend
    command = list(prefix) + command
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        return f"failed ({done.returncode}): {done.stderr.strip()}"
    return "resumed" if "--resume" in command else "ran"


def point_progress(events, config):
    """(generations done, generations in all, episodes, best total fitness or None) of one point's
    events so far: generation 0 counts as one, like each later one."""
    per_run = config.get("ga", {}).get("generations", 500) + 1
    total = per_run * config.get("runs", 1)
    generations = [e for e in events if e.get("event") == "generation"]
    last = {}
    for e in generations:
        last[e["run_id"]] = e
    episodes = sum(e["evaluations"] for e in last.values())
    best = min((e["best_fitness"]["total"] for e in last.values()), default=None)
    return len(generations), total, episodes, best


class Progress:
    """The sweep's progress line on stderr, from the points' events files, refreshed by a thread."""

    def __init__(self, tasks, every_s, quiet):
        self.tasks, self.every_s, self.quiet = tasks, every_s, quiet
        self.terminal = sys.stderr.isatty()
        self.start = time.monotonic()
        self.first = None  # (generations, episodes) already done when the sweep started: resumed points
        self.stop_event = threading.Event()
        self.lock = threading.Lock()
        self.seen = {}  # events path -> ((size, mtime), its point_progress): only changed files are read again
        self.thread = threading.Thread(target=self._loop, daemon=True)

    def line(self):
        done = gens = total = episodes = 0
        best = None
        for index, _, config, _, events_path in self.tasks:
            try:
                stamp = (os.path.getsize(events_path), os.path.getmtime(events_path))
            except OSError:
                stamp = None  # not written yet
            if self.seen.get(events_path, (None,))[0] != stamp or stamp is None:
                self.seen[events_path] = (stamp, point_progress(read_events(events_path), config))
            g, t, e, b = self.seen[events_path][1]
            gens, total, episodes = gens + min(g, t), total + t, episodes + e
            done += g >= t
            if b is not None and (best is None or b < best[0]):
                best = (b, index)
        if self.first is None:
            self.first = (gens, episodes)
        elapsed = time.monotonic() - self.start
        rate = (episodes - self.first[1]) / elapsed if elapsed > 0 else 0.0
        new_gens = gens - self.first[0]
        eta = elapsed * (total - gens) / new_gens if new_gens > 0 else None
        text = (f"sweep: points {done}/{len(self.tasks)}  generations {gens}/{total}  {rate:.1f} episodes/s  "
                f"best {best[0]:.4f} (point {best[1]:03d})" if best else
                f"sweep: points {done}/{len(self.tasks)}  generations {gens}/{total}  {rate:.1f} episodes/s")
        return f"{text}  elapsed {clock(elapsed)}  ETA {clock(eta) if eta is not None else '?'}"

    def show(self):
        if self.quiet:
            return
        text = self.line()
        with self.lock:
            if self.terminal:
                sys.stderr.write("\r" + text + "\033[K")
            else:
                sys.stderr.write(text + "\n")
            sys.stderr.flush()

    def say(self, message):
        """A whole line (a point's outcome) that the refreshing line must not overwrite."""
        with self.lock:
            sys.stderr.write(("\r\033[K" if self.terminal and not self.quiet else "") + message + "\n")
            sys.stderr.flush()

    def _loop(self):
        while not self.stop_event.wait(1.0 if self.terminal else self.every_s):
            self.show()

    def __enter__(self):
        self.show()
        self.thread.start()
        return self

    def __exit__(self, *_):
        self.stop_event.set()
        self.thread.join()
        self.show()
        if self.terminal and not self.quiet:
            sys.stderr.write("\n")


def clock(seconds):
    s = int(seconds)
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


def summarise(index, params, events):
    dones = [e for e in events if e.get("event") == "done"]
    best = min(dones, key=lambda e: e["best_fitness"]["total"]) if dones else None
    generations = [e for e in events if e.get("event") == "generation"]
    final = {}
    for g in generations:
        final[g["run_id"]] = g
    best_generation = min(final.values(), key=lambda g: g["best_fitness"]["total"]) if final else None
    return {"point": f"{index:03d}", "params": params, "runs": len(dones),
            "best_fitness": best["best_fitness"]["total"] if best else None,
            "best_genome": best["best_genome"] if best else None,
            "best_distance_m": best_generation["best_distance_m"] if best_generation else None,
            "best_fell": best_generation["best_fell"] if best_generation else None,
            "generations": best["generations"] if best else None,
            "evaluations": sum(e["evaluations"] for e in dones)}


def label(params):
    return ", ".join(f"{k.split('.')[-1]}={v}" for k, v in params.items()) or "base"


def plot(rows, curves, path):
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, max(3.5, 0.35 * len(rows) + 1.5)))
    names = [f"{r['point']}: {label(r['params'])}" for r in rows]
    values = [r["best_fitness"] if r["best_fitness"] is not None else float("nan") for r in rows]
    left.barh(range(len(rows)), values, color="tab:blue")
    left.set_yticks(range(len(rows)))
    left.set_yticklabels(names, fontsize=8)
    left.invert_yaxis()
    left.set_xlabel("best fitness (lower is better)")
    finite = [v for v in values if v == v]
    if finite:
        span = max(finite) - min(finite)
        left.set_xlim(min(finite) - 0.1 * span - 1e-4, max(finite) + 0.1 * span + 1e-4)
    left.grid(axis="x", alpha=0.3)
    for name, (gens, best) in zip(names, curves):
        right.plot(gens, best, lw=1, label=name)
    right.set_xlabel("generation")
    right.set_ylabel("best fitness (run 0)")
    right.grid(alpha=0.3)
    right.legend(fontsize=7)
    fig.suptitle("sweep: best fitness per point")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("spec", help="the sweep (JSON, see above)")
    parser.add_argument("--out", help="output folder (resumable)")
    add_eros_argument(parser)
    parser.add_argument("--jobs", type=int, default=0, help="evolutions at once (default: cores / threads_per_point)")
    parser.add_argument("--count", action="store_true", help="print the number of points and exit")
    parser.add_argument("--point", type=int, help="run point K only (0-based), without the summary")
    parser.add_argument("--summary-only", action="store_true", help="run nothing; summarise the points' events")
    parser.add_argument("--backend-prefix", default="",
                        help="launch each point's eros evolve under this command with --backend mpi "
                             "(e.g. 'srun' or 'mpirun -n 4')")
    parser.add_argument("--progress-every", type=float, default=30.0,
                        help="when stderr is not a terminal, a progress line every this many seconds (default 30)")
    parser.add_argument("--quiet", action="store_true", help="no progress line on stderr")
    args = parser.parse_args()
    if not args.progress_every > 0:
        fail(f"--progress-every must be a positive number of seconds, got {args.progress_every}")
    spec = load_spec(args.spec)
    if args.count:
        print(len(points_of(spec)))
        return 0
    if not args.out:
        fail("--out DIR is needed (except with --count)")
    if args.point is not None and args.summary_only:
        fail("--point runs one point, --summary-only runs none: choose one")
    if args.point is not None and not 0 <= args.point < len(points_of(spec)):
        fail(f"--point {args.point}: the sweep has points 0 to {len(points_of(spec)) - 1}")
    if not args.summary_only:
        require_eros(args.eros, "sweep")
    threads = spec.get("threads_per_point", 1)
    jobs = args.jobs or max(1, (os.cpu_count() or 1) // threads)
    points_dir = os.path.join(args.out, "points")
    os.makedirs(points_dir, exist_ok=True)

    tasks = []
    for index, params in enumerate(points_of(spec)):
        if args.point is not None and index != args.point:
            continue  # another task's point: its config is that task's to write
        config = copy.deepcopy(spec.get("base", {}))
        for path, value in params.items():
            set_path(config, path, value)
        config_path = os.path.join(points_dir, f"{index:03d}.config.json")
        text = json.dumps(config, indent=1, sort_keys=True) + "\n"
        if os.path.exists(config_path):
            with open(config_path) as f:
                if f.read() != text:
                    fail(f"{args.out} holds a different sweep (point {index:03d} differs); choose another --out")
        elif not args.summary_only:
            temp = f"{config_path}.{os.getpid()}.tmp"  # whole or absent, also with tasks running side by side
            with open(temp, "w") as f:
                f.write(text)
            os.replace(temp, config_path)
        tasks.append((index, params, config, config_path, os.path.join(points_dir, f"{index:03d}.jsonl")))

    prefix = args.backend_prefix.split()

    progress = None

    def work(task):
        index, params, config, config_path, events_path = task
        outcome = run_point(args.eros, events_path, config_path, config.get("runs", 1), threads, prefix)
        message = f"sweep: point {index:03d} ({label(params)}): {outcome}"
        if progress:
            progress.say(message)
        else:
            print(message, file=sys.stderr, flush=True)
        return outcome

    if args.point is not None:
        outcome = work(tasks[0])
        return 1 if outcome.startswith("failed") else 0
    if args.summary_only:
        outcomes = ["finished" if finished(read_events(t[4]), t[2].get("runs", 1)) else "missing" for t in tasks]
    else:
        print(f"sweep: {len(tasks)} points, {jobs} at once, {threads} thread(s) each", file=sys.stderr)
        with Progress(tasks, args.progress_every, args.quiet) as progress, ThreadPoolExecutor(jobs) as pool:
            outcomes = list(pool.map(work, tasks))

    rows, curves = [], []
    for (index, params, _, _, events_path), outcome in zip(tasks, outcomes):
        events = read_events(events_path)
        row = summarise(index, params, events)
        row["outcome"] = outcome
        rows.append(row)
        run0 = [e for e in events if e.get("event") == "generation" and e["run_id"] == 0]
        curves.append(([e["generation"] for e in run0], [e["best_fitness"]["total"] for e in run0]))
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump({"spec": spec, "points": rows}, f, indent=1)
    parameters = sorted({k for r in rows for k in r["params"]})
    with open(os.path.join(args.out, "summary.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["point"] + parameters + ["runs", "generations", "evaluations", "best_fitness",
                                                  "best_distance_m", "best_fell", "best_genome", "outcome"])
        for r in rows:
            writer.writerow([r["point"]] + [r["params"].get(k, "") for k in parameters] +
                            [r["runs"], r["generations"], r["evaluations"], r["best_fitness"], r["best_distance_m"],
                             r["best_fell"], " ".join(f"{g:.4f}" for g in (r["best_genome"] or [])), r["outcome"]])
    plot(rows, curves, os.path.join(args.out, "summary.png"))
    failed = [r for r in rows if r["outcome"].startswith("failed") or r["outcome"] == "missing"]
    for r in failed:
        print(f"sweep: point {r['point']} {r['outcome']}", file=sys.stderr)
    print(f"sweep: summary in {os.path.join(args.out, 'summary.csv')}, .json and .png", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
