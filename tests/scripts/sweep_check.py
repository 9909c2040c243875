#!/usr/bin/python3
"""The small sweep example end to end: every point runs, the summary (CSV, JSON, PNG)
appears, a second run skips every finished point, and a killed point resumes.

    /usr/bin/python3 tests/scripts/sweep_check.py EROS SPEC     (CTest: sweep_small)

Prints "sweep_check: ok", or exits non-zero naming what failed.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

SCRIPTS = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
from eros.io import read_json_lines  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("eros", help="the eros binary")
parser.add_argument("spec", help="the sweep spec (scripts/examples/sweep_small.json)")
arguments = parser.parse_args()
eros, spec = arguments.eros, arguments.spec
sweep = os.path.join(SCRIPTS, "sweep.py")


def run(out, *extra):
    done = subprocess.run([sys.executable, sweep, spec, "--out", out, "--eros", eros, *extra], capture_output=True,
                          text=True)
    if done.returncode != 0:
        sys.exit(f"sweep failed: {done.stderr}")
    return done.stderr


def check(condition, message):
    if not condition:
        sys.exit(f"sweep_check: {message}")


with tempfile.TemporaryDirectory() as out:
    log = run(out)
    with open(spec) as f:
        expected = len(json.load(f)["grid"]["ga.mutation_sigma_fraction"]) * 2 + 1
    with open(os.path.join(out, "summary.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == expected, f"{len(rows)} summary rows, expected {expected}")
    check(all(r["outcome"] == "ran" and float(r["best_fitness"]) < 1 for r in rows), f"bad rows: {rows}")
    check(os.path.getsize(os.path.join(out, "summary.png")) > 10000, "no plot")
    check(len(json.load(open(os.path.join(out, "summary.json")))["points"]) == expected, "summary.json")
    # Progress (stderr is a pipe here: plain lines): from nothing done to every generation of
    # every point (each point: generation 0 and 4 more).
    generations = 5 * expected
    check(f"sweep: points 0/{expected}  generations 0/{generations}  0.0 episodes/s" in log and
          f"sweep: points {expected}/{expected}  generations {generations}/{generations}" in log and "ETA" in log,
          f"no progress from start to end in:\n{log}")
    # Finished points are skipped on a second run; --quiet silences the progress.
    log = run(out, "--quiet")
    check(log.count(": skipped") == expected, f"not every point skipped:\n{log}")
    check("sweep: points" not in log, f"--quiet showed progress:\n{log}")
    # A point killed mid-evolution resumes from its checkpoint to the same result.
    events = os.path.join(out, "points", "000.jsonl")

    def outcome_of(path):
        parsed = read_json_lines(path)
        return [(e["genome"], e["fitness"]) for e in parsed if e["event"] == "evaluation"], \
               [e["best_genome"] for e in parsed if e["event"] == "done"]

    unbroken = outcome_of(events)
    for name in os.listdir(os.path.join(out, "points")):
        if name.startswith("000.jsonl"):
            os.remove(os.path.join(out, "points", name))
    child = subprocess.Popen([eros, "evolve", "--config", os.path.join(out, "points", "000.config.json"),
                              "--out", events, "--threads", "1"], stdout=subprocess.DEVNULL)
    deadline = time.time() + 60
    while time.time() < deadline:
        if os.path.exists(events) and '"generation":1' in open(events).read():
            break
        time.sleep(0.01)
    else:
        child.kill()
        child.wait()
        sys.exit("sweep_check: the killed point never reached generation 1 within the deadline")
    child.kill()
    child.wait()
    log = run(out)
    check("000" in log and ": resumed" in log, f"the killed point was not resumed:\n{log}")
    check(outcome_of(events) == unbroken, "the resumed point differs from the unbroken run")

    # A job array's way: --count, one --point per task (here two at once), then --summary-only.
    count = subprocess.run([sys.executable, sweep, spec, "--count"], capture_output=True, text=True)
    check(count.returncode == 0 and count.stdout.strip() == str(expected), f"--count said {count.stdout!r}")
    with tempfile.TemporaryDirectory() as array:
        tasks = [subprocess.Popen([sys.executable, sweep, spec, "--out", array, "--eros", eros, "--point", str(k)],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                 for k in range(expected)]
        for k, task in enumerate(tasks):
            _, err = task.communicate()
            check(task.returncode == 0 and f"point {k:03d}" in err, f"--point {k}: exit {task.returncode}: {err}")
        check(not os.path.exists(os.path.join(array, "summary.csv")), "--point wrote a summary")
        summary = subprocess.run([sys.executable, sweep, spec, "--out", array, "--summary-only"], capture_output=True,
                                 text=True)
        check(summary.returncode == 0, f"--summary-only: {summary.stderr}")
        with open(os.path.join(array, "summary.csv")) as f:
            array_rows = list(csv.DictReader(f))
        keep = ("point", "best_fitness", "best_genome", "evaluations")
        check([{k: r[k] for k in keep} for r in array_rows] == [{k: r[k] for k in keep} for r in rows],
              "the job array's summary differs from the sweep's")
        bad = subprocess.run([sys.executable, sweep, spec, "--out", array, "--point", str(expected)],
                             capture_output=True, text=True)
        check(bad.returncode != 0 and "has points 0 to" in bad.stderr, f"--point out of range: {bad.stderr}")
print("sweep_check: ok")
