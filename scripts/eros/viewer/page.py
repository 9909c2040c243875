"""What the 3D replay (scripts/replay.py) and the dashboard (scripts/dashboard.py) share:
reading a trace for the replay, the compact replay data, the three.js sources, and the
self-contained replay page. Standard library only; docs/viewer.md.

    header, ticks, result = viewerlib.load_trace("walk.trace")    # ViewerError if unusable
    data = viewerlib.replay_data(header, ticks, result, fps=50)   # what ErosReplay draws
    html = viewerlib.replay_page(data, "my walk")                 # one HTML file, no network
    viewerlib.write_atomic("walk.html", html)

Every failure a user can cause raises ViewerError with a message naming the file.
"""
import html
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import eroslib  # noqa: E402

VIEWER_DIR = os.path.join(os.path.dirname(os.path.realpath(__file__)), "viewer")
THREE_DIR = "/usr/share/javascript/three"
THREE_JS = os.path.join(THREE_DIR, "build", "three.min.js")
ORBIT_JS = os.path.join(THREE_DIR, "examples", "js", "controls", "OrbitControls.js")
TRACE_SCHEMA = 2
DATA_FORMAT = "eros-replay"
DATA_VERSION = 1
_UMASK = os.umask(0o022)  # read once, at import (os.umask can only be read by setting it)
os.umask(_UMASK)


class ViewerError(Exception):
    """A trace, a file or a dependency the replay cannot use; the message says which and why."""


# --- sources -----------------------------------------------------------------------------------

def _read_text(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise ViewerError(f"cannot read {what} {path}: {e.strerror}") from None


def three_paths():
    """(three.min.js, OrbitControls.js) of Debian's libjs-three; ViewerError when missing."""
    for path in (THREE_JS, ORBIT_JS):
        if not os.path.isfile(path):
            raise ViewerError(f"{path} is missing: the replay needs three.js from the Debian package libjs-three "
                              "(sudo apt-get install libjs-three)")
    return THREE_JS, ORBIT_JS


def three_sources():
    """The text of three.min.js and OrbitControls.js (libjs-three)."""
    three, orbit = three_paths()
    return _read_text(three, "three.js"), _read_text(orbit, "three.js's OrbitControls")


def viewer_path(name):
    """A file of scripts/viewer/ (replay.js, replay.css, dashboard.js, ...)."""
    return os.path.join(VIEWER_DIR, name)


def viewer_sources():
    """The text of scripts/viewer/replay.js and replay.css."""
    return (_read_text(viewer_path("replay.js"), "the viewer"),
            _read_text(viewer_path("replay.css"), "the viewer's style sheet"))


# --- the trace ---------------------------------------------------------------------------------

def load_trace(path):
    """An `eros eval --trace` file as (header, ticks, result), checked for the replay: schema 2
    with link shapes, every tick with its link poses. ViewerError otherwise."""
    if os.path.isdir(path):
        raise ViewerError(f"{path} is a directory, not a trace")
    try:
        header, ticks, result = eroslib.parse_trace(path)
    except eroslib.TraceError as e:
        raise ViewerError(str(e)) from None
    check_trace(path, header, ticks)
    return header, ticks, result


def check_trace(path, header, ticks):
    """ViewerError unless the header and ticks carry what the replay draws."""
    if not isinstance(header, dict):
        raise ViewerError(f"{path}: not an eros trace (no trace_header line)")
    schema = header.get("schema")
    if schema != TRACE_SCHEMA or "link_shapes" not in header:
        if isinstance(schema, int) and schema > TRACE_SCHEMA:
            raise ViewerError(f"{path}: trace schema {schema} is newer than this replay reads ({TRACE_SCHEMA}): "
                              "update scripts/ to the eros that wrote it")
        raise ViewerError(f"{path}: trace schema {schema} has no link shapes and link poses (schema {TRACE_SCHEMA} "
                          f"has): re-run `eros eval ... --trace {path}` with this eros to record them")
    links, shapes = header.get("links"), header.get("link_shapes")
    if (not isinstance(links, list) or not links or not isinstance(shapes, list) or len(shapes) != len(links)
            or any(not isinstance(entry, dict) or entry.get("name") != name for entry, name in zip(shapes, links))):
        raise ViewerError(f"{path}: the header's links and link_shapes do not match")
    for shape_list in shapes:
        for shape in shape_list.get("shapes", []) if isinstance(shape_list, dict) else [None]:
            if not isinstance(shape, dict) or shape.get("kind") not in ("box", "sphere"):
                raise ViewerError(f"{path}: link_shapes holds a shape that is neither a box nor a sphere: {shape!r}")
    for sensor in header.get("sole_sensors", []):
        if not (isinstance(sensor, dict) and isinstance(sensor.get("link"), int) and 0 <= sensor["link"] < len(links)
                and _numbers(sensor.get("position_m"), 3)):
            raise ViewerError(f"{path}: a sole sensor names no link of the header: {sensor!r}")
    sensors = len(header.get("sole_sensors", []))
    for number, tick in enumerate(ticks, 2):
        where = f"{path}:{number}"
        if not isinstance(tick, dict):
            raise ViewerError(f"{where}: a tick that is not a JSON object")
        if not isinstance(tick.get("t"), (int, float)):
            raise ViewerError(f"{where}: a tick without its time t")
        poses = tick.get("link_poses")
        if not isinstance(poses, list) or len(poses) != len(links) or not all(_numbers(p, 7) for p in poses):
            raise ViewerError(f"{where}: link_poses is not {len(links)} poses [x, y, z, qx, qy, qz, qw] "
                              "(a diverged simulation?)")
        if not _numbers(tick.get("sole_force_n"), sensors):
            raise ViewerError(f"{where}: sole_force_n is not {sensors} numbers")
        if not _numbers(tick.get("torso_position_m"), 3) or not _numbers(
                [tick.get("torso_pitch_rad"), tick.get("torso_roll_rad")], 2):
            raise ViewerError(f"{where}: no torso position, pitch and roll")
    terrain = header.get("terrain")
    if terrain is not None:
        heights = _flat_heights(terrain)
        try:
            ok = (int(terrain["columns"]) >= 2 and int(terrain["rows"]) >= 2 and heights is not None
                  and len(heights) == int(terrain["columns"]) * int(terrain["rows"])
                  and _numbers([terrain["cell_m"], terrain["origin_x_m"], terrain["origin_y_m"]], 3))
        except (KeyError, TypeError, ValueError):
            ok = False
        if not ok:
            raise ViewerError(f"{path}: the header's terrain is not columns x rows heights with cell_m and origin")


def _numbers(values, count):
    return (isinstance(values, list) and len(values) == count
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in values))


