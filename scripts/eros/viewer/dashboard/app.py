#!/usr/bin/python3
"""A live dashboard of `eros evolve` runs in the browser, served from this machine.

It follows events files while their evolutions run (or after they finished): every run
of every file is a panel with Fig. 8's curves (the best's total fitness, its stability
and speed parts, the population's mean; as plot_fitness.py), the best's genes over the
generations (each in its own range), the evaluations per second, the status and the
generation, and the current best's walk in 3D: when a run's best changes, the dashboard
replays it in the background (`eros eval --from EVENTS --run K --generation G --trace`,
one at a time) and the panel's viewer loads the walk. The page polls the server and
redraws without reloading. Only localhost by default; no network needed (three.js from
Debian's libjs-three). docs/viewer.md.

    /usr/bin/python3 scripts/dashboard.py EVENTS.jsonl [MORE.jsonl ...] [--port 8765] [--host 127.0.0.1]
                                          [--eros PATH] [--poll SECONDS]

then open the URL it prints (http://127.0.0.1:8765/). A file that does not exist yet is
waited for; a file that grows is re-read; Ctrl-C stops the dashboard.
"""
import argparse
import errno
import http.server
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import eroslib  # noqa: E402
import viewerlib  # noqa: E402

PROG = "dashboard"
REPLAY_FPS = 40            # frames per second of the replays the page loads
REPLAY_TIMEOUT_S = 600     # an `eros eval` that takes longer is stopped
MAX_LINE_ERRORS = 20       # bad lines listed per file
TAIL_BYTES = 256           # bytes before the read position kept to notice a rewritten file
STATIC = {                 # URL path -> (file, content type)
    "/static/three.min.js": (viewerlib.THREE_JS, "text/javascript"),
    "/static/OrbitControls.js": (viewerlib.ORBIT_JS, "text/javascript"),
    "/static/replay.js": (viewerlib.viewer_path("replay.js"), "text/javascript"),
    "/static/replay.css": (viewerlib.viewer_path("replay.css"), "text/css"),
    "/static/dashboard.js": (viewerlib.viewer_path("dashboard.js"), "text/javascript"),
    "/static/dashboard.css": (viewerlib.viewer_path("dashboard.css"), "text/css"),
}


def log(message):
    print(f"{PROG}: {message}", file=sys.stderr, flush=True)


# --- following the events files ----------------------------------------------------------------

class BadEvent(ValueError):
    """An event the dashboard cannot use (the message says what is missing)."""


