"""What the scripts share: finding the eros binary, `eros serve` as a batch evaluator,
one `eros eval` wrapper, reading JSON-lines files, and matplotlib for files.

Standard library only (matplotlib is imported by pyplot(), when a script draws). A script
in scripts/ imports it with

    sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
    import eroslib

so that it runs from any working directory.

    eros = eroslib.default_eros()              # $EROS, else <repo>/build/eros
    with eroslib.Server(eros, threads=2) as server:
        results = server.evaluate(genomes, {"seconds": 3})   # one result per genome, in order
    result = eroslib.run_eval(eros, genome, seconds=3)      # one `eros eval`: EvalError if it fails

The protocol is docs/server.md; result fields are docs/events.md.
"""
import itertools
import json
import os
import queue
import socket
import subprocess
import sys
import tempfile
import threading

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
BUILD_EROS = os.path.join(REPO, "build", "eros")
MAX_BATCH = 1024  # eros serve --max-batch default: longer genome lists are sent in several requests
PROTOCOL_FIELDS = ("type", "id", "schema", "index")  # what a server result has beyond eval's fields


# --- the binary --------------------------------------------------------------------------------

def default_eros():
    """The eros binary: the EROS environment variable when set, else <repo>/build/eros."""
    return os.environ.get("EROS") or BUILD_EROS


def add_eros_argument(parser):
    """The --eros option every script takes (default: default_eros())."""
    parser.add_argument("--eros", default=default_eros(), metavar="PATH",
                        help="the eros binary (default: $EROS, else <repo>/build/eros: %(default)s)")


def require_eros(path, prog=None):
    """Exits with a message when PATH is not an executable file."""
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        prefix = f"{prog}: " if prog else ""
        sys.exit(f"{prefix}{path}: no eros binary (build it first: scripts/run.sh or cmake --build build; "
                 "or give --eros PATH, or set EROS)")


def six_decimals(genome):
    """The genes as `--genome` text written with f"{g:.6f}" gives them to eros: send these
    to the server to evaluate exactly what such an `eros eval` evaluated."""
    return [float(f"{g:.6f}") for g in genome]


# --- eros eval ---------------------------------------------------------------------------------

class EvalError(RuntimeError):
    """`eros eval` exited non-zero: the command, its exit code and its stderr."""

    def __init__(self, command, returncode, stderr):
        self.command, self.returncode, self.stderr = list(command), returncode, stderr
        super().__init__(f"{' '.join(self.command)}: exit {returncode}: {stderr}")


def eval_command(eros, genome=None, *, seconds=None, settings=None, sls=None, trace=None, args=()):
    """The `eros eval` command line. Genes are written with repr (the exact doubles);
    round them first (six_decimals) for the old f"{g:.6f}" genomes."""
    command = [eros, "eval"]
    if seconds is not None:
        command += ["--seconds", str(seconds)]
    if genome is not None:
        command += ["--genome", ",".join(repr(float(g)) for g in genome)]
    if settings is not None:
        command += ["--settings", json.dumps(settings)]
    if sls is not None:
        command += ["--sls", "on" if sls else "off"]
    if trace is not None:
        command += ["--trace", trace]
    return command + list(args)


def run_eval(eros, genome=None, **options):
    """Runs one `eros eval` (options: see eval_command) and returns its JSON result; raises
    EvalError (command, exit code, stderr) when it fails."""
    command = eval_command(eros, genome, **options)
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise EvalError(command, done.returncode, done.stderr.strip())
    return json.loads(done.stdout)


# --- eros serve --------------------------------------------------------------------------------

class ServerError(RuntimeError):
    """`eros serve` failed: it exited, closed its output, or answered what was not asked."""


class RequestError(ServerError):
    """The server refused a request with an `error` response (code, message: docs/server.md)."""

    def __init__(self, code, message, request_id=None):
        self.code, self.message, self.request_id = code, message, request_id
        hint = ""
        if code == "unknown_field" and "'settings.episode'" in str(message):
            hint = " (this eros is older than per-request episode settings: rebuild it)"
        super().__init__(f"eros serve refused request {request_id}: {code}: {message}{hint}")


class _Pipe:
    def __init__(self, process):
        self.process = process

    def send(self, line):
        self.process.stdin.write(line)
        self.process.stdin.flush()

    def receive(self):
        return self.process.stdout.readline()

    def close(self):
        try:
            self.process.stdin.close()
        except OSError:
            pass


class _Socket:
    def __init__(self, host, port):
        self.socket = socket.create_connection((host, port))
        self.stream = self.socket.makefile("rb")

    def send(self, line):
        self.socket.sendall(line)

    def receive(self):
        return self.stream.readline()

    def close(self):
        self.stream.close()
        self.socket.close()


