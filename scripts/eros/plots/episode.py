"""Pictures of one episode from an `eros eval --trace` file, in the style of the paper's
figures. Writes into DIR:
  joints.png    joint angles of both legs: hip pitch, knee, ankle pitch, hip roll, ankle roll
  cpg.png       the coupled neurons' outputs θ of the same joints, right against left (Fig. 12)
  tilt.png      torso tilt and angular velocity, roll and pitch (Figs. 10, 11)
  distance.png  forward distance and lateral drift over time (Fig. 9)
  strip.png     stick figures seen from the side and from the front (Fig. 13)

    /usr/bin/python3 scripts/plot_episode.py TRACE.jsonl --out DIR [--from 4 --to 6] [--frames 12]
"""
import argparse
import os

from eros.io import read_trace
from eros.plots.mpl import pyplot

plt = pyplot()

LEG_JOINTS = [("hip_pitch", "hip pitch (hip-x)"), ("knee", "knee"), ("ankle_pitch", "ankle pitch (ankle-x)"),
              ("hip_roll", "hip roll (hip-y)"), ("ankle_roll", "ankle roll (ankle-y)")]
BONES = [("pelvis", "{s}_hip"), ("{s}_hip", "{s}_knee"), ("{s}_knee", "{s}_ankle"), ("{s}_ankle", "{s}_toe"),
         ("{s}_ankle", "{s}_heel"), ("{s}_heel", "{s}_toe"), ("pelvis", "head_top"), ("{s}_shoulder", "{s}_elbow"),
         ("{s}_elbow", "{s}_hand"), ("{s}_shoulder", "head_top")]


def read(path):
    header, ticks, _ = read_trace(path)
    return header, ticks


def joint_figure(header, ticks, out, t0, t1):
    names = [j["name"] for j in header["joints"]]
    sel = [k for k in ticks if t0 <= k["t"] <= t1]
    t = [k["t"] for k in sel]
    fig, axes = plt.subplots(len(LEG_JOINTS), 1, figsize=(9, 10), sharex=True)
    for ax, (joint, label) in zip(axes, LEG_JOINTS):
        for side, colour in (("left", "tab:blue"), ("right", "tab:red")):
            i = names.index(f"{side}_{joint}")
            ax.plot(t, [k["angle_rad"][i] for k in sel], color=colour, label=f"{side} measured")
            ax.plot(t, [k["target_rad"][i] for k in sel], color=colour, ls="--", lw=0.8, label=f"{side} target")
        ax.set_ylabel(f"{label}\n(rad)", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=4, loc="upper right")
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Joint angles while walking: pitch joints anti-phase, roll joints in phase")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "joints.png"), dpi=90)
    plt.close(fig)


# Fig. 12's signals: the coupled neurons' outputs θ_n (Table 1 numbers), right and left.
CPG_PAIRS = [("hip-x (hip pitch)", 1, 3), ("knee", 2, 4), ("ankle-x (ankle pitch)", 7, 8),
             ("hip-y (hip roll)", 5, 6), ("ankle-y (ankle roll)", 9, 10)]


def cpg_figure(ticks, out, t0, t1):
    sel = [k for k in ticks if t0 <= k["t"] <= t1]
    t = [k["t"] for k in sel]
    fig, axes = plt.subplots(len(CPG_PAIRS), 1, figsize=(9, 10), sharex=True)
    for ax, (label, right, left) in zip(axes, CPG_PAIRS):
        ax.plot(t, [k["theta"][right - 1] for k in sel], color="tab:red", label=f"right θ{right}")
        ax.plot(t, [k["theta"][left - 1] for k in sel], color="tab:blue", label=f"left θ{left}")
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Output of the coupled neurons while walking (cf. Fig. 12): x-joints anti-phase between the legs, "
                 "y-joints in phase", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cpg.png"), dpi=90)
    plt.close(fig)