class Run:
    """One run of an events file, from its `run` event on."""

    def __init__(self, event):
        try:
            self.eps = eroslib.fitness_weights(event)
            self.genes = [{"name": name, "min": lo, "max": hi} for name, lo, hi in eroslib.run_genes(event)]
        except (KeyError, TypeError, ValueError) as e:
            raise BadEvent(f"a run event without its settings.episode.fitness or genes ({e})") from None
        settings = event.get("settings", {})
        self.run_id = event.get("run_id", 0)
        self.seed = event.get("seed")
        self.algorithm = settings.get("algorithm", "ssga")
        self.total_generations = (settings.get("ga") or {}).get("generations")
        self.started_utc = event.get("started_utc")
        self.generations = {}   # generation -> compact record
        self.order = []         # (wall_s, evaluations) of the generation events in file order
        self.evaluations_seen = 0
        self.done = None

    def add_generation(self, event):
        try:
            g = int(event["generation"])
            b = event["best_fitness"]
            stability, speed = eroslib.fig8_parts(self.eps, b)
            record = {
                "total": float(b["total"]),
                "stability": stability,
                "speed": speed,
                "mean": float(event["mean_fitness"]),
                "genome": [float(x) for x in event["best_genome"]],
                "best_id": event.get("best_id"),
                "distance": event.get("best_distance_m"),
                "fell": event.get("best_fell"),
                "evaluations": event.get("evaluations"),
                "rate": event.get("evaluations_per_s"),
            }
        except (KeyError, TypeError, ValueError) as e:
            raise BadEvent(f"a generation event without its best_fitness, best_genome or mean_fitness ({e})") from None
        self.generations[g] = record
        if isinstance(event.get("wall_s"), (int, float)) and isinstance(event.get("evaluations"), int):
            self.order.append((float(event["wall_s"]), event["evaluations"]))
            del self.order[:-50]

    def best_key(self):
        """(ident, generation found) of the current best: ident changes when the best does;
        found is the first generation of the stretch at the end with this best."""
        if not self.generations:
            return None, None
        gens = sorted(self.generations)

        def ident(g):
            r = self.generations[g]
            return str(r["best_id"]) if r["best_id"] is not None else json.dumps(r["genome"])
        token, found = ident(gens[-1]), gens[-1]
        for g in reversed(gens):
            if ident(g) != token:
                break
            found = g
        return token, found

    def rates(self):
        """(recent, process) evaluations/s: recent from the evaluations counter and wall_s of the
        last (up to 10) generation events of the latest process (wall_s restarts with a resumed
        process), process the last generation's own evaluations_per_s."""
        recent = None
        if len(self.order) > 1:
            w1, n1 = self.order[-1]
            w0, n0 = w1, n1
            for w, n in reversed(self.order[-11:-1]):
                if w > w0 or n > n0:
                    break  # an earlier process
                w0, n0 = w, n
            if w1 > w0:
                recent = (n1 - n0) / (w1 - w0)
        process = self.generations[max(self.generations)]["rate"] if self.generations else None
        return recent, process

    def summary(self):
        gens = sorted(self.generations)
        status = self.done.get("status", "finished") if self.done else "running"
        recent, process = self.rates()
        series = {k: [self.generations[g][k] for g in gens] for k in ("total", "stability", "speed", "mean", "genome")}
        series["g"] = gens
        best = None
        if gens:
            last = self.generations[gens[-1]]
            _, found = self.best_key()
            best = {"total": last["total"], "distance_m": last["distance"], "fell": last["fell"],
                    "genome": last["genome"], "id": last["best_id"], "generation_found": found}
        evaluations = None
        if gens and isinstance(self.generations[gens[-1]]["evaluations"], int):
            evaluations = self.generations[gens[-1]]["evaluations"]
        if self.done and isinstance(self.done.get("evaluations"), int):
            evaluations = self.done["evaluations"]
        return {"run_id": self.run_id, "seed": self.seed, "algorithm": self.algorithm, "status": status,
                "generation": gens[-1] if gens else None, "generations_total": self.total_generations,
                "evaluations": evaluations if evaluations is not None else self.evaluations_seen,
                "rate_recent": recent, "rate_process": process, "started_utc": self.started_utc,
                "genes": self.genes, "eps": list(self.eps), "series": series, "best": best}


