#!/usr/bin/python3
"""Fuzzes the viewer's trace reader (eros.viewer.replay_data.trace_from_bytes, what the
replay, the dashboard and the animation read a trace with) and what is made of a trace it
takes (replay_data, and the page's JSON): seeded mutations of the traces in
tests/fuzz/corpus/trace/, structured (a value anywhere in a line replaced by one of another
type, NaN and infinities included; a key or an element removed or repeated; lines dropped,
repeated or swapped) and raw (bytes flipped, the text cut). A trace must be refused with
ViewerError or taken; one taken must make its replay data, whose page JSON may refuse only
a NaN or an infinity (ValueError, which the replay reports). Anything else is a finding: its
input is written to --findings and the fuzzer exits 1.

    tests/fuzz/trace_reader_fuzz.py [--runs N | --seconds S] [--workers 2] [--seed 1]
        [--corpus DIR] [--findings DIR]

Python has no coverage-guided fuzzer in Debian: the mutations are blind, so the seeds are
small traces (two links, two ticks) that reach every part of the reader."""
import argparse
import copy
import glob
import hashlib
import json
import math
import multiprocessing
import os
import random
import signal
import sys
import time
import traceback

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from eros.viewer.errors import ViewerError  # noqa: E402
from eros.viewer.page import data_json  # noqa: E402
from eros.viewer.replay_data import replay_data, trace_from_bytes  # noqa: E402

VALUES = [None, True, False, 0, -1, 1, 2, 0.5, -0.0, 1e308, -1e308, 2 ** 70, math.nan, math.inf, -math.inf, "", "x",
          "box", "sphere", "trace_header", "trace_result", [], {}, [0, 0, 0], [0, 0, 0, 0, 0, 0, 1], [[1, 2], [3, 4]],
          {"kind": "box"}, {"kind": "sphere", "radius_m": "r"}, [None], "\u2028", "\ud800"]


HANG_S = 10  # an input that takes longer is a finding


def random_path(value, rng):
    """A path to a node inside a JSON value, found by a random descent that stops on the way
    (the root is a path too)."""
    path = []
    while isinstance(value, (dict, list)) and value and rng.random() < 0.8:
        key = rng.choice(list(value)) if isinstance(value, dict) else rng.randrange(len(value))
        path.append(key)
        value = value[key]
    return path, value


def mutate_value(line, rng):
    """One structured change somewhere inside LINE (a parsed JSON line); returns the new line."""
    path, value = random_path(line, rng)
    op = rng.randrange(4)
    if op == 0 or not path:  # replace the value, by one of VALUES or by another node of the line
        new = copy.deepcopy(rng.choice(VALUES) if rng.random() < 0.8 else random_path(line, rng)[1])  # a copy: no cycles
        if not path:
            return new
        parent = line
        for step in path[:-1]:
            parent = parent[step]
        parent[path[-1]] = new
        return line
    parent = line
    for step in path[:-1]:
        parent = parent[step]
    if op == 1:  # remove it
        del parent[path[-1]]
    elif op == 2 and isinstance(parent, list):  # repeat it
        parent.insert(path[-1], copy.deepcopy(value))
    elif isinstance(value, (list, dict)) and value:  # empty a container or keep only its first part
        if isinstance(value, list):
            del value[rng.randrange(len(value)):]
        else:
            del value[rng.choice(list(value))]
    return line


def mutate(seed_lines, rng):
    lines = [json.loads(text) for text in seed_lines]
    for _ in range(rng.randint(1, 4)):
        kind = rng.random()
        if kind < 0.75 and lines:
            i = rng.randrange(len(lines))
            lines[i] = mutate_value(lines[i], rng)
        elif kind < 0.85 and lines:
            lines.pop(rng.randrange(len(lines)))
        elif kind < 0.95 and lines:
            lines.insert(rng.randrange(len(lines) + 1), json.loads(json.dumps(rng.choice(lines))))
        elif len(lines) > 1:
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
    data = "".join(json.dumps(line) + "\n" for line in lines).encode("utf-8", "surrogatepass")
    if rng.random() < 0.15 and data:  # raw: a flipped byte, or the text cut
        data = bytearray(data)
        if rng.random() < 0.5:
            data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
        else:
            del data[rng.randrange(len(data)):]
        data = bytes(data)
    return data


