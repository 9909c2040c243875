#!/usr/bin/python3
"""An external optimiser driving `eros serve`: random search over S1..S7, in batches.

It shows how to plug your own optimiser into eros: start the server, send `evaluate`
requests (JSON lines), read one `result` per genome and a `batch_done` per batch, and
finish with `shutdown`. Standard library only.

    /usr/bin/python3 scripts/examples/random_search_client.py [--transport pipe|tcp]
        [--eros build/eros] [--iterations 5] [--batch 8] [--seconds 9] [--seed 1]

Prints one JSON line per batch (best so far) and a final one with the best genome.
"""
import argparse
import json
import os
import random
import socket
import subprocess
import sys

GENE_MIN, GENE_MAX = 1.0, 2.5  # the server's default [h_min, h_max]


class Pipe:
    """`eros serve` as a child process, requests on its stdin, responses on its stdout."""

    def __init__(self, eros, threads):
        self.process = subprocess.Popen([eros, "serve", "--threads", str(threads)], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, text=True, bufsize=1)

    def send(self, request):
        self.process.stdin.write(json.dumps(request) + "\n")
        self.process.stdin.flush()

    def receive(self):
        line = self.process.stdout.readline()
        if not line:
            sys.exit("random_search_client: the server closed its output")
        return json.loads(line)

    def close(self):
        self.process.stdin.close()
        return self.process.wait(timeout=60)


class Tcp:
    """`eros serve --listen 0`: the server picks a free port and prints it first."""

    def __init__(self, eros, threads):
        self.process = subprocess.Popen([eros, "serve", "--listen", "0", "--threads", str(threads)],
                                        stdout=subprocess.PIPE, text=True)
        hello = json.loads(self.process.stdout.readline())
        if hello.get("type") != "listening":
            sys.exit(f"random_search_client: unexpected first line {hello}")
        self.socket = socket.create_connection((hello["host"], hello["port"]))
        self.stream = self.socket.makefile("r", encoding="utf-8")

    def send(self, request):
        self.socket.sendall((json.dumps(request) + "\n").encode())

    def receive(self):
        line = self.stream.readline()
        if not line:
            sys.exit("random_search_client: the server closed the connection")
        return json.loads(line)

    def close(self):
        self.stream.close()
        self.socket.close()
        return self.process.wait(timeout=60)


def evaluate(server, request_id, genomes, seconds):
    """Sends one batch; returns the results in genome order."""
    server.send({"type": "evaluate", "id": request_id, "genomes": genomes, "settings": {"seconds": seconds}})
    results = [None] * len(genomes)
    while True:
        response = server.receive()
        if response["type"] == "error":
            sys.exit(f"random_search_client: the server refused request {response['id']}: {response['message']}")
        if response["id"] != request_id:
            continue
        if response["type"] == "result":
            results[response["index"]] = response
        elif response["type"] == "batch_done":
            return results


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--transport", choices=["pipe", "tcp"], default="pipe")
    parser.add_argument("--eros", default=os.path.join(here, "..", "..", "build", "eros"))
    parser.add_argument("--iterations", type=int, default=5)
    parser.add_argument("--batch", type=int, default=8)
    parser.add_argument("--seconds", type=float, default=9.0)
    parser.add_argument("--threads", type=int, default=0, help="server worker threads (0: all)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if not os.access(args.eros, os.X_OK):
        sys.exit(f"{args.eros}: no eros binary (build it first)")

    rng = random.Random(args.seed)
    server = (Pipe if args.transport == "pipe" else Tcp)(args.eros, args.threads)
    best = None
    for iteration in range(args.iterations):
        genomes = [[round(rng.uniform(GENE_MIN, GENE_MAX), 4) for _ in range(7)] for _ in range(args.batch)]
        for result in evaluate(server, f"batch-{iteration}", genomes, args.seconds):
            if best is None or result["fitness"]["total"] < best["fitness"]["total"]:
                best = result
        print(json.dumps({"iteration": iteration, "best_fitness": best["fitness"]["total"],
                          "best_distance_m": best["distance_m"]}), flush=True)
    server.send({"type": "status", "id": "status"})
    status = server.receive()
    server.send({"type": "shutdown", "id": "bye"})
    while server.receive()["type"] != "shutdown":
        pass
    code = server.close()
    print(json.dumps({"transport": args.transport, "best_genome": best["genome"],
                      "best_fitness": best["fitness"]["total"], "distance_m": best["distance_m"], "fell": best["fell"],
                      "evaluations": status["evaluations_done"], "server_exit": code}))
    return 0 if code == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
