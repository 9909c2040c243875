"""The state the dashboard's page polls: every followed file's runs with their replays, as one
JSON document with a version that changes when anything does."""
import json
import math
import threading
import time

from eros.viewer.dashboard.follower import EventsFile
from eros.viewer.dashboard.replayer import Replayer


def _finite(value):
    """VALUE with every NaN and infinity replaced by None."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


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
