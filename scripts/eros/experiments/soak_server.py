"""Soak of `eros serve --listen`: CLIENTS TCP clients send a mix of good and bad requests for
MINUTES; every answer is checked (a good genome's result against `eros eval` of it, bit for
bit; a bad request's error code), and the server's resident memory, open descriptors and
threads are sampled every --sample-s seconds.

    scripts/soak_server.py [--eros build/eros] [--minutes 60] [--clients 16] [--threads 1]
        [--seconds 0.5] [--sample-s 10] [--seed 1] [--log FILE] [--json FILE]
        [--memory-bar-pct 5] [--require]

The mix, per client (its own seeded stream): good batches of 1-4 genomes, status, lines
that are not JSON, unknown fields, wrong gene counts, genes out of range, bad episode
settings, random bytes, a line over --max-line-bytes, a client that disconnects mid-batch
or mid-line and connects again. Prints a JSON summary; --require exits 1 unless every answer
was right, the server exited 0, the memory's late median is within --memory-bar-pct of its
warm median and descriptors and threads are back at their idle counts once the clients have
gone."""
import argparse
import json
import random
import socket
import subprocess
import sys
import threading
import time

from eros.client import add_eros_argument, require_eros, run_eval
from eros.experiments.soak import add_soak_arguments, drift, report, Sampler
from eros.paper import PAPER_BEST_GENOME

MAX_LINE_BYTES = 65536
BAD = {  # request (its id filled in) -> the error code it must get
    "not_json": (b'{"type": "evaluate", "id": ID, "genomes": [[1.5, 1.5', "invalid_json"),
    "unknown_field": (b'{"type": "status", "id": ID, "colour": "red"}', "unknown_field"),
    "short_genome": (b'{"type": "evaluate", "id": ID, "genomes": [[1.5, 1.5, 1.5]]}', "bad_genome"),
    "out_of_range": (b'{"type": "evaluate", "id": ID, "genomes": [[1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 9]]}', "out_of_range"),
    "bad_settings": (b'{"type": "evaluate", "id": ID, "genomes": [[1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5]], '
                     b'"settings": {"episode": {"walking": {"no_such_gain": 1}}}}', "bad_settings"),
    "unknown_type": (b'{"type": "dance", "id": ID}', "unknown_type"),
}
ACTIONS = [("good", 40), ("status", 10), ("bad", 30), ("bytes", 6), ("too_long", 3), ("drop_batch", 6),
           ("drop_line", 5)]


def reference_genomes(seed, count=8):
    """The paper's best and COUNT-1 genomes drawn in [1, 2.5]."""
    rng = random.Random(seed)
    return [list(PAPER_BEST_GENOME)] + [[round(rng.uniform(1.0, 2.5), 6) for _ in range(7)] for _ in range(count - 1)]


def answer_of(result):
    return result["fitness"]["total"], result["distance_m"], result["fell"]


class Client:
    """One soak client: its connection, its seeded mix, its counts and what went wrong."""

    def __init__(self, number, port, references, seconds, deadline, seed):
        self.number, self.port, self.references, self.seconds, self.deadline = number, port, references, seconds, deadline
        self.rng = random.Random(seed * 1000 + number)
        self.counts, self.wrong, self.next_id, self.sock, self.lines = {}, [], 0, None, None

    def connect(self):
        for _ in range(200):
            self.sock = socket.create_connection(("127.0.0.1", self.port), timeout=120)
            self.lines = self.sock.makefile("rb")
            first = self.peek_refusal()
            if first is None:
                return
            self.close()
            self.count("refused_busy")
            time.sleep(0.05)  # a slot freed by a dropped connection is released a moment later
        raise RuntimeError("never got a slot")

    def peek_refusal(self):
        """A too_many_clients refusal arrives unasked; a status request tells the two apart."""
        reply = self.request(b'{"type": "status", "id": "hello"}')
        if reply.get("type") == "error" and reply.get("code") == "too_many_clients":
            return reply
        return None

    def close(self):
        """The connection closed for good: the socket and its reader (which holds it open too)."""
        for part in (self.lines, self.sock):
            try:
                part.close()
            except OSError:
                pass

    def count(self, what):
        self.counts[what] = self.counts.get(what, 0) + 1

    def send(self, line):
        self.sock.sendall(line + b"\n")

    def read(self):
        line = self.lines.readline()
        if not line:
            raise ConnectionError("the server closed the connection")
        return json.loads(line)

    def request(self, line):
        self.send(line)
        return self.read()

    def new_id(self):
        self.next_id += 1
        return self.next_id

    def check(self, ok, what, detail):
        if not ok:
            self.wrong.append(f"client {self.number}: {what}: {detail}")
        self.count(what)

    def good(self):
        chosen = [self.rng.randrange(len(self.references)) for _ in range(self.rng.randint(1, 4))]
        rid = self.new_id()
        self.send(json.dumps({"type": "evaluate", "id": rid, "genomes": [self.references[i][0] for i in chosen],
                              "settings": {"seconds": self.seconds}}).encode())
        seen = set()
        while True:
            reply = self.read()
            if reply.get("type") == "result" and reply.get("id") == rid:
                index = reply["index"]
                self.check(answer_of(reply) == self.references[chosen[index]][1], "good",
                           f"genome {chosen[index]}: {answer_of(reply)} != {self.references[chosen[index]][1]}")
                seen.add(index)
            else:
                done = reply.get("type") == "batch_done" and reply.get("id") == rid
                self.check(done and reply["completed"] == len(chosen) and seen == set(range(len(chosen))),
                           "batch_done", reply)
                return

    def expect_error(self, what, line, code):
        reply = self.request(line)
        self.check(reply.get("type") == "error" and reply.get("code") == code, what, f"{reply} (wanted {code})")

    def step(self):
        action = self.rng.choices([a for a, _ in ACTIONS], [w for _, w in ACTIONS])[0]
        if action == "good":
            self.good()
        elif action == "status":
            rid = self.new_id()
            reply = self.request(json.dumps({"type": "status", "id": rid}).encode())
            self.check(reply.get("type") == "status" and reply.get("id") == rid, "status", reply)
        elif action == "bad":
            name = self.rng.choice(sorted(BAD))
            line, code = BAD[name]
            self.expect_error(name, line.replace(b"ID", str(self.new_id()).encode()), code)
        elif action == "bytes":  # random bytes, invalid UTF-8 and NULs included, never a newline
            junk = bytes(self.rng.choice([b for b in range(256) if b not in (10, 13)]) for _ in range(self.rng.randint(1, 300)))
            reply = self.request(b"\x80" + junk)  # never valid JSON
            self.check(reply.get("type") == "error" and reply.get("code") == "invalid_json", "bytes", reply)
        elif action == "too_long":
            self.expect_error("too_long", b'{"x": "' + b"a" * (MAX_LINE_BYTES + 1000) + b'"}', "line_too_long")
        elif action == "drop_batch":  # asks for work and goes away: the server must cancel and carry on
            self.send(json.dumps({"type": "evaluate", "id": self.new_id(), "genomes": [g for g, _ in self.references[:4]],
                                  "settings": {"seconds": self.seconds}}).encode())
            self.count("drop_batch")
            self.close()
            self.connect()
        elif action == "drop_line":
            self.sock.sendall(b'{"type": "evaluate", "id": 1, "genomes": [[1.5, 1.')
            self.count("drop_line")
            self.close()
            self.connect()

    def run(self):
        try:
            self.connect()
            while time.monotonic() < self.deadline:
                self.step()
        except Exception as e:  # noqa: BLE001  (any failure is a finding, reported, never hidden)
            self.wrong.append(f"client {self.number}: {type(e).__name__}: {e}")
        finally:
            if self.sock is not None:
                self.close()


