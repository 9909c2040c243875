#!/usr/bin/python3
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
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import viewerlib  # noqa: E402

PROG = "animate"
CONTACT_N = 0.5          # a sole sensor with more normal force than this is in contact
SIDE_SPAN_M = 1.0        # the side view's width (m), centred on the robot
FRONT_MIN_SPAN_M = 0.6   # the front view's smallest width (m)
Z_LOW_M, Z_HIGH_M = -0.06, 0.66
SCALE_IN_PER_M = 5.2     # figure inches per metre of the world
COLOURS = {  # fill, edge
    "torso": ("#9aa0a6", "#3c4043"),
    "left_leg": ("#4f8fdc", "#1a4f8f"),
    "right_leg": ("#e0584f", "#8f1f19"),
    "left_arm": ("#9cc3ef", "#1a4f8f"),
    "right_arm": ("#f2a49e", "#8f1f19"),
}
GROUND_FILL, GROUND_EDGE = "#e9e2d3", "#6b5b3e"
CONTACT_COLOUR = "#ffd21f"


def fail(message):
    sys.exit(f"{PROG}: {message}")


# --- the trace ---------------------------------------------------------------------------------

def load(path):
    """(header, ticks, result) of a schema-2 trace (viewerlib's checks); exits with a message otherwise."""
    if not os.path.isfile(path):
        fail(f"{path}: " + ("not a file" if os.path.exists(path) else "no such file"))
    try:
        return viewerlib.load_trace(path)
    except viewerlib.ViewerError as e:
        fail(str(e))


def rotation(q):
    """The rotation matrix of the unit quaternion [qx, qy, qz, qw]."""
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def group(name):
    if name == "torso" or not name.startswith(("left_", "right_")):
        return "torso"
    side = "left" if name.startswith("left_") else "right"
    limb = "arm" if any(part in name for part in ("shoulder", "arm", "elbow", "hand")) else "leg"
    return f"{side}_{limb}"


class Terrain:
    """The heightfield of the header's `terrain` (docs/events.md), bilinear between samples."""

    def __init__(self, t):
        self.columns, self.rows, self.cell = int(t["columns"]), int(t["rows"]), float(t["cell_m"])
        self.x0, self.y0 = float(t["origin_x_m"]), float(t["origin_y_m"])
        self.h = np.asarray(t["heights_m"], dtype=float).reshape(self.rows, self.columns)

    def height(self, x, y):
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        c = np.clip((x - self.x0) / self.cell, 0, self.columns - 1)
        r = np.clip((y - self.y0) / self.cell, 0, self.rows - 1)
        c0 = np.minimum(np.floor(c).astype(int), self.columns - 2)
        r0 = np.minimum(np.floor(r).astype(int), self.rows - 2)
        fc, fr = c - c0, r - r0
        h = self.h
        return ((h[r0, c0] * (1 - fc) + h[r0, c0 + 1] * fc) * (1 - fr)
                + (h[r0 + 1, c0] * (1 - fc) + h[r0 + 1, c0 + 1] * fc) * fr)


def terrain_of(header, path):
    t = header.get("terrain")
    if t is None:
        return None
    try:
        terrain = Terrain(t)
        if terrain.columns < 2 or terrain.rows < 2 or terrain.cell <= 0:
            raise ValueError("fewer than 2 x 2 samples")
        return terrain
    except (KeyError, TypeError, ValueError) as e:
        fail(f"{path}: the header's terrain is not a heightfield ({e})")


# --- geometry ----------------------------------------------------------------------------------

def hull(points):
    """Convex hull (counter-clockwise) of 2D points, Andrew's monotone chain."""
    pts = sorted(set(map(tuple, points)))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


