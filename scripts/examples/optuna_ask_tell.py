#!/usr/bin/python3
"""eros inside Optuna: an Optuna study (Debian's python3-optuna, its TPE sampler) over
S1..S7 through the ask-and-tell interface, a batch of trials per `eros serve` request.

Each round asks the study for --batch trials (study.ask(), each suggesting S1..S7 in the
server's default [1.0, 2.5]), sends their genomes to the server in one `evaluate` request
(the server runs them on its thread pool), and tells the study each trial's fitness
(study.tell). Lower is better: the study minimises.

Then it checks what it got: every trial's genome is walked again by `eros eval` with the
same settings (--seconds), and its fitness must equal the value the study was told to the
last bit; exit 1 if any differs.

    /usr/bin/python3 scripts/examples/optuna_ask_tell.py [--eros build/eros] [--rounds 3]
        [--batch 6] [--seconds 1] [--threads N] [--seed 1]

Prints one JSON line: the best trial's genome and fitness, the trials, the requests, how
many were checked against `eros eval`. docs/optuna.md. Exit 77 without Optuna.
"""
import argparse
import json
import os
import sys

# The checkout's scripts/ holds the eros package; installed with pip, it is found without this.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
from eros.client import add_eros_argument, disagreements, require_eros, Server, ServerError  # noqa: E402

GENE_NAMES, GENE_MIN, GENE_MAX = [f"S{i}" for i in range(1, 8)], 1.0, 2.5  # the server's default genes
SKIP = 77


def genome_of(trial):
    """The trial's suggestion of S1..S7 (the study remembers them as its parameters)."""
    return [trial.suggest_float(name, GENE_MIN, GENE_MAX) for name in GENE_NAMES]


def run_study(optuna, server, settings, rounds, batch, seed):
    """The study after ROUNDS rounds of BATCH trials, each round one request; and its request count."""
    study = optuna.create_study(direction="minimize", sampler=optuna.samplers.TPESampler(seed=seed))
    requests = 0
    for _ in range(rounds):
        trials = [study.ask() for _ in range(batch)]
        genomes = [genome_of(trial) for trial in trials]
        for trial, total in zip(trials, server.fitnesses(genomes, settings)):
            study.tell(trial, total)
        requests += 1
    return study, requests


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_eros_argument(parser)
    parser.add_argument("--rounds", type=int, default=3, help="ask/tell rounds, one request each (default 3)")
    parser.add_argument("--batch", type=int, default=6, help="trials per round (default 6)")
    parser.add_argument("--seconds", type=float, default=1.0, help="episode length (s, default 1)")
    parser.add_argument("--threads", type=int, default=0, help="server worker threads (0: all cores)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the TPE sampler (default 1)")
    a = parser.parse_args()
    try:
        import optuna
    except ImportError:
        print("optuna_ask_tell: skipped: needs Optuna (Debian: apt-get install python3-optuna)")
        return SKIP
    require_eros(a.eros, "optuna_ask_tell")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    try:
        with Server(a.eros, threads=a.threads) as server:
            study, requests = run_study(optuna, server, {"seconds": a.seconds}, a.rounds, a.batch, a.seed)
            evaluations = server.status()["evaluations_done"]
    except ServerError as e:
        sys.exit(f"optuna_ask_tell: {e}")
    told = [([trial.params[name] for name in GENE_NAMES], trial.value) for trial in study.trials]
    differing, checked = disagreements(a.eros, told, seconds=a.seconds)
    best = study.best_trial
    print(json.dumps({"best_genome": [best.params[name] for name in GENE_NAMES], "best_fitness": best.value,
                      "trials": len(study.trials), "requests": requests, "evaluations": evaluations,
                      "checked_against_eval": checked, "differing": len(differing)}))
    for genome, served, alone in differing:
        print(f"optuna_ask_tell: {genome}: eros serve gave {served!r}, eros eval {alone!r}", file=sys.stderr)
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
