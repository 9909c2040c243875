#!/usr/bin/python3
"""An external optimiser driving `eros serve`: random search over S1..S7, in batches.

It shows how to plug your own optimiser into eros through the eros package's client
(eros.client, docs/python.md): its Server starts `eros serve`, sends each batch as one
`evaluate` request (a JSON line), reads one `result` per genome and the `batch_done`, and
finishes with `shutdown` (the protocol, for a client in another language: docs/server.md).
Standard library only.

    /usr/bin/python3 scripts/examples/random_search_client.py [--transport pipe|tcp]
        [--eros build/eros] [--iterations 5] [--batch 8] [--seconds 9] [--seed 1]

Prints one JSON line per batch (best so far) and a final one with the best genome.
"""
import argparse
import json
import os
import random
import sys

# The checkout's scripts/ holds the eros package; installed with pip, it is found without this.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
from eros.client import add_eros_argument, require_eros, Server, ServerError  # noqa: E402

GENE_MIN, GENE_MAX = 1.0, 2.5  # the server's default [h_min, h_max]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--transport", choices=["pipe", "tcp"], default="pipe",
                        help="talk to the server on its stdin/stdout, or over TCP (--listen 0) (default pipe)")
    add_eros_argument(parser)
    parser.add_argument("--iterations", type=int, default=5, help="batches (default 5)")
    parser.add_argument("--batch", type=int, default=8, help="genomes per batch (default 8)")
    parser.add_argument("--seconds", type=float, default=9.0, help="episode length (s, default 9)")
    parser.add_argument("--threads", type=int, default=0, help="server worker threads (0: all)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random search (default 1)")
    args = parser.parse_args()
    require_eros(args.eros, "random_search_client")

    rng = random.Random(args.seed)
    best = None
    try:
        server = Server(args.eros, threads=args.threads, transport=args.transport)
        with server:
            for iteration in range(args.iterations):
                genomes = [[round(rng.uniform(GENE_MIN, GENE_MAX), 4) for _ in range(7)] for _ in range(args.batch)]
                # One evaluate request; the results come back in genome order.
                for result in server.evaluate(genomes, {"seconds": args.seconds}):
                    if best is None or result["fitness"]["total"] < best["fitness"]["total"]:
                        best = result
                print(json.dumps({"iteration": iteration, "best_fitness": best["fitness"]["total"],
                                  "best_distance_m": best["distance_m"]}), flush=True)
            status = server.status()
        code = server.returncode  # the with block shut the server down; a non-zero exit raised ServerError
    except ServerError as e:
        sys.exit(f"random_search_client: {e}")
    print(json.dumps({"transport": args.transport, "best_genome": best["genome"],
                      "best_fitness": best["fitness"]["total"], "distance_m": best["distance_m"], "fell": best["fell"],
                      "evaluations": status["evaluations_done"], "server_exit": code}))
    return 0 if code == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