class EventsFile:
    """One events file, read as it grows: complete lines only (a line still being written is
    left for the next read); a file cut back or replaced is read again from the start."""

    def __init__(self, index, path):
        self.index, self.path = index, path
        self.name = os.path.basename(path) or path
        self.epoch = -1  # how many times the file was read again from its start (cut back, replaced)
        self._reset()
        self.status, self.message = "waiting", f"waiting for {path} to appear"
        self.mtime = None

    def _reset(self):
        self.epoch += 1
        self.offset = 0
        self.tail = b""
        self.line = 0
        self.runs = {}
        self.errors = []
        self.error_count = 0

    def _bad(self, number, message):
        self.error_count += 1
        if len(self.errors) < MAX_LINE_ERRORS:
            self.errors.append(f"{self.path}:{number}: {message}")

    def poll(self):
        """Reads what was added; True when anything the page shows changed."""
        before = (self.status, self.message)
        try:
            with open(self.path, "rb") as f:
                st = os.fstat(f.fileno())
                if not os.path.isfile(self.path):
                    raise IsADirectoryError(errno.EISDIR, "not a regular file")
                self.mtime = st.st_mtime
                changed = False
                if st.st_size < self.offset or (self.tail and not self._same_tail(f)):
                    self._reset()  # cut back (a resume) or replaced: start again
                    changed = True
                if st.st_size > self.offset:
                    f.seek(self.offset)
                    chunk = f.read(st.st_size - self.offset)
                    changed |= self._consume(chunk)
        except FileNotFoundError:
            if self.status != "waiting" and self.runs:
                self._reset()
            self.status, self.message = "waiting", f"waiting for {self.path} to appear"
            return (self.status, self.message) != before
        except IsADirectoryError:
            self.status, self.message = "error", f"{self.path} is a directory, not an events file"
            return (self.status, self.message) != before
        except OSError as e:
            self.status, self.message = "error", f"cannot read {self.path}: {e.strerror or e}"
            return (self.status, self.message) != before
        self.status = "ok"
        self.message = "" if self.runs else "no run event yet"
        return changed or (self.status, self.message) != before

    def _same_tail(self, f):
        start = self.offset - len(self.tail)
        f.seek(start)
        same = f.read(len(self.tail)) == self.tail
        return same

    def _consume(self, chunk):
        end = chunk.rfind(b"\n")
        if end < 0:
            return False  # not one complete line yet
        complete = chunk[:end + 1]
        changed = False
        for raw in complete.split(b"\n")[:-1]:
            self.line += 1
            if not raw.strip():
                continue
            try:
                event = json.loads(raw.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError) as e:
                self._bad(self.line, f"not a JSON line ({e})")
                changed = True
                continue
            try:
                changed |= self._event(event)
            except BadEvent as e:
                self._bad(self.line, str(e))
                changed = True
        self.offset += len(complete)
        self.tail = (self.tail + complete)[-TAIL_BYTES:]
        return changed

    def _event(self, event):
        if not isinstance(event, dict):
            raise BadEvent("not a JSON object")
        kind = event.get("event")
        run_id = event.get("run_id", 0)
        if kind == "run":
            self.runs[run_id] = Run(event)
            return True
        run = self.runs.get(run_id)
        if run is None:
            return False  # before its run event (plot_fitness.py skips these too)
        if kind == "generation":
            run.add_generation(event)
            return True
        if kind == "evaluation":
            run.evaluations_seen += 1
            return False
        if kind == "done":
            run.done = event
            return True
        return False

    def summary(self):
        return {"index": self.index, "path": self.path, "name": self.name, "status": self.status,
                "message": self.message, "errors": self.errors, "error_count": self.error_count,
                "runs": sorted(self.runs, key=str)}


# --- replaying the bests -----------------------------------------------------------------------