def shut_down(server, port):
    """A shutdown request (again while the server answers anything else); the server's exit code."""
    for _ in range(50):
        with socket.create_connection(("127.0.0.1", port), timeout=60) as s:
            s.sendall(b'{"type": "shutdown", "id": "end"}\n')
            reply = s.makefile("rb").readline()
        if reply and json.loads(reply).get("type") == "shutdown":
            return server.wait(timeout=120)
        print(f"soak_server: the shutdown request got {reply!r}; again", file=sys.stderr)
        time.sleep(0.5)
    server.kill()
    return server.wait()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(ap)
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--clients", type=int, default=16)
    ap.add_argument("--threads", type=int, default=1, help="the server's worker threads")
    ap.add_argument("--seconds", type=float, default=0.5, help="episode length of the good batches")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--log", help="the samples as JSON lines")
    add_soak_arguments(ap)
    args = ap.parse_args(argv)
    require_eros(args.eros, "soak_server")
    if args.minutes <= 0 or not 1 <= args.clients <= 16 or args.threads < 1 or args.sample_s <= 0:
        sys.exit("soak_server: --minutes and --sample-s must be above 0, --clients in [1, 16], --threads at least 1")
    try:
        log = open(args.log, "w") if args.log else None
    except OSError as e:
        sys.exit(f"soak_server: cannot write --log {args.log}: {e.strerror}")
    references = [(g, answer_of(run_eval(args.eros, g, seconds=args.seconds))) for g in reference_genomes(args.seed)]
    server = subprocess.Popen([args.eros, "serve", "--listen", "0", "--threads", str(args.threads), "--max-clients",
                               str(args.clients), "--max-line-bytes", str(MAX_LINE_BYTES)], stdout=subprocess.PIPE)
    port = json.loads(server.stdout.readline())["port"]
    with Sampler(server.pid, args.sample_s, log) as sampler:
        idle = sampler.take("idle")
        deadline = time.monotonic() + 60 * args.minutes
        clients = [Client(n, port, references, args.seconds, deadline, args.seed) for n in range(args.clients)]
        threads = [threading.Thread(target=c.run) for c in clients]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        time.sleep(3)  # the server notices the closed connections
        after = sampler.take("after")
    if log is not None:  # the sampler has stopped: every sample is written
        log.close()
    exit_code = shut_down(server, port)
    counts = {}
    for c in clients:
        for k, v in c.counts.items():
            counts[k] = counts.get(k, 0) + v
    wrong = [w for c in clients for w in c.wrong]
    summary = {"minutes": args.minutes, "clients": args.clients, "threads": args.threads, "episode_s": args.seconds,
               "requests": counts, "wrong": len(wrong), "wrong_first": wrong[:10], "server_exit": exit_code,
               "idle": idle, "after_clients": after, "rss_kb": drift(sampler.samples, "rss_kb"),
               "fds": drift(sampler.samples, "fds"), "threads_during": drift(sampler.samples, "threads")}
    ok = (not wrong and exit_code == 0
          and after["fds"] == idle["fds"] and after["threads"] == idle["threads"])
    return report(summary, args, ok)


if __name__ == "__main__":
    sys.exit(main())
