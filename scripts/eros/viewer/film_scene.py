"""What animate draws, frame by frame: the robot's collision shapes posed from a trace's link
poses, seen from the side and from the front on the ground (or the heightfield's profile),
with the soles in contact and the captions, rendered by matplotlib into RGB frames."""
import os
import sys

import numpy as np
from matplotlib import patches as mpatches, ticker as mticker
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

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