class Replayer(threading.Thread):
    """Replays the runs' bests one at a time with `eros eval --from ... --trace` and keeps each
    run's latest walk as compact replay data (a JSON file in the temporary directory).

    A run's state: token, generation and ready (the walk that can be served), pending
    (None, "queued" or "running") with pending_token and pending_generation (the best being
    replayed), message (why the last replay failed, else empty)."""

    def __init__(self, eros, directory, changed):
        super().__init__(name="replayer", daemon=True)
        self.eros, self.directory, self.changed = eros, directory, changed
        self.lock = threading.Condition()
        self.states = {}     # (file index, run_id) -> state (above), with the data file
        self.wanted = {}     # key -> (token, path, run_id, generation): the next replay per run
        self.stopping = False
        self.process = None
        self.count = 0
        self.disabled = None  # why no replay can run (no eros binary)

    def want(self, key, token, path, run_id, generation):
        """Asks for the replay of run KEY's best TOKEN (at GENERATION), unless it is done, queued,
        running, or failed already."""
        with self.lock:
            s = self.states.setdefault(key, {"token": None, "generation": None, "ready": False, "file": None,
                                             "pending": None, "pending_token": None, "pending_generation": None,
                                             "message": "", "failed_token": None})
            if token in (s["token"], s["pending_token"], s["failed_token"]):
                return
            if self.disabled:
                s.update({"message": self.disabled, "failed_token": token})
            else:
                s.update({"pending": "queued", "pending_token": token, "pending_generation": generation})
                self.wanted[key] = (token, path, run_id, generation)
                self.lock.notify()
        self.changed()

    def state(self, key):
        with self.lock:
            s = self.states.get(key)
            return None if s is None else {k: v for k, v in s.items() if k != "file"}

    def data_file(self, key, token=None):
        """The ready replay's data file of KEY (when TOKEN is given: only if it is that walk)."""
        with self.lock:
            s = self.states.get(key)
            if not s or not s["ready"] or (token and s["token"] != token):
                return None
            return s["file"]

    def stop(self):
        with self.lock:
            self.stopping = True
            self.lock.notify()
            process = self.process
        if process is not None and process.poll() is None:
            process.kill()

    def run(self):
        while True:
            with self.lock:
                while not self.wanted and not self.stopping:
                    self.lock.wait()
                if self.stopping:
                    return
                key = next(iter(self.wanted))
                token, path, run_id, generation = self.wanted.pop(key)
                self.states[key]["pending"] = "running"
            self.changed()
            ok, message, out = self._replay(key, path, run_id, generation, token)
            with self.lock:
                if self.stopping:
                    return
                s = self.states[key]
                if ok:
                    if s["file"] and s["file"] != out:
                        _remove(s["file"])
                    s.update({"token": token, "generation": generation, "ready": True, "file": out, "message": "",
                              "failed_token": None})
                else:
                    s.update({"message": message, "failed_token": token})
                if key not in self.wanted:  # else a newer best came meanwhile: it stays queued
                    s.update({"pending": None, "pending_token": None, "pending_generation": None})
            self.changed()

    def _replay(self, key, path, run_id, generation, token):
        """(ok, message, data file) of one replay."""
        self.count += 1
        trace = os.path.join(self.directory, f"best-{self.count}.trace")
        out = os.path.join(self.directory, f"replay-{key[0]}-{self.count}.json")
        command = [self.eros, "eval", "--from", path, "--run", str(run_id), "--generation", str(generation),
                   "--trace", trace]
        try:
            with self.lock:
                if self.stopping:
                    return False, "stopped", None
                self.process = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                                stderr=subprocess.PIPE)
            try:
                _, err = self.process.communicate(timeout=REPLAY_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.communicate()
                return False, f"the replay of generation {generation} took over {REPLAY_TIMEOUT_S} s: stopped", None
            code = self.process.returncode
            if code != 0:
                lines = [ln for ln in err.decode(errors="replace").splitlines() if ln.strip()]
                why = lines[-1] if lines else f"exit {code}"
                return False, f"the replay of generation {generation} failed: {why}", None
            header, ticks, result = viewerlib.load_trace(trace)
            data = viewerlib.replay_data(header, ticks, result, fps=REPLAY_FPS,
                                         title=f"run {run_id}: best of generation {generation}",
                                         source=os.path.basename(path))
            data["token"], data["generation"] = token, generation
            with open(out, "w", encoding="utf-8") as f:
                json.dump(data, f, separators=(",", ":"), allow_nan=False)
            return True, "", out
        except OSError as e:
            _remove(out)
            return False, f"cannot replay with {self.eros}: {e.strerror or e}", None
        except (viewerlib.ViewerError, ValueError) as e:
            _remove(out)
            return False, f"the replay's trace: {e}", None
        finally:
            with self.lock:
                self.process = None
            _remove(trace)


def _finite(value):
    """VALUE with every NaN and infinity replaced by None."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


def _remove(path):
    try:
        os.unlink(path)
    except OSError:
        pass


# --- the state the page polls ------------------------------------------------------------------

class Dashboard:
    def __init__(self, paths, eros, eros_problem, directory, poll):
        self.files = [EventsFile(i, p) for i, p in enumerate(paths)]
        self.poll_s = poll
        self.lock = threading.Lock()
        self.version = 0
        self._json = b""
        self._dirty = True
        self.replayer = Replayer(eros, directory, self._replay_changed)
        self.replayer.disabled = eros_problem and "no replays: " + eros_problem
        self.eros = eros
        self.eros_problem = eros_problem

    def _replay_changed(self):
        with self.lock:
            self._dirty = True
        self.publish()

    def poll(self):
        changed = False
        for f in self.files:
            changed |= f.poll()
        for f in self.files:
            for run_id, run in list(f.runs.items()):
                ident, found = run.best_key()
                if ident is not None:  # the file's epoch in the token: a rewritten file's bests are new
                    self.replayer.want((f.index, run_id), f"{f.epoch}:{ident}", f.path, run_id, found)
        if changed:
            with self.lock:
                self._dirty = True
        self.publish()

    def publish(self):
        with self.lock:
            if not self._dirty:
                return
            self._dirty = False
            self.version += 1
            now = time.time()
            runs = []
            for f in self.files:
                for run_id in sorted(f.runs, key=str):
                    run = f.runs[run_id]
                    s = run.summary()
                    ident, _ = run.best_key()
                    s.update({"key": f"{f.index}:{run_id}", "file": f.path, "file_index": f.index, "file_name": f.name,
                              "best_token": None if ident is None else f"{f.epoch}:{ident}",
                              "quiet_s": (now - f.mtime) if f.mtime else None,
                              "replay": self.replayer.state((f.index, run_id))})
                    runs.append(s)
            state = {"version": self.version, "poll_s": self.poll_s, "eros": self.eros,
                     "replays": self.eros_problem or "", "files": [f.summary() for f in self.files], "runs": runs}
            try:
                self._json = json.dumps(state, separators=(",", ":"), allow_nan=False).encode()
            except ValueError:  # a NaN or infinity in some file: null for the browser's JSON
                self._json = json.dumps(_finite(state), separators=(",", ":"), allow_nan=False).encode()

    def state_json(self):
        with self.lock:
            return self.version, self._json


# --- HTTP --------------------------------------------------------------------------------------

PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>eros dashboard</title>
<link rel="stylesheet" href="/static/replay.css">
<link rel="stylesheet" href="/static/dashboard.css">
</head><body>
<header class="db-header"><h1>eros dashboard</h1><span id="db-summary"></span><span id="db-connection"></span></header>
<div id="db-files"></div>
<main id="db-panels"></main>
<noscript>The dashboard needs JavaScript.</noscript>
<script>window.__erosEarlyErrors = []; window.addEventListener('error', function (e) {
  (window.erosDashboard ? window.erosDashboard.errors : window.__erosEarlyErrors).push(String(e.message || e)); });
window.erosDashboardConfig = __CONFIG__;</script>
<script src="/static/three.min.js"></script>
<script src="/static/OrbitControls.js"></script>
<script src="/static/replay.js"></script>
<script src="/static/dashboard.js"></script>
</body></html>
"""


def make_handler(dashboard):
    page = PAGE.replace("__CONFIG__", viewerlib.script_safe(json.dumps({"poll_s": dashboard.poll_s}))).encode()

    class Handler(http.server.BaseHTTPRequestHandler):
        server_version = "eros-dashboard"

        def log_message(self, format, *args):  # quiet: the page polls every few seconds
            pass

        def _send(self, code, body, kind="application/json", headers=()):
            try:
                self.send_response(code)
                self.send_header("Content-Type", kind + ("; charset=utf-8" if kind.startswith(("text", "application/json"))
                                                         else ""))
                self.send_header("Content-Length", str(len(body)))
                self.send_header("Cache-Control", "no-cache")
                for k, v in headers:
                    self.send_header(k, v)
                self.end_headers()
                if self.command != "HEAD":
                    self.wfile.write(body)
            except (BrokenPipeError, ConnectionResetError):
                pass

        def _error(self, code, message):
            self._send(code, json.dumps({"error": message}).encode())

        def do_HEAD(self):
            self.do_GET()

        def do_GET(self):
            url = urllib.parse.urlsplit(self.path)
            query = urllib.parse.parse_qs(url.query)
            if url.path in ("/", "/index.html"):
                return self._send(200, page, "text/html")
            if url.path in STATIC:
                path, kind = STATIC[url.path]
                try:
                    with open(path, "rb") as f:
                        body = f.read()
                except OSError as e:
                    return self._error(404, f"{path}: {e.strerror}")
                return self._send(200, body, kind)
            if url.path == "/api/state":
                version, body = dashboard.state_json()
                since = query.get("since", [""])[0]
                if since == str(version):
                    body = json.dumps({"version": version, "unchanged": True}).encode()
                return self._send(200, body)
            if url.path == "/api/replay":
                try:
                    key = (int(query["file"][0]), int(query["run"][0]))
                except (KeyError, ValueError, IndexError):
                    return self._error(400, "give file=INDEX&run=RUN_ID")
                # No replay (yet, or no longer: a newer best replaced it) is 204, not an error:
                # the page asks again when the state says a walk is ready.
                path = dashboard.replayer.data_file(key, query.get("token", [None])[0])
                if path is None:
                    return self._send(204, b"")
                try:
                    with open(path, "rb") as f:
                        body = f.read()
                except OSError:
                    return self._send(204, b"")
                return self._send(200, body)
            if url.path == "/favicon.ico":
                return self._send(204, b"", "image/x-icon")
            return self._error(404, f"no such page: {url.path}")

    return Handler


class Server(http.server.ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True


# --- main --------------------------------------------------------------------------------------

def main():
    p = argparse.ArgumentParser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("events", nargs="+", help="`eros evolve` events files (JSON lines; may be growing or not exist yet)")
    p.add_argument("--port", type=int, default=8765, help="the port to serve on (default 8765; 0: any free one)")
    p.add_argument("--host", default="127.0.0.1",
                   help="the address to serve on (default 127.0.0.1: this machine only)")
    p.add_argument("--eros", metavar="PATH", default=None,
                   help="the eros binary that replays the bests (default: $EROS, else <repo>/build/eros: "
                        f"{eroslib.default_eros()})")
    p.add_argument("--poll", type=float, default=2.0, metavar="SECONDS",
                   help="how often the files are re-read and the page asks for news (default 2)")
    a = p.parse_args()
    if not (0.2 <= a.poll <= 3600):
        sys.exit(f"{PROG}: --poll {a.poll:g}: give seconds between 0.2 and 3600")
    if not (0 <= a.port <= 65535):
        sys.exit(f"{PROG}: --port {a.port}: give a port between 0 and 65535")
    try:
        viewerlib.three_paths()
    except viewerlib.ViewerError as e:
        sys.exit(f"{PROG}: {e}")
    for name in ("dashboard.js", "dashboard.css", "replay.js", "replay.css"):
        if not os.path.isfile(viewerlib.viewer_path(name)):
            sys.exit(f"{PROG}: {viewerlib.viewer_path(name)} is missing (it comes with scripts/)")
    eros_problem = None
    if a.eros is not None:
        eroslib.require_eros(a.eros, PROG)
        eros = a.eros
    else:
        eros = eroslib.default_eros()
        if not (os.path.isfile(eros) and os.access(eros, os.X_OK)):
            eros_problem = (f"no eros binary at {eros} (build it, or start the dashboard with --eros PATH "
                            "or with EROS set)")
            log(f"{eros_problem}: showing the curves without the walks")
    paths = []
    for path in a.events:
        if path in paths:
            log(f"{path} is given twice: following it once")
        else:
            paths.append(path)

    directory = tempfile.mkdtemp(prefix="eros-dashboard-")
    httpd = None
    serving = False
    dashboard = None
    previous = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}

    def on_term(signum, frame):
        raise KeyboardInterrupt

    try:
        signal.signal(signal.SIGINT, on_term)  # also when started in the background, where SIGINT is ignored
        signal.signal(signal.SIGTERM, on_term)
        dashboard = Dashboard(paths, eros, eros_problem, directory, a.poll)
        try:
            httpd = Server((a.host, a.port), make_handler(dashboard))
        except OSError as e:
            if e.errno == errno.EADDRINUSE:
                sys.exit(f"{PROG}: port {a.port} on {a.host} is in use (another dashboard?): give --port N, "
                         "or --port 0 for any free port")
            sys.exit(f"{PROG}: cannot serve on {a.host}:{a.port}: {e.strerror or e}")
        host, port = httpd.server_address[:2]
        shown = f"[{host}]" if ":" in host else host
        if host not in ("127.0.0.1", "::1", "localhost"):
            log(f"serving on {host}: other machines can see these runs (the default, 127.0.0.1, is this machine only)")
        dashboard.poll()
        dashboard.replayer.start()
        threading.Thread(target=httpd.serve_forever, name="http", daemon=True).start()
        serving = True
        waiting = [f.path for f in dashboard.files if f.status == "waiting"]
        log(f"following {len(paths)} events file{'s' if len(paths) != 1 else ''}"
            + (f" ({len(waiting)} not there yet)" if waiting else "") + f"; open http://{shown}:{port}/ "
            "(Ctrl-C stops)")
        while True:
            time.sleep(a.poll)
            dashboard.poll()
    except KeyboardInterrupt:
        log("stopped")
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        if dashboard is not None:
            dashboard.replayer.stop()
        if httpd is not None:
            if serving:
                httpd.shutdown()
            httpd.server_close()
        if dashboard is not None and dashboard.replayer.is_alive():
            dashboard.replayer.join(timeout=10)
        shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    main()
