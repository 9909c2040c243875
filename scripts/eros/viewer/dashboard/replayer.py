"""The dashboard's replays: each run's current best walked again with `eros eval --from ...
--trace` in a background thread, one at a time, and kept as the compact replay data the
page loads."""
import json
import os
import subprocess
import threading

from eros.viewer.errors import ViewerError
from eros.viewer.replay_data import load_trace, replay_data

REPLAY_FPS = 40            # frames per second of the replays the page loads
REPLAY_TIMEOUT_S = 600     # an `eros eval` that takes longer is stopped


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
            header, ticks, result = load_trace(trace)
            data = replay_data(header, ticks, result, fps=REPLAY_FPS,
                               title=f"run {run_id}: best of generation {generation}",
                               source=os.path.basename(path))
            data["token"], data["generation"] = token, generation
            with open(out, "w", encoding="utf-8") as f:
                json.dump(data, f, separators=(",", ":"), allow_nan=False)
            return True, "", out
        except OSError as e:
            _remove(out)
            return False, f"cannot replay with {self.eros}: {e.strerror or e}", None
        except (ViewerError, ValueError) as e:
            _remove(out)
            return False, f"the replay's trace: {e}", None
        finally:
            with self.lock:
                self.process = None
            _remove(trace)


def _remove(path):
    try:
        os.unlink(path)
    except OSError:
        pass