class Body:
    """The collision shapes of every link, posed tick by tick."""

    def __init__(self, header):
        self.shapes = []  # (link index, group, "box", 8x3 corners | "sphere", centre, radius)
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
        shapes = {entry["name"]: entry["shapes"] for entry in header["link_shapes"]}
        for index, name in enumerate(header["links"]):
            for s in shapes[name]:
                centre = np.asarray(s.get("centre_m", [0, 0, 0]), dtype=float)
                if s.get("kind") == "box":
                    corners = centre + signs * np.asarray(s["size_m"], dtype=float) / 2
                    self.shapes.append((index, group(name), "box", corners, None))
                elif s.get("kind") == "sphere":
                    self.shapes.append((index, group(name), "sphere", centre, float(s["radius_m"])))
        self.sensors = [(int(s["link"]), np.asarray(s["position_m"], dtype=float))
                        for s in header.get("sole_sensors", [])]

    def pose(self, tick):
        """[(group, kind, world points (8x3 corners or 1x3 centre), radius)], world sensor positions."""
        frames = []
        for p in tick["link_poses"]:
            frames.append((rotation(p[3:7]), np.asarray(p[:3], dtype=float)))
        out = []
        for index, grp, kind, local, radius in self.shapes:
            rot, origin = frames[index]
            pts = (local @ rot.T + origin) if kind == "box" else (rot @ local + origin)[None, :]
            out.append((grp, kind, pts, radius))
        forces = tick.get("sole_force_n") or []
        contacts = [frames[link][0] @ position + frames[link][1]
                    for (link, position), force in zip(self.sensors, forces) if force > CONTACT_N]
        return out, np.array(contacts).reshape(-1, 3)


# --- drawing -----------------------------------------------------------------------------------

class View:
    """One panel: a projection of the world on two axes (side: x, z; front: y, z)."""

    def __init__(self, ax, kind, body, terrain, x_start, front):
        self.ax, self.kind, self.terrain = ax, kind, terrain
        self.h_axis = 0 if kind == "side" else 1
        # The viewer's side: the side view looks along +y (from the robot's right), the front
        # view along -x (the robot faces the viewer); nearer shapes are drawn over farther ones.
        self.depth_axis, self.depth_sign = (1, -1) if kind == "side" else (0, 1)
        ax.set_aspect("equal")
        ax.set_ylim(Z_LOW_M, Z_HIGH_M)
        ax.tick_params(labelsize=8, length=3)
        ax.set_facecolor("white")
        for spine in ("top", "right"):
            ax.spines[spine].set_visible(False)
        self.patches = []
        for _, grp, kind_, _, radius in body.shapes:
            fill, edge = COLOURS[grp]
            if kind_ == "box":
                patch = mpatches.Polygon(np.zeros((3, 2)), closed=True, facecolor=fill, edgecolor=edge, lw=0.8)
            else:
                patch = mpatches.Circle((0, 0), radius, facecolor=fill, edgecolor=edge, lw=0.8)
            ax.add_patch(patch)
            self.patches.append(patch)
        self.contacts, = ax.plot([], [], ls="none", marker="o", ms=4.5, mfc=CONTACT_COLOUR, mec="#5c4a00",
                                 mew=0.8, zorder=6)
        self.ground = mpatches.Polygon(np.zeros((3, 2)), closed=True, facecolor=GROUND_FILL, edgecolor="none",
                                       zorder=0.5)
        ax.add_patch(self.ground)
        self.ground_line, = ax.plot([], [], color=GROUND_EDGE, lw=1.2, zorder=0.6)
        if kind == "side":
            ax.set_xlabel("x, forward (m)", fontsize=8)
            ax.xaxis.set_major_locator(mticker.MultipleLocator(0.2))
            ax.xaxis.set_minor_locator(mticker.MultipleLocator(0.05))
            ax.grid(axis="x", which="major", color="#d0d0d0", lw=0.6, zorder=0)
            ax.set_ylabel("z (m)", fontsize=8)
            # The start line: where the walk began, scrolling out of view as it goes.
            ax.axvline(x_start, color="#7a7a7a", lw=0.8, ls="--", zorder=0.55)
            self.start_label = ax.text(x_start, Z_HIGH_M - 0.02, " start", fontsize=7, color="#555555",
                                       va="top", ha="left", clip_on=True)
        else:
            ax.set_xlabel("y, the robot's left (m)", fontsize=8)
            ax.xaxis.set_major_locator(mticker.MultipleLocator(0.1))
            ax.set_ylabel("z (m)", fontsize=8)
            centre, half = front[0], front[1] / 2  # the robot's lateral range, with a margin
            ax.set_xlim(centre - half, centre + half)  # the robot faces the viewer: its left on the right
            self.draw_ground(None)

    def ground_profile(self, lo, hi, across):
        """Points (h, z) of the ground along this view's horizontal axis at `across` (the
        robot's other coordinate)."""
        h = np.linspace(lo, hi, 241)
        if self.terrain is None:
            return h, np.zeros_like(h)
        if self.kind == "side":
            return h, self.terrain.height(h, across)
        return h, self.terrain.height(across, h)

    def draw_ground(self, across):
        lo, hi = sorted(self.ax.get_xlim())
        h, z = self.ground_profile(lo - 0.05, hi + 0.05, 0.0 if across is None else across)
        self.ground.set_xy(np.vstack([np.column_stack([h, z]), [[h[-1], Z_LOW_M - 1], [h[0], Z_LOW_M - 1]]]))
        self.ground_line.set_data(h, z)

    def update(self, posed, contacts, torso):
        if self.kind == "side":
            self.ax.set_xlim(torso[0] - SIDE_SPAN_M / 2, torso[0] + SIDE_SPAN_M / 2)
            self.draw_ground(torso[1])
        elif self.terrain is not None:
            self.draw_ground(torso[0])
        a = self.h_axis
        for patch, (grp, kind, pts, radius) in zip(self.patches, posed):
            depth = self.depth_sign * (pts[:, self.depth_axis].mean() - torso[self.depth_axis])
            patch.set_zorder(3 + max(-0.9, min(0.9, depth)))
            if kind == "box":
                patch.set_xy(hull(np.round(pts[:, [a, 2]], 9)))
            else:
                patch.set_center((pts[0, a], pts[0, 2]))
        self.contacts.set_data(contacts[:, a], contacts[:, 2])


