"""An animation of one episode from an `eros eval --trace` file, for slides and papers:
the robot's collision shapes seen from the side (x-z; the view follows the robot, the
distance ticks scroll by) and from the front (y-z), orthographic, the left limbs blue and
the right red, the ground (the heightfield's profile under the robot on uneven ground),
the sole sensors in contact (force > 0.5 N) as yellow dots, and a caption with the time
and the distance walked; the last frame, held for --hold seconds, gives the fitness, or
when the robot fell.

    /usr/bin/python3 scripts/animate.py TRACE --out walk.mp4 [--view side|front|both]
        [--fps 25] [--speed 1.0] [--from T0] [--to T1] [--width PX] [--hold 1.5]

The format comes from the name: .mp4 (H.264 through ffmpeg, Debian package ffmpeg; MPEG-4
part 2 when ffmpeg lacks libx264) or .gif (Pillow, looping). --speed 0.5 is slow motion.
The file is written beside the target under a temporary name, then renamed.
"""
import argparse
import bisect
import math
import os
import sys
import tempfile

from eros.viewer.errors import ViewerError
from eros.viewer.replay_data import load_trace

PROG = "animate"


def fail(message):
    sys.exit(f"{PROG}: {message}")


# --- the trace ---------------------------------------------------------------------------------

def load(path):
    """(header, ticks, result) of a schema-2 trace (the replay's checks); exits with a message otherwise."""
    if not os.path.isfile(path):
        fail(f"{path}: " + ("not a file" if os.path.exists(path) else "no such file"))
    try:
        return load_trace(path)
    except ViewerError as e:
        fail(str(e))


def parse():
    p = argparse.ArgumentParser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace", help="`eros eval --trace` file (schema 2)")
    p.add_argument("--out", required=True, help="the animation: NAME.mp4 or NAME.gif")
    p.add_argument("--view", choices=("side", "front", "both"), default="both",
                   help="side (x-z), front (y-z) or both side by side (default)")
    p.add_argument("--fps", type=float, default=25.0, help="frames per second of the film (default 25)")
    p.add_argument("--speed", type=float, default=1.0,
                   help="episode seconds per film second (default 1; 0.5: slow motion)")
    p.add_argument("--from", dest="t0", type=float, default=None, help="start (s; default the trace's start)")
    p.add_argument("--to", dest="t1", type=float, default=None, help="end (s; default the trace's end)")
    p.add_argument("--width", type=int, default=960, help="frame width in pixels (default 960; height follows)")
    p.add_argument("--hold", type=float, default=1.5,
                   help="seconds the last frame, with the result, stays (default 1.5)")
    return p.parse_args()


def main():
    a = parse()
    try:
        from eros.viewer.film_scene import Renderer
        from eros.viewer.film_writers import Gif, Mp4, encoder
    except ImportError as e:
        sys.exit(f"{PROG}: {e.name} is missing (Debian: apt-get install python3-matplotlib python3-pil; "
                 "run with /usr/bin/python3)")
    ext = os.path.splitext(a.out)[1].lower()
    if ext not in (".mp4", ".gif"):
        fail(f"--out {a.out}: the name must end in .mp4 or .gif (the format comes from it)")
    for name, value in (("--fps", a.fps), ("--speed", a.speed)):
        if not (math.isfinite(value) and value > 0):
            fail(f"{name} {value:g}: must be a positive number")
    if a.fps > 120:
        fail(f"--fps {a.fps:g}: at most 120")
    if not 160 <= a.width <= 3840:
        fail(f"--width {a.width}: between 160 and 3840 pixels")
    if not (math.isfinite(a.hold) and 0 <= a.hold <= 60):
        fail(f"--hold {a.hold:g}: between 0 and 60 s")
    for name, value in (("--from", a.t0), ("--to", a.t1)):
        if value is not None and not math.isfinite(value):
            fail(f"{name} {value}: not a number")
    out_dir = os.path.dirname(os.path.abspath(a.out))
    if not os.path.isdir(out_dir):
        fail(f"--out {a.out}: no folder {out_dir}")
    if os.path.isdir(a.out):
        fail(f"--out {a.out}: is a folder")
    if not os.access(out_dir, os.W_OK):
        fail(f"--out {a.out}: cannot write in {out_dir}")
    ffmpeg = encoder() if ext == ".mp4" else None

    header, ticks, result = load(a.trace)
    times = [k["t"] for k in ticks]
    start, end = times[0], times[-1]
    if not end > start:
        fail(f"{a.trace}: a single tick ({start:g} s): nothing to animate")
    t0 = start if a.t0 is None else a.t0
    t1 = end if a.t1 is None else a.t1
    if not start <= t0 <= end:
        fail(f"--from {t0:g}: outside the trace ({start:g}-{end:g} s)")
    if not start <= t1 <= end:
        fail(f"--to {t1:g}: outside the trace ({start:g}-{end:g} s)")
    if t1 <= t0:
        fail(f"--to {t1:g} must come after --from {t0:g}")
    step = a.speed / a.fps  # episode seconds per frame
    count = int(math.floor((t1 - t0) / step + 1e-9)) + 1
    if count > 20000:
        fail(f"{count} frames: too many (raise --speed or lower --fps, or animate less with --from/--to)")

    def nearest(t):
        i = bisect.bisect_left(times, t)
        if i > 0 and (i == len(times) or t - times[i - 1] <= times[i] - t):
            i -= 1
        return i

    frames = [nearest(t0 + k * step) for k in range(count)]
    if frames[-1] != nearest(t1):
        frames.append(nearest(t1))
    renderer = Renderer(header, ticks, result, a.view, a.width, frames, a.trace)
    hold = int(round(a.hold * a.fps))

    fd, tmp = tempfile.mkstemp(dir=out_dir, prefix=f".{os.path.basename(a.out)}.", suffix=ext)
    os.close(fd)
    writer = None
    try:
        writer = Mp4(tmp, renderer.size, a.fps, *ffmpeg) if ext == ".mp4" else Gif(tmp, a.fps)
        for n, index in enumerate(frames):
            rgb = renderer.frame(index, final=n == len(frames) - 1)
            writer.add(rgb)
        if ext == ".mp4":
            for _ in range(hold):
                writer.add(rgb)
            writer.close()
        else:
            writer.close(hold)
        os.chmod(tmp, 0o644)
        os.replace(tmp, a.out)
    except RuntimeError as e:
        writer.abort()
        os.unlink(tmp)
        fail(str(e))
    except OSError as e:
        if writer:
            writer.abort()
        if os.path.exists(tmp):
            os.unlink(tmp)
        fail(f"writing {a.out}: {e}")
    except BaseException:
        if writer:
            writer.abort()
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    film = (len(frames) + hold) / a.fps
    print(f"wrote {a.out}: {len(frames)} frames of {t0:.2f}-{t1:.2f} s at {a.fps:g} fps, speed {a.speed:g} "
          f"({film:.1f} s film, {renderer.size[0]}x{renderer.size[1]})")

