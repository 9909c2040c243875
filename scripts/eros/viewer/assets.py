"""The files the pages are made of: three.js and its OrbitControls from Debian's libjs-three,
and the viewer's own JavaScript and CSS, installed with the package in static/."""
import os

from eros.viewer.errors import ViewerError

STATIC_DIR = os.path.join(os.path.dirname(os.path.realpath(__file__)), "static")
THREE_DIR = "/usr/share/javascript/three"
THREE_JS = os.path.join(THREE_DIR, "build", "three.min.js")
ORBIT_JS = os.path.join(THREE_DIR, "examples", "js", "controls", "OrbitControls.js")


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
    """A file of the viewer's static/ folder (replay.js, replay.css, dashboard.js, ...)."""
    return os.path.join(STATIC_DIR, name)


def viewer_sources():
    """The text of static/replay.js and replay.css."""
    return (_read_text(viewer_path("replay.js"), "the viewer"),
            _read_text(viewer_path("replay.css"), "the viewer's style sheet"))