class _Connection:
    """One client stream: its batches run one after another in the server."""

    def __init__(self, transport):
        self.transport = transport
        self.abandoned = set()  # ids of requests whose answers nobody waits for any more

    def send(self, request):
        self.transport.send((json.dumps(request) + "\n").encode())

    def receive(self):
        """The next response that is not for an abandoned request; None at the end of the stream."""
        while True:
            line = self.transport.receive()
            if not line:
                return None
            if not line.strip():
                continue
            try:
                response = json.loads(line)
            except json.JSONDecodeError:
                raise ServerError(f"eros serve wrote a line that is not JSON: {line[:200]!r}") from None
            rid = response.get("id") if isinstance(response, dict) else None
            if rid in self.abandoned:
                if response.get("type") in ("batch_done", "error"):
                    self.abandoned.discard(rid)
                continue
            return response


class Server:
    """`eros serve` as a batch evaluator.

    Server(eros, threads=0, settings=None, sls=None, connections=1) starts the server on a
    pipe; threads is its worker pool (0: all cores), settings its `--settings` (the base of
    every request), sls its `--sls`. With connections > 1 it listens on TCP 127.0.0.1 and
    this client opens that many connections, so that many batches run at once (one
    client's batches run one after another): use it for many small batches, e.g. one
    episode each, with connections = 2 x threads.

    evaluate(genomes, settings) sends one batch (in MAX_BATCH pieces when longer) and
    returns the results in genome order; evaluate_many([(genomes, settings), ...]) sends
    many batches, spread over the connections, and returns one result list per request;
    evaluate_episodes([(genome, settings), ...]) returns one result per episode, batching
    equal settings together. settings is a request's `settings` object (docs/server.md:
    seconds, sls, seed, v_target, epsilon, and `episode`: overrides named as for `eros
    eval --settings`). A result is the `result` line without type, id, schema and index:
    the fields of `eros eval` (no cpg). An `error` response raises RequestError (or takes
    the request's place, errors="return"); a server that exits or closes its output raises
    ServerError. close() (or the end of a with block) shuts the server down and raises
    ServerError unless it exits 0; an exception in the with block kills it instead.
    """

    def __init__(self, eros=None, threads=0, settings=None, sls=None, connections=1, transport=None, args=(),
                 window=None):
        eros = eros or default_eros()
        self.transport = transport or ("tcp" if connections > 1 else "pipe")
        if self.transport not in ("pipe", "tcp") or (self.transport == "pipe" and connections != 1):
            raise ValueError("transport must be 'pipe' (one connection) or 'tcp'")
        self.command = [eros, "serve", "--threads", str(threads)]
        if settings is not None:
            self.command += ["--settings", json.dumps(settings)]
        if sls is not None:
            self.command += ["--sls", "on" if sls else "off"]
        if self.transport == "tcp" and connections > 16:
            self.command += ["--max-clients", str(connections)]
        self.command += list(args)
        # Batches sent ahead per connection: with one connection, the next waits queued in
        # the server; with several, one each, so the pool's queue takes them in turn.
        self.window = window or (2 if connections == 1 else 1)
        self.returncode = None
        self._ids = itertools.count()
        self._stderr = tempfile.TemporaryFile()
        self.connections = []
        try:
            if self.transport == "pipe":
                self.process = subprocess.Popen(self.command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                                stderr=self._stderr)
                self.connections.append(_Connection(_Pipe(self.process)))
            else:
                self.process = subprocess.Popen(self.command + ["--listen", "0"], stdin=subprocess.DEVNULL,
                                                stdout=subprocess.PIPE, stderr=self._stderr)
                first = self.process.stdout.readline()
                try:
                    hello = json.loads(first)
                except ValueError:
                    hello = None
                if not isinstance(hello, dict) or hello.get("type") != "listening":
                    raise ServerError(self._failure(f"no 'listening' line (got {first[:200]!r})", ended=not first))
                for _ in range(connections):
                    self.connections.append(_Connection(_Socket(hello["host"], hello["port"])))
        except OSError as e:
            self.kill()
            raise ServerError(f"{' '.join(self.command)}: cannot start: {e}") from e
        except BaseException:
            self.kill()
            raise

    # The server's side of a failure: exit code (when it has exited) and the end of its stderr.
    def _failure(self, what, ended=False):
        code = None
        if getattr(self, "process", None):
            try:  # a server whose output ended is exiting: wait a moment for its code
                code = self.process.wait(timeout=5) if ended else self.process.poll()
            except subprocess.TimeoutExpired:
                pass
        self._stderr.seek(0)
        err = self._stderr.read().decode(errors="replace").strip()[-2000:]
        return (f"{' '.join(self.command)}: {what}" + (f" (exit {code})" if code is not None else "")
                + (f"; stderr: {err}" if err else ""))

    def evaluate(self, genomes, settings=None):
        """One batch: the results of GENOMES under SETTINGS, in genome order."""
        return self.evaluate_many([(genomes, settings)])[0]

    def evaluate_episodes(self, episodes, errors="raise"):
        """[(genome, settings), ...] -> one result per episode, in order; episodes with equal
        settings go in one batch. errors="return": a refused episode's RequestError instead."""
        groups = {}  # the settings' canonical text -> (settings, episode indices)
        for i, (_, settings) in enumerate(episodes):
            groups.setdefault(json.dumps(settings, sort_keys=True), (settings, []))[1].append(i)
        groups = list(groups.values())
        answers = self.evaluate_many([([episodes[i][0] for i in indices], settings) for settings, indices in groups],
                                     errors)
        out = [None] * len(episodes)
        for (_, indices), answer in zip(groups, answers):
            for k, i in enumerate(indices):
                out[i] = answer if isinstance(answer, RequestError) else answer[k]
        return out

    def evaluate_many(self, requests, errors="raise"):
        """[(genomes, settings), ...] -> [[result, ...], ...]. errors="return" puts the
        RequestError of a refused request in its place instead of raising it."""
        requests = [(list(g), s) for g, s in requests]
        out = [[None] * len(g) for g, _ in requests]
        jobs = queue.Queue()
        for r, (genomes, settings) in enumerate(requests):
            if not genomes:
                raise ValueError(f"request {r} has no genomes")
            for offset in range(0, len(genomes), MAX_BATCH):
                jobs.put((r, offset, genomes[offset:offset + MAX_BATCH], settings))
        stop = threading.Event()
        failures = []

        def drive(connection):
            pending = {}  # request id -> (request index, offset, genome count)
            try:
                while True:
                    while len(pending) < self.window and not stop.is_set():
                        try:
                            r, offset, genomes, settings = jobs.get_nowait()
                        except queue.Empty:
                            break
                        if isinstance(out[r], RequestError):
                            continue  # another piece of this request was refused
                        rid = next(self._ids)
                        request = {"type": "evaluate", "id": rid, "genomes": genomes}
                        if settings:
                            request["settings"] = settings
                        pending[rid] = (r, offset, len(genomes))
                        connection.send(request)
                    if not pending:
                        return
                    response = connection.receive()
                    if response is None:
                        raise ServerError(self._failure("the server closed its output mid-batch", ended=True))
                    kind, rid = response.get("type"), response.get("id")
                    if kind == "error":
                        error = RequestError(response.get("code"), response.get("message"), rid)
                        if rid not in pending or errors != "return":
                            raise error
                        out[pending.pop(rid)[0]] = error
                    elif rid not in pending:
                        raise ServerError(self._failure(f"unexpected response {json.dumps(response)[:300]}"))
                    elif kind == "result":
                        r, offset, _ = pending[rid]
                        if not isinstance(out[r], RequestError):
                            out[r][offset + response["index"]] = {k: v for k, v in response.items()
                                                                  if k not in PROTOCOL_FIELDS}
                    elif kind == "batch_done":
                        r, offset, count = pending.pop(rid)
                        if response.get("completed") != count:
                            raise ServerError(self._failure(f"batch {rid}: {response.get('completed')} of {count} "
                                                            f"genomes evaluated ({response.get('cancelled')} cancelled)"))
                    else:
                        raise ServerError(self._failure(f"unexpected response {json.dumps(response)[:300]}"))
            except BaseException as e:  # handed to the caller (this may be a worker thread)
                connection.abandoned.update(pending)
                failures.append(e)
                stop.set()

        if self.returncode is not None:
            raise ServerError(f"{' '.join(self.command)}: the server is closed")
        try:
            if len(self.connections) == 1:
                drive(self.connections[0])
            else:
                threads = [threading.Thread(target=drive, args=(c,), daemon=True) for c in self.connections]
                for t in threads:
                    t.start()
                for t in threads:
                    t.join()
        except OSError as e:  # a broken pipe or socket: the server went away
            raise ServerError(self._failure(f"lost the server: {e}", ended=True)) from e
        if failures:
            first = failures[0]
            if isinstance(first, OSError):
                raise ServerError(self._failure(f"lost the server: {first}", ended=True)) from first
            raise first
        return out

    def status(self):
        """The server's `status` answer (threads, evaluations_done, ...)."""
        connection = self.connections[0]
        rid = f"status-{next(self._ids)}"
        try:
            connection.send({"type": "status", "id": rid})
            while True:
                response = connection.receive()
                if response is None:
                    raise ServerError(self._failure("the server closed its output", ended=True))
                if response.get("id") == rid:
                    if response.get("type") == "error":
                        raise RequestError(response.get("code"), response.get("message"), rid)
                    return response
        except OSError as e:
            raise ServerError(self._failure(f"lost the server: {e}", ended=True)) from e

    def close(self, timeout=60):
        """Shuts the server down (a `shutdown` request, then the end of its input) and
        returns its exit code; ServerError unless it is 0."""
        if self.returncode is not None:
            return self.returncode
        rid = f"shutdown-{next(self._ids)}"
        try:
            connection = self.connections[0]
            connection.send({"type": "shutdown", "id": rid})
            while True:
                response = connection.receive()
                if response is None or (response.get("id") == rid and response.get("type") in ("shutdown", "error")):
                    break
        except (OSError, ValueError):
            pass  # it is gone already: its exit code says how it went
        for connection in self.connections:
            connection.transport.close()
        try:
            self.returncode = self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            raise ServerError(self._failure(f"did not exit within {timeout} s of the shutdown; killed"))
        finally:
            if self.process.stdout:
                self.process.stdout.close()
        if self.returncode != 0:
            raise ServerError(self._failure("exited after the shutdown"))
        return self.returncode

    def kill(self):
        """Stops the server at once (no shutdown)."""
        process = getattr(self, "process", None)
        if process is not None and process.poll() is None:
            process.kill()
        if process is not None:
            self.returncode = process.wait()
        for connection in self.connections:
            try:
                connection.transport.close()
            except OSError:
                pass

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        if kind is None:
            self.close()
        else:
            self.kill()
        return False


