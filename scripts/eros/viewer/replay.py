"""The 3D replay of one walk: an `eros eval --trace` file as one self-contained HTML page
(three.js from Debian's libjs-three, the viewer and the walk inline; it works offline).
Open it in a browser: the robot's collision shapes walk over the ground (or the trace's
heightfield), with the sole contacts, play/pause (space bar), a scrub slider, speeds, a
camera that follows the torso, and time, distance, tilt and fitness top right.
docs/viewer.md.

    build/eros eval --trace walk.trace            # or --from EVENTS.jsonl [--run K] [--generation G]
    /usr/bin/python3 scripts/replay.py walk.trace --out walk.html [--fps 50] [--title TEXT]

walk.html#t=4.5 opens paused at 4.5 s.
"""
import argparse
import os
import sys

from eros.viewer.assets import three_paths
from eros.viewer.errors import ViewerError
from eros.viewer.page import replay_page, write_atomic
from eros.viewer.replay_data import load_trace, replay_data


def main():
    p = argparse.ArgumentParser(prog="replay", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace", help="an `eros eval --trace` file (trace schema 2)")
    p.add_argument("--out", required=True, metavar="HTML", help="the HTML page to write")
    p.add_argument("--fps", type=float, default=50.0,
                   help="frames per second kept from the trace's control ticks (default 50; the ticks are 250/s)")
    p.add_argument("--title", help="the page's title (default: the trace's file name)")
    a = p.parse_args()
    if not (0 < a.fps <= 1000):
        sys.exit(f"replay: --fps {a.fps:g}: give frames per second in (0, 1000]")
    try:
        three_paths()  # before the slow part
        header, ticks, result = load_trace(a.trace)
        title = a.title or f"eros replay: {os.path.basename(a.trace)}"
        data = replay_data(header, ticks, result, fps=a.fps, title=title, source=os.path.basename(a.trace))
        page = replay_page(data, title)
        write_atomic(a.out, page)
    except ViewerError as e:
        sys.exit(f"replay: {e}")
    except ValueError as e:  # a NaN or infinity in the trace's header or result
        sys.exit(f"replay: {a.trace}: a NaN or infinite number in its header or result line ({e})")
    frames = len(data["frames"]["t"])
    step = header.get("control_step_s")
    if isinstance(step, (int, float)) and step > 0 and a.fps * step >= 1:
        rate = f"{1 / step:g}/s (every tick)"
    else:
        rate = f"{a.fps:g}/s"
    total = ((result or {}).get("fitness") or {}).get("total")
    if result is None:
        note = "no result line"
    else:
        note = f"fitness {total:.4f}" if isinstance(total, (int, float)) else "no fitness"
        if result.get("fell") and isinstance(result.get("fall_time_s"), (int, float)):
            note += f", fell at {result['fall_time_s']:.2f} s"
    print(f"replay: wrote {a.out} ({len(page.encode()) / 1e6:.1f} MB, {frames} frames at {rate}, "
          f"{data['frames']['t'][-1]:.2f} s, {note})", file=sys.stderr)


if __name__ == "__main__":
    main()