def result_text(result, narrow=False):
    if result is None:
        return "no result: the trace was cut short"
    fitness = result.get("fitness", {}).get("total")
    fit = f"fitness {fitness:.3f} (lower is better)" if isinstance(fitness, (int, float)) else "no fitness"
    if result.get("fell"):
        when = result.get("fall_time_s")
        fell = f"fell at {when:.3f} s" if isinstance(when, (int, float)) else "fell"
    else:
        fell = "did not fall"
    distance = result.get("distance_m")
    walked = f"distance {distance:.2f} m" if isinstance(distance, (int, float)) else ""
    text = " · ".join(part for part in (fell, walked) if part)
    return text + ("\n" if narrow else " · ") + fit


class Renderer:
    def __init__(self, header, ticks, result, view, width, sel, name):
        self.ticks, self.result = ticks, result
        self.body = Body(header)
        terrain = terrain_of(header, name)
        x_start = ticks[0]["link_poses"][0][0]
        self.sensor_x0 = ticks[0].get("torso_position_m", ticks[0]["link_poses"][0])[0]
        ys = [ticks[i]["link_poses"][0][1] for i in sel]
        kinds = ["side", "front"] if view == "both" else [view]
        front_min = FRONT_MIN_SPAN_M if view == "both" else 0.9  # alone, wide enough for the captions
        spans = {"side": SIDE_SPAN_M, "front": max(front_min, max(ys) - min(ys) + 0.35)}
        # Laid out in inches from the panels' data sizes (equal aspect, SCALE_IN_PER_M), so
        # that the text keeps its size next to the robot in every view; --width sets the dpi.
        left_in, gap_in, right_in, bottom_in = 0.55, 0.7, 0.2, 0.62
        fig_w = left_in + sum(spans[k] for k in kinds) * SCALE_IN_PER_M + gap_in * (len(kinds) - 1) + right_in
        self.narrow = fig_w < 7  # the result caption on two lines
        top_in = 0.95 if self.narrow else 0.78
        fig_h = (Z_HIGH_M - Z_LOW_M) * SCALE_IN_PER_M + top_in + bottom_in
        dpi = width / fig_w
        self.size = (int(width) // 2 * 2, int(round(fig_h * dpi / 2)) * 2)  # even: yuv420p
        self.fig = Figure(figsize=(self.size[0] / dpi, self.size[1] / dpi), dpi=dpi, facecolor="white")
        self.canvas = FigureCanvasAgg(self.fig)
        self.views = []
        x = left_in
        for k in kinds:
            w = spans[k] * SCALE_IN_PER_M
            ax = self.fig.add_axes([x / fig_w, bottom_in / fig_h, w / fig_w, 1 - (top_in + bottom_in) / fig_h])
            ax.set_title("side view" if k == "side" else "front view", fontsize=9, loc="left", color="#333333")
            self.views.append(View(ax, k, self.body, terrain, x_start, ((min(ys) + max(ys)) / 2, spans["front"])))
            x += w + gap_in
        self.time_text = self.fig.text(left_in / fig_w, 1 - 0.12 / fig_h, "", fontsize=12, va="top",
                                       ha="left", family="monospace", weight="bold")
        self.end_text = self.fig.text(left_in / fig_w, 1 - 0.36 / fig_h, "", fontsize=9.5, va="top", ha="left",
                                      linespacing=1.3,
                                      color="#b3261e" if result and result.get("fell") else "#1e6b2f")
        self.fig.text(1 - 0.15 / fig_w, 1 - 0.12 / fig_h, os.path.basename(name), fontsize=8, va="top",
                      ha="right", color="#777777")
        self.fig.text(1 - 0.15 / fig_w, 0.1 / fig_h,
                      "left limbs blue, right red  ·  yellow: sole sensor in contact (> 0.5 N)",
                      fontsize=7.5, va="bottom", ha="right", color="#555555")

    def frame(self, index, final):
        tick = self.ticks[index]
        posed, contacts = self.body.pose(tick)
        torso = tick["link_poses"][0]
        for v in self.views:
            v.update(posed, contacts, torso)
        # The distance as the result counts it: the torso sensor's forward displacement.
        walked = tick.get("torso_position_m", torso)[0] - self.sensor_x0
        self.time_text.set_text(f"t = {tick['t']:5.2f} s    distance {walked:5.2f} m")
        self.end_text.set_text(result_text(self.result, self.narrow) if final else "")
        self.canvas.draw()
        rgba = np.asarray(self.canvas.buffer_rgba())
        return np.ascontiguousarray(rgba[:, :, :3])


# --- writing -----------------------------------------------------------------------------------

def encoder():
    """libx264 when this ffmpeg has it, else mpeg4; exits when there is no ffmpeg."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        fail("ffmpeg not found: an .mp4 needs it (Debian: apt-get install ffmpeg); or write a .gif")
    try:
        listed = subprocess.run([ffmpeg, "-hide_banner", "-encoders"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        fail(f"cannot run {ffmpeg}: {e}")
    names = {line.split()[1] for line in listed.stdout.splitlines() if len(line.split()) > 1}
    return ffmpeg, ("libx264" if "libx264" in names else "mpeg4")


class Mp4:
    def __init__(self, path, size, fps, ffmpeg, codec):
        quality = ["-preset", "medium", "-crf", "20"] if codec == "libx264" else ["-q:v", "3"]
        self.command = [ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
                        "-s", f"{size[0]}x{size[1]}", "-r", f"{fps:g}", "-i", "-", "-an", "-c:v", codec, *quality,
                        "-threads", "2", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", path]
        self.errors = tempfile.TemporaryFile()
        self.process = subprocess.Popen(self.command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                        stderr=self.errors)

    def _failed(self, what):
        self.errors.seek(0)
        err = self.errors.read().decode(errors="replace").strip()[-1500:]
        return f"ffmpeg {what}" + (f": {err}" if err else "")

    def add(self, rgb):
        try:
            self.process.stdin.write(rgb.tobytes())
        except (BrokenPipeError, OSError):
            self.process.wait()
            raise RuntimeError(self._failed(f"stopped (exit {self.process.returncode})"))

    def close(self):
        try:
            self.process.stdin.close()
        except OSError:
            pass
        code = self.process.wait()
        if code != 0:
            raise RuntimeError(self._failed(f"exited {code}"))

    def abort(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()


class Gif:
    def __init__(self, path, fps):
        self.path, self.duration = path, int(round(1000 / fps))
        self.frames, self.palette = [], None

    def add(self, rgb):
        image = Image.fromarray(rgb, "RGB")
        if self.palette is None:
            # One palette for every frame (no flicker), from the first frame with the
            # contact colour added: the colours of a frame are those of the whole film.
            probe = Image.new("RGB", (image.width, image.height + 16), CONTACT_COLOUR)
            probe.paste(image, (0, 0))
            self.palette = probe.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        self.frames.append(image.quantize(palette=self.palette, dither=Image.Dither.NONE))

    def close(self, hold_frames):
        durations = [self.duration] * len(self.frames)
        durations[-1] += hold_frames * self.duration
        self.frames[0].save(self.path, format="GIF", save_all=True, append_images=self.frames[1:],
                            duration=durations, loop=0, optimize=False, disposal=1)

    def abort(self):
        pass


# --- main --------------------------------------------------------------------------------------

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


if __name__ == "__main__":
    try:
        import numpy as np
        from PIL import Image
        from matplotlib import patches as mpatches, ticker as mticker
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as e:
        sys.exit(f"{PROG}: {e.name} is missing (Debian: apt-get install python3-matplotlib python3-pil; "
                 "run with /usr/bin/python3)")
    main()