# --- JSON lines --------------------------------------------------------------------------------

def read_json_lines(path, growing=False):
    """The JSON objects of a JSON-lines file, one per line; blank lines are skipped. A line
    that is not JSON raises ValueError (path:line), except, with growing=True, the last
    line: one the writer has not finished yet is left out."""
    with open(path, encoding="utf-8") as f:
        lines = f.readlines()
    out = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError as e:
            if growing and number == len(lines):
                break  # still being written
            raise ValueError(f"{path}:{number} is not a JSON line: {e}") from None
    return out


# --- matplotlib --------------------------------------------------------------------------------

def run_genes(run_event):
    """[(name, min, max)] of a run event: its `genes`, or S1..S7 in the episode's gene range
    (files from before the run event named them)."""
    if "genes" in run_event:
        return [(g["name"], g["min"], g["max"]) for g in run_event["genes"]]
    r = run_event["settings"]["episode"]["genes"]
    return [(f"S{i}", r["min"], r["max"]) for i in range(1, 8)]


def fitness_weights(run_event):
    """(ε1, ε2, ε3) of a run event's episode fitness (Eq. 10)."""
    f = run_event["settings"]["episode"]["fitness"]
    return float(f["epsilon_pitch"]), float(f["epsilon_roll"]), float(f["epsilon_velocity"])