def _flat_heights(terrain):
    """heights_m as one list, row by row (a list of rows is flattened)."""
    heights = terrain.get("heights_m")
    if not isinstance(heights, list):
        return None
    if heights and isinstance(heights[0], list):
        heights = [h for row in heights for h in row]
    return heights if _numbers(heights, len(heights)) else None


# --- the compact data --------------------------------------------------------------------------

def _r(x, digits):
    """x rounded, as an int when whole (shorter JSON), never -0."""
    v = round(x, digits)
    return int(v) if v == int(v) else v


def decimate(ticks, fps):
    """The ticks one per 1/fps seconds (every tick when they are sparser), always the last."""
    if fps <= 0:
        raise ViewerError(f"--fps {fps}: give frames per second above 0")
    period = 1.0 / fps
    kept, next_t = [], None
    for tick in ticks:
        t = tick["t"]
        if next_t is None or t >= next_t - 1e-9:
            kept.append(tick)
            next_t = (t if next_t is None else next_t) + period
            while next_t <= t + 1e-9:
                next_t += period
    if kept[-1] is not ticks[-1]:
        kept.append(ticks[-1])
    return kept


def replay_data(header, ticks, result, fps=50, title=None, source=None):
    """The compact replay of a trace (what ErosReplay.create and load take): the ticks
    decimated to FPS, positions rounded to 0.1 mm, quaternions to 5 decimals; per frame t,
    poses (every link's [x y z qx qy qz qw], flat), sole (the sole forces, N), pitch and
    roll (torso, rad) and x (torso, m); the header's links, shapes, sole sensors and
    terrain; the trace's result (None when it has none)."""
    frames = {"t": [], "poses": [], "sole": [], "pitch": [], "roll": [], "x": []}
    for tick in decimate(ticks, fps):
        frames["t"].append(_r(tick["t"], 4))
        flat = []
        for pose in tick["link_poses"]:
            flat.extend(_r(v, 4) for v in pose[:3])
            flat.extend(_r(v, 5) for v in pose[3:7])
        frames["poses"].append(flat)
        frames["sole"].append([_r(f, 2) for f in tick["sole_force_n"]])
        frames["pitch"].append(_r(tick["torso_pitch_rad"], 5))
        frames["roll"].append(_r(tick["torso_roll_rad"], 5))
        frames["x"].append(_r(tick["torso_position_m"][0], 4))
    shapes = []
    for link in header["link_shapes"]:
        out = []
        for s in link.get("shapes", []):
            shape = {"kind": s["kind"], "centre_m": [_r(v, 5) for v in s.get("centre_m", [0, 0, 0])]}
            if s["kind"] == "box":
                shape["size_m"] = [_r(v, 5) for v in s["size_m"]]
            else:
                shape["radius_m"] = _r(s["radius_m"], 5)
            out.append(shape)
        shapes.append({"name": link.get("name", ""), "shapes": out})
    terrain = header.get("terrain")
    if terrain is not None:
        terrain = {"columns": int(terrain["columns"]), "rows": int(terrain["rows"]), "cell_m": terrain["cell_m"],
                   "origin_x_m": terrain["origin_x_m"], "origin_y_m": terrain["origin_y_m"],
                   "heights_m": [_r(h, 4) for h in _flat_heights(terrain)]}
    if result is not None:
        result = {k: v for k, v in result.items() if k not in ("event", "sls")}
    return {
        "format": DATA_FORMAT, "version": DATA_VERSION,
        "title": title or "", "source": source or "",
        "model": header.get("model", ""),
        "seconds": header.get("seconds"), "control_step_s": header.get("control_step_s"), "fps": fps,
        "links": list(header["links"]), "link_shapes": shapes,
        "sole_sensors": [{"name": s.get("name", ""), "link": s["link"], "position_m": [_r(v, 5) for v in s["position_m"]]}
                         for s in header.get("sole_sensors", [])],
        "terrain": terrain,
        "result": result,
        "frames": frames,
    }


