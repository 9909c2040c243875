#!/usr/bin/python3
"""eros inside DEAP: a genetic algorithm of DEAP (Debian's python3-deap, eaSimple with
blend crossover, Gaussian mutation and tournaments) evolving S1..S7, whose toolbox.map
sends each generation's whole population to `eros serve` as one batch request.

DEAP calls toolbox.map(toolbox.evaluate, individuals) for the individuals it has to score;
registering a map of our own (ServerMap below) that evaluates them all in one request
instead of one by one is the whole integration: the server runs the batch on its thread
pool and answers one result per genome, in order.

Then it checks what it got: every genome scored during the run is walked again by
`eros eval` with the same settings (--seconds), and its fitness must equal the server's
to the last bit; exit 1 if any differs.

    /usr/bin/python3 scripts/examples/deap_ga.py [--eros build/eros] [--population 8]
        [--generations 3] [--seconds 1] [--threads N] [--seed 1]

Prints one JSON line: the best genome and fitness, the requests and evaluations the server
saw, how many were checked against `eros eval`. docs/deap.md. Exit 77 without DEAP.
"""
import argparse
import json
import os
import random
import sys

# The checkout's scripts/ holds the eros package; installed with pip, it is found without this.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
from eros.client import add_eros_argument, disagreements, require_eros, Server, ServerError  # noqa: E402

GENES, GENE_MIN, GENE_MAX = 7, 1.0, 2.5  # S1..S7 in the server's default [h_min, h_max]
SKIP = 77


class ServerMap:
    """toolbox.map for DEAP: the whole list of individuals in one `evaluate` request; the
    evaluate function DEAP passes is not called. Keeps every (genome, fitness) it saw."""

    def __init__(self, server, settings):
        self.server, self.settings = server, settings
        self.requests, self.scored = 0, []

    def __call__(self, evaluate, individuals):
        individuals = list(individuals)
        if not individuals:
            return []
        genomes = [list(map(float, ind)) for ind in individuals]
        totals = self.server.fitnesses(genomes, self.settings)
        self.requests += 1
        self.scored += zip(genomes, totals)
        return [(total,) for total in totals]


def clamped(low, high):
    """A DEAP decorator: the offspring's genes back inside [low, high] (the server refuses others)."""
    def decorator(operator):
        def wrapper(*args, **kwargs):
            offspring = operator(*args, **kwargs)
            for child in offspring:
                for i, gene in enumerate(child):
                    child[i] = min(high, max(low, gene))
            return offspring
        return wrapper
    return decorator


def toolbox_for(deap, rng):
    base, creator, tools = deap.base, deap.creator, deap.tools
    if not hasattr(creator, "ErosFitness"):
        creator.create("ErosFitness", base.Fitness, weights=(-1.0,))  # eros's fitness: lower is better
        creator.create("ErosIndividual", list, fitness=creator.ErosFitness)
    toolbox = base.Toolbox()
    toolbox.register("gene", rng.uniform, GENE_MIN, GENE_MAX)
    toolbox.register("individual", tools.initRepeat, creator.ErosIndividual, toolbox.gene, GENES)
    toolbox.register("population", tools.initRepeat, list, toolbox.individual)
    toolbox.register("evaluate", lambda individual: None)  # never called: ServerMap scores the batch
    toolbox.register("mate", tools.cxBlend, alpha=0.3)
    toolbox.register("mutate", tools.mutGaussian, mu=0.0, sigma=0.15, indpb=0.3)
    toolbox.register("select", tools.selTournament, tournsize=3)
    toolbox.decorate("mate", clamped(GENE_MIN, GENE_MAX))
    toolbox.decorate("mutate", clamped(GENE_MIN, GENE_MAX))
    return toolbox


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(parser)
    parser.add_argument("--population", type=int, default=8, help="individuals (default 8)")
    parser.add_argument("--generations", type=int, default=3, help="generations of eaSimple (default 3)")
    parser.add_argument("--seconds", type=float, default=1.0, help="episode length (s, default 1)")
    parser.add_argument("--threads", type=int, default=0, help="server worker threads (0: all cores)")
    parser.add_argument("--seed", type=int, default=1, help="seed of DEAP's random draws (default 1)")
    a = parser.parse_args()
    try:
        import deap.algorithms
        import deap.base
        import deap.creator
        import deap.tools
    except ImportError:
        print("deap_ga: skipped: needs DEAP (Debian: apt-get install python3-deap)")
        return SKIP
    require_eros(a.eros, "deap_ga")
    random.seed(a.seed)  # DEAP's operators draw from the random module
    toolbox = toolbox_for(deap, random)
    settings = {"seconds": a.seconds}
    try:
        with Server(a.eros, threads=a.threads) as server:
            batch_map = ServerMap(server, settings)
            toolbox.register("map", batch_map)
            best = deap.tools.HallOfFame(1)
            deap.algorithms.eaSimple(toolbox.population(n=a.population), toolbox, cxpb=0.6, mutpb=0.4,
                                     ngen=a.generations, halloffame=best, verbose=False)
            evaluations = server.status()["evaluations_done"]
    except ServerError as e:
        sys.exit(f"deap_ga: {e}")
    differing, checked = disagreements(a.eros, batch_map.scored, seconds=a.seconds)
    print(json.dumps({"best_genome": list(best[0]), "best_fitness": best[0].fitness.values[0],
                      "requests": batch_map.requests, "evaluations": evaluations, "checked_against_eval": checked,
                      "differing": len(differing)}))
    for genome, served, alone in differing:
        print(f"deap_ga: {genome}: eros serve gave {served!r}, eros eval {alone!r}", file=sys.stderr)
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