class Hang(Exception):
    pass


def _hang(signum, frame):
    raise Hang(f"no answer in {HANG_S} s")


def one(data):
    """None, or the traceback of what the reader did wrong with DATA (a hang included)."""
    signal.signal(signal.SIGALRM, _hang)
    signal.setitimer(signal.ITIMER_REAL, HANG_S)
    try:
        try:
            header, ticks, result = trace_from_bytes(data, "input.jsonl")
        except ViewerError as e:
            return None if str(e) else "a ViewerError without a message"
        page_data = replay_data(header, ticks, result, fps=50)
        try:
            data_json(page_data)
        except ValueError as e:  # a NaN or infinity: the replay reports it
            if "Out of range float values" not in str(e):
                raise
        return None
    except Exception:  # noqa: BLE001  (any other exception is the finding)
        return traceback.format_exc()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def work(args):
    worker, runs, seconds, seed, corpus, findings = args
    seeds = [open(path, "rb").read().decode().splitlines() for path in sorted(glob.glob(os.path.join(corpus, "*")))]
    rng = random.Random(seed * 1000 + worker)
    weights = [1.0 / sum(len(line) for line in s) for s in seeds]  # small seeds more often: they run faster
    done, start = 0, time.monotonic()
    for data in (b"".join(line.encode() + b"\n" for line in s) for s in seeds):  # the seeds themselves first
        if one(data) is not None:
            raise SystemExit("a seed of the corpus is not read: " + one(data))
    while (runs is None or done < runs) and (seconds is None or time.monotonic() - start < seconds):
        data = mutate(rng.choices(seeds, weights)[0], rng)
        done += 1
        failure = one(data)
        if failure is not None:
            os.makedirs(findings, exist_ok=True)
            path = os.path.join(findings, "trace-" + hashlib.sha1(data).hexdigest()[:16] + ".jsonl")
            with open(path, "wb") as f:
                f.write(data)
            return done, f"{path}:\n{failure}"
    return done, None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--runs", type=int, help="executions in all (default: --seconds 60)")
    group.add_argument("--seconds", type=float)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--corpus", default=os.path.join(HERE, "corpus", "trace"))
    ap.add_argument("--findings", default="fuzz-findings", help="where a failing input is written")
    a = ap.parse_args()
    if a.runs is None and a.seconds is None:
        a.seconds = 60.0
    if a.workers < 1 or (a.runs is not None and a.runs < 1) or (a.seconds is not None and a.seconds <= 0):
        sys.exit("trace_reader_fuzz: --workers, --runs and --seconds must be above 0")
    if not glob.glob(os.path.join(a.corpus, "*")):
        sys.exit(f"trace_reader_fuzz: no seed traces in {a.corpus}")
    share = None if a.runs is None else [a.runs // a.workers + (w < a.runs % a.workers) for w in range(a.workers)]
    jobs = [(w, None if share is None else share[w], a.seconds, a.seed, a.corpus, a.findings) for w in range(a.workers)]
    start = time.monotonic()
    with multiprocessing.Pool(a.workers) as pool:
        results = pool.map(work, jobs)
    total, wall = sum(done for done, _ in results), time.monotonic() - start
    failures = [f for _, f in results if f]
    print(f"trace_reader_fuzz: {total} executions in {wall:.0f} s ({total / wall:.0f}/s), "
          f"{len(glob.glob(os.path.join(a.corpus, '*')))} seeds, {len(failures)} findings")
    for f in failures:
        print(f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