def data_json(data):
    """The data as compact JSON that is safe inside an HTML <script> element."""
    return script_safe(json.dumps(data, separators=(",", ":"), allow_nan=False))


def script_safe(text):
    """Text for an inline <script>: no "</" (which could end the element) nor "<!--"; in JSON
    and in the string literals of JavaScript "<\\/" and "<\\!--" mean the same."""
    return text.replace("</", "<\\/").replace("<!--", "<\\!--")


# --- the page ----------------------------------------------------------------------------------

PAGE_STYLE = """
html, body { margin: 0; height: 100%; background: #dde5ee; }
#replay { position: fixed; inset: 0; }
"""

# Runs after three.js, OrbitControls and replay.js: the viewer on the whole page, the space
# bar anywhere, and #t=SECONDS in the address to open paused at that time.
PAGE_BOOT = """
(function () {
  'use strict';
  var box = document.getElementById('replay');
  var match = /(?:^#|&)t=([0-9.]+)/.exec(location.hash || '');
  var viewer;
  try {
    var data = JSON.parse(document.getElementById('eros-replay-data').textContent);
    if (typeof ErosReplay === 'undefined') throw new Error('replay.js did not load');
    viewer = ErosReplay.create(box, data, { keyboard: document, autoplay: !match });
    if (match && viewer.ready) viewer.seekTime(parseFloat(match[1]));
  } catch (e) {
    var early = window.__erosEarlyErrors || [];
    var message = 'The replay could not start: ' + (e && e.message || e) + (early.length ? ' (' + early.join('; ') + ')' : '');
    box.textContent = message;
    box.style.padding = '2em';
    viewer = { ready: false, frames: 0, frame: 0, playing: false, errors: [message],
               seek: function () { return 0; }, play: function () {}, pause: function () {} };
  }
  (window.__erosEarlyErrors || []).forEach(function (m) { viewer.errors.push(m); });
  window.addEventListener('error', function (e) { viewer.errors.push(String(e.message || e)); });
  window.erosReplay = viewer;
})();
"""

EARLY_ERRORS = """window.__erosEarlyErrors = [];
window.addEventListener('error', function (e) { if (!window.erosReplay) window.__erosEarlyErrors.push(String(e.message || e)); });"""


def replay_page(data, title=None):
    """One self-contained HTML page (three.js, OrbitControls, the viewer and the data inline)."""
    three, orbit = three_sources()
    js, css = viewer_sources()
    title = title or data.get("title") or "eros replay"
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{html.escape(title)}</title>",
        "<style>" + css.replace("</", "<\\/") + PAGE_STYLE + "</style>",
        "</head><body>",
        '<div id="replay"></div>',
        "<noscript>The replay needs JavaScript.</noscript>",
        f"<script>{EARLY_ERRORS}</script>",
        "<script>\n" + script_safe(three) + "\n</script>",
        "<script>\n" + script_safe(orbit) + "\n</script>",
        "<script>\n" + script_safe(js) + "\n</script>",
        '<script type="application/json" id="eros-replay-data">' + data_json(data) + "</script>",
        "<script>" + PAGE_BOOT + "</script>",
        "</body></html>",
        "",
    ]
    return "\n".join(parts)


def write_atomic(path, text):
    """Writes TEXT to PATH through a temporary file beside it and a rename, so PATH is never
    half written; ViewerError when the directory cannot take it (the temporary file is removed)."""
    directory = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise ViewerError(f"{path} is a directory")
    if not os.path.isdir(directory):
        raise ViewerError(f"cannot write {path}: no directory {directory}")
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=directory)
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644 & ~_UMASK)
        os.replace(tmp, path)
        tmp = None
    except OSError as e:
        raise ViewerError(f"cannot write {path}: {e.strerror or e}") from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
