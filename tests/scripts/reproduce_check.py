#!/usr/bin/python3
"""scripts/reproduce_paper.sh --quick into a scratch folder: it exits 0, writes every figure
it promises (non-trivial PNGs, the GIF, the 3D replay page) and a REPORT.md with a verdict
for each of the paper's ten claims and a link to each figure that exists.

    /usr/bin/python3 tests/scripts/reproduce_check.py EROS_BINARY
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
FIGURES = ["fig8_5seeds.png", "sls/fig9_distance.png", "sls/fig10_angular_velocity.png", "sls/fig11_tilt.png",
           "sls/summary_bars.png", "default_walk/cpg.png", "default_walk/strip.png", "default_walk/walk.gif",
           "default_walk/replay.html"]


def check(condition, message):
    if not condition:
        sys.exit(f"reproduce_check: {message}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("eros", help="the eros binary")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as out:
        done = subprocess.run([os.path.join(ROOT, "scripts", "reproduce_paper.sh"), "--quick", "--out", out,
                               "--eros", os.path.realpath(args.eros)], capture_output=True, text=True, timeout=540)
        check(done.returncode == 0, f"exit {done.returncode}:\n{done.stderr[-3000:]}")
        for figure in FIGURES:
            path = os.path.join(out, figure)
            check(os.path.isfile(path) and os.path.getsize(path) > 10000, f"{figure} missing or nearly empty")
        with open(os.path.join(out, "REPORT.md")) as f:
            report = f.read()
        claims = report.split("| # | the paper says |")[1].split("## Per seed")[0]
        rows = [line for line in claims.splitlines() if re.match(r"\| \d+ \|", line)]
        check([int(row.split("|")[1]) for row in rows] == list(range(1, 11)), f"claims {rows}, expected 1 to 10")
        check(all(re.search(r"\| \*\*(agree|partly|disagree)\*\*[^|]*\|$", row) for row in rows),
              "a claim without a verdict")
        for link in re.findall(r"\]\(([^)]+)\)", report):
            check(os.path.exists(os.path.join(out, link)), f"the report links {link}, which was not made")
        check("--quick" in report, "a quick report does not say it is one")
        check("claims here we agree with" in report and "Reproduced on" in report, "no summary or timing line")
    refused = subprocess.run([os.path.join(ROOT, "scripts", "reproduce_paper.sh"), "--quick", "--eros",
                              os.path.realpath(args.eros)], capture_output=True, text=True, timeout=60)
    check(refused.returncode == 2 and "--quick needs --out" in refused.stderr,
          f"--quick without --out: exit {refused.returncode}, {refused.stderr!r}")
    print(f"reproduce_check: ok ({len(rows)} claims, {len(FIGURES)} figures)")


if __name__ == "__main__":
    main()