def tilt_figure(ticks, out):
    t = [k["t"] for k in ticks]
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    axes[0][0].plot(t, [k["torso_roll_rad"] for k in ticks], color="tab:green")
    axes[0][0].set_title("tilt, roll (Fig. 11)")
    axes[0][1].plot(t, [k["torso_pitch_rad"] for k in ticks], color="tab:purple")
    axes[0][1].set_title("tilt, pitch (Fig. 11)")
    axes[1][0].plot(t, [k["angular_velocity_rad_s"][0] for k in ticks], color="tab:green")
    axes[1][0].set_title("angular velocity, roll (Fig. 10)")
    axes[1][1].plot(t, [k["angular_velocity_rad_s"][1] for k in ticks], color="tab:purple")
    axes[1][1].set_title("angular velocity, pitch (Fig. 10)")
    for ax in axes[0]:
        ax.set_ylabel("rad")
    for ax in axes[1]:
        ax.set_ylabel("rad/s")
        ax.set_xlabel("time (s)")
    for row in axes:
        for ax in row:
            ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tilt.png"), dpi=90)
    plt.close(fig)


def distance_figure(ticks, out):
    t = [k["t"] for k in ticks]
    x0, y0 = ticks[0]["torso_position_m"][:2]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, [k["torso_position_m"][0] - x0 for k in ticks], label="forward distance")
    ax.plot(t, [k["torso_position_m"][1] - y0 for k in ticks], label="lateral drift")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("m")
    ax.set_title("Walking length over time (cf. Fig. 9)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "distance.png"), dpi=90)
    plt.close(fig)


def strip_figure(header, ticks, out, frames, t0, t1):
    names = header["key_points"]
    sel = [k for k in ticks if t0 <= k["t"] <= t1]
    step = max(1, len(sel) // frames)
    shots = sel[::step][:frames]
    fig, (side, front) = plt.subplots(2, 1, figsize=(14, 7))
    for n, k in enumerate(shots):
        p = {name: k["key_points_m"][i] for i, name in enumerate(names)}
        # Side view: each frame shifted right by a fixed spacing on top of its real x, so
        # frames do not overlap; the real progress shows in the ground marks.
        shift = n * 0.15
        for s, colour in (("left", "tab:blue"), ("right", "tab:red")):
            for a, b in BONES:
                a, b = a.format(s=s), b.format(s=s)
                side.plot([shift + p[a][0], shift + p[b][0]], [p[a][2], p[b][2]], color=colour, lw=1.5)
        side.text(shift + p["pelvis"][0], -0.05, f"{k['t']:.2f} s", ha="center", fontsize=7)
        # Front view: frames laid side by side along the page, each centred on its pelvis.
        offset = n * 0.35
        for s, colour in (("left", "tab:blue"), ("right", "tab:red")):
            for a, b in BONES:
                a, b = a.format(s=s), b.format(s=s)
                front.plot([offset + p[a][1] - p["pelvis"][1], offset + p[b][1] - p["pelvis"][1]], [p[a][2], p[b][2]],
                           color=colour, lw=1.5)
        front.text(offset, -0.05, f"{k['t']:.2f} s", ha="center", fontsize=7)
    side.axhline(0, color="k", lw=0.8)
    front.axhline(0, color="k", lw=0.8)
    side.set_aspect("equal")
    front.set_aspect("equal")
    side.set_title(f"Side view, {shots[0]['t']:.2f}–{shots[-1]['t']:.2f} s: x forward (m) plus 0.15 m per frame; "
                   "left leg blue, right red (cf. Fig. 13)")
    front.set_title("Front view (y, each frame centred on its pelvis)")
    front.set_xticks([])
    fig.tight_layout()
    fig.savefig(os.path.join(out, "strip.png"), dpi=90)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace", help="`eros eval --trace` file")
    p.add_argument("--out", required=True, help="folder for the PNGs")
    p.add_argument("--from", dest="t0", type=float, default=4.0, help="start of the joint plot and strip (s)")
    p.add_argument("--to", dest="t1", type=float, default=6.0, help="end of the joint plot and strip (s)")
    p.add_argument("--frames", type=int, default=12, help="stick figures in the strip")
    a = p.parse_args()
    header, ticks = read(a.trace)
    os.makedirs(a.out, exist_ok=True)
    t_end = ticks[-1]["t"]
    t0, t1 = min(a.t0, t_end), min(a.t1, t_end)
    if t1 <= t0:
        t0, t1 = 0.0, t_end
    joint_figure(header, ticks, a.out, t0, t1)
    cpg_figure(ticks, a.out, t0, t1)
    tilt_figure(ticks, a.out)
    distance_figure(ticks, a.out)
    strip_figure(header, ticks, a.out, a.frames, t0, t1)
    print(f"wrote joints.png, cpg.png, tilt.png, distance.png, strip.png to {a.out}")


if __name__ == "__main__":
    main()
