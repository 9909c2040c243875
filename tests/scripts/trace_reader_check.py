#!/usr/bin/python3
"""The viewer's trace reader (eros.viewer.replay_data) on the inputs its fuzzing found
(tests/fuzz/trace_reader_fuzz.py) and their kin: each must be refused with a ViewerError
naming what is wrong, where it used to raise TypeError or AttributeError, or hang; the
fuzz seeds are read and made into replay data; a long gap between ticks is jumped."""
import argparse
import copy
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from eros.viewer.errors import ViewerError  # noqa: E402
from eros.viewer.page import data_json  # noqa: E402
from eros.viewer.replay_data import replay_data, trace_from_bytes  # noqa: E402

SEED = os.path.join(HERE, "..", "fuzz", "corpus", "trace", "go_to_rough_two_links.jsonl")


def as_bytes(lines):
    return "".join(json.dumps(line) + "\n" for line in lines).encode()


def edited(lines, change):
    lines = copy.deepcopy(lines)
    change(lines)
    return as_bytes(lines)


def set_in(path, value):
    def change(lines):
        target = lines
        for step in path[:-1]:
            target = target[step]
        target[path[-1]] = value
    return change


def main():
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    failures = []
    with open(SEED) as f:
        seed = [json.loads(line) for line in f]
    for name in sorted(os.listdir(os.path.dirname(SEED))):
        with open(os.path.join(os.path.dirname(SEED), name), "rb") as f:
            header, ticks, result = trace_from_bytes(f.read(), name)
        data_json(replay_data(header, ticks, result))
    box = ["link_shapes", 0, "shapes", 0]
    cases = [
        ("a shape's centre_m a string", set_in([0] + box + ["centre_m"], "x"), "link_shapes holds a shape"),
        ("a box without size_m", lambda ls: ls[0]["link_shapes"][0]["shapes"][0].pop("size_m"), "link_shapes holds a shape"),
        ("a sphere's radius a list", set_in([0] + box, {"kind": "sphere", "radius_m": [1]}), "link_shapes holds a shape"),
        ("link_shapes' shapes not a list", set_in([0, "link_shapes", 0, "shapes"], 3), "links and link_shapes do not match"),
        ("terrain rows mixed with numbers", set_in([0, "terrain", "heights_m"], [[0.0, 0.0], 0.0]), "terrain is not"),
        ("terrain a list", set_in([0, "terrain"], [1, 2]), "terrain is not"),
        ("terrain columns infinite", set_in([0, "terrain", "columns"], 1e308), "terrain is not"),
        ("sole_sensors a number", set_in([0, "sole_sensors"], 5), "sole_sensors is not a list"),
        ("a sensor's link true", set_in([0, "sole_sensors", 0, "link"], True), "a sole sensor names no link"),
        ("task a string", set_in([0, "task"], "go"), "task is not an object"),
        ("reference_m a string", set_in([1, "reference_m"], "x"), "reference_m is not [x, y]"),
        ("a tick time of 1e300 s", set_in([2, "t"], 1e300), "a tick without its time t"),
        ("a tick time true", set_in([1, "t"], True), "a tick without its time t"),
        ("result fitness a list", set_in([-1, "fitness"], [1]), "trace_result line is not an eros result"),
        ("result fell a string", set_in([-1, "fell"], "no"), "trace_result line is not an eros result"),
        ("result distance NaN", set_in([-1, "distance_m"], float("nan")), "trace_result line is not an eros result"),
    ]
    for what, change, says in cases:
        start = time.monotonic()
        try:
            trace_from_bytes(edited(seed, change), "edited.jsonl")
            failures.append(f"{what}: taken")
        except ViewerError as e:
            if says not in str(e) or "edited.jsonl" not in str(e):
                failures.append(f"{what}: {e!r} does not say '{says}'")
        except Exception as e:  # noqa: BLE001  (the finding this case is about)
            failures.append(f"{what}: {type(e).__name__}: {e}")
        if time.monotonic() - start > 5:
            failures.append(f"{what}: took {time.monotonic() - start:.0f} s")
    # Ticks 500 s apart at 1000 frames per second: two frames, at once (walked a period at a
    # time it was half a million steps; at 1e300 s it never ended).
    start = time.monotonic()
    header, ticks, result = trace_from_bytes(edited(seed, set_in([2, "t"], 500.0)), "gap.jsonl")
    frames = replay_data(header, ticks, result, fps=1000)["frames"]["t"]
    if frames != [0, 500] or time.monotonic() - start > 1:
        failures.append(f"a 500 s gap: frames {frames} in {time.monotonic() - start:.2f} s")
    for f in failures:
        print(f"trace_reader_check: {f}", file=sys.stderr)
    print(f"trace_reader_check: {len(cases)} bad traces refused, the seeds read, a long gap jumped"
          if not failures else f"trace_reader_check: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