def fig8_parts(weights, fitness):
    """Fig. 8's (stability, speed) parts of a fitness: ε1·σ̄_pitch + ε2·σ̄_roll and ε3·v̄′."""
    e1, e2, e3 = weights
    return (e1 * float(fitness["tilt_pitch"]) + e2 * float(fitness["tilt_roll"]),
            e3 * float(fitness["velocity_shortfall"]))


class TraceError(ValueError):
    """A file that is not a readable eros trace; the message names it and says why."""


def parse_trace(path):
    """An `eros eval --trace` file as (header, ticks, result): result is the closing
    trace_result line, None in a trace cut short (a full disk, a kill), whose half-written
    last line is left out. TraceError if it is not a trace."""
    try:
        lines = read_json_lines(path, growing=True)
    except UnicodeDecodeError:
        raise TraceError(f"{path}: not an eros trace (not text)") from None
    except OSError as e:
        raise TraceError(f"cannot read {path}: {e.strerror}") from None
    except ValueError as e:  # a line before the last that is not JSON: the message names it
        raise TraceError(str(e)) from None
    if not lines or not all(isinstance(line, dict) for line in lines) or lines[0].get("event") != "trace_header":
        raise TraceError(f"{path}: not an eros trace (no trace_header line)")
    result = lines[-1] if len(lines) > 1 and lines[-1].get("event") == "trace_result" else None
    ticks = lines[1:-1] if result is not None else lines[1:]
    if not ticks:
        raise TraceError(f"{path}: the trace has no ticks")
    return lines[0], ticks, result


def read_trace(path):
    """parse_trace for a script's main: exits with the message if it is not a trace."""
    try:
        return parse_trace(path)
    except TraceError as e:
        sys.exit(str(e))


def pyplot():
    """matplotlib.pyplot on the Agg backend (PNG files, no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
