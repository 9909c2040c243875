#!/usr/bin/python3
"""The eros package's client (eros.client) against a real eros: the server's results equal
`eros eval`'s bit for bit (through a pipe and over several TCP connections; with per-request
episode settings when this eros has them), long genome lists are split into several requests
and put back in order, a refused request raises RequestError (or takes its place with
errors="return") and the server goes on, a server that dies raises ServerError, an eval that
fails raises EvalError with its stderr, and the JSON-lines reader leaves out a growing file's
last partial line. Also: eros.paper's best genome is the genome `eros eval` walks when given
none, $EROS is the default binary, and scripts/client.py still offers the same client.
Short episodes: a few seconds.

    /usr/bin/python3 tests/scripts/client_check.py EROS

Prints "client_check: ok", or exits non-zero naming what failed.
"""
import argparse
import os
import signal
import sys
import tempfile
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "scripts"))
from eros.client import server as server_module  # noqa: E402  its MAX_BATCH
import eroslib  # noqa: E402  the former module, kept for programs written against it
from eros import client  # noqa: E402
from eros.io import read_json_lines  # noqa: E402
from eros.paper import PAPER_BEST_GENOME  # noqa: E402

SECONDS = 0.5
GENOMES = [PAPER_BEST_GENOME, [1.2, 2.4, 1.7, 1.1, 2.0, 1.5, 1.9],
           client.six_decimals([1.23456789, 2.1111111, 1.5, 1.75, 2.4999999, 1.0000004, 1.3333333])]


def check(condition, message):
    if not condition:
        sys.exit(f"client_check: {message}")


def without_timing(result):
    return {k: v for k, v in result.items() if k not in ("wall_ms", "cpg")}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("eros", help="the eros binary")
    eros = parser.parse_args().eros

    # The paper's best individual, read from one place, is what `eros eval` walks by default.
    default = client.run_eval(eros, seconds=0.01)["genome"]
    check(default == PAPER_BEST_GENOME, f"eros eval's default genome {default} is not eros.paper's {PAPER_BEST_GENOME}")
    saved_env = os.environ.get("EROS")
    os.environ["EROS"] = eros
    try:
        check(client.default_eros() == eros, "default_eros() does not take $EROS first")
    finally:
        os.environ.pop("EROS") if saved_env is None else os.environ.update(EROS=saved_env)
    former = ["Server", "ServerError", "RequestError", "EvalError", "run_eval", "eval_command", "six_decimals",
              "default_eros", "add_eros_argument", "require_eros", "MAX_BATCH", "PROTOCOL_FIELDS"]
    check(all(getattr(eroslib, name) is getattr(client, name) for name in former),
          "scripts/eroslib.py does not re-export eros.client")

    evals = [without_timing(client.run_eval(eros, g, seconds=SECONDS)) for g in GENOMES]
    check(all("cpg" in client.run_eval(eros, g, seconds=SECONDS) for g in GENOMES[:1]), "eval has no cpg")

    # disagreements(): what an optimiser checks its scores with.
    scored = [(g, e["fitness"]["total"]) for g, e in zip(GENOMES, evals)]
    check(client.disagreements(eros, scored + scored[:1], seconds=SECONDS) == ([], 3), "disagreements with itself")
    differing, walked = client.disagreements(eros, scored[:1], seconds=2 * SECONDS)
    check(walked == 1 and len(differing) == 1 and differing[0][1] == scored[0][1], "a longer episode agreed")

    # One pipe; the batch split in pieces of 2 (MAX_BATCH) comes back whole and in order.
    saved, server_module.MAX_BATCH = server_module.MAX_BATCH, 2
    try:
        with client.Server(eros, threads=2) as server:
            served = server.evaluate(GENOMES * 2, {"seconds": SECONDS})
            check([without_timing(r) for r in served] == evals * 2, "served results differ from eros eval")
            check(server.fitnesses(GENOMES, {"seconds": SECONDS}) == [e["fitness"]["total"] for e in evals],
                  "fitnesses() are not the results' totals")
            check(not any(k in served[0] for k in client.PROTOCOL_FIELDS), "protocol fields left in a result")
            try:
                server.evaluate(GENOMES, {"no_such_setting": 1})
                check(False, "a refused request did not raise")
            except client.RequestError as e:
                check(e.code == "unknown_field" and "no_such_setting" in e.message, f"wrong error: {e}")
            mixed = server.evaluate_many([(GENOMES[:1], {"seconds": SECONDS}), (GENOMES, {"seconds": -1}),
                                          (GENOMES[1:], {"seconds": SECONDS})], errors="return")
            check(isinstance(mixed[1], client.RequestError) and mixed[1].code == "out_of_range",
                  f"errors='return' gave {mixed[1]!r}")
            check([without_timing(r) for r in mixed[0] + mixed[2]] == evals, "results around a refused request")
            check(server.status()["evaluations_done"] == 12, "status")
        check(server.returncode == 0, f"server exit {server.returncode}")
    finally:
        server_module.MAX_BATCH = saved

    # Several TCP connections: one episode per batch, each with its own settings.
    episodes = [(g, {"seconds": SECONDS, "seed": s}) for s in range(2) for g in GENOMES]
    with client.Server(eros, threads=2, connections=4) as server:
        answers = server.evaluate_episodes(episodes)
        check(server.transport == "tcp", "connections > 1 is not TCP")
    for (genome, settings), answer in zip(episodes, answers):
        check(answer["genome"] == genome, "episodes out of order")
    check([without_timing(a) for a in answers[:3]] == evals, "TCP results differ from eros eval")

    # Per-request episode settings (settings.episode, as `eros eval --settings`), when this eros has them.
    episode = {"seconds": SECONDS, "disturbance": {"seed": 3, "push_force_n": 4.0, "push_start_s": 0.1,
                                                   "tilt_noise_rad": 0.005},
               "sls": {"enabled": True, "eta_w": 0.1}, "world": {"time_step_s": 0.001, "ground_friction": 0.9}}
    with client.Server(eros, threads=2, connections=2) as server:
        try:
            answers = server.evaluate_episodes([(g, {"episode": episode}) for g in GENOMES] +
                                               [(GENOMES[0], {"episode": {"seconds": SECONDS}})])
        except client.RequestError as e:
            check(e.code == "unknown_field" and "'settings.episode'" in e.message, f"settings.episode: {e}")
            answers = None
            print("client_check: this eros has no settings.episode; not checked")
        if answers:
            expected = [without_timing(client.run_eval(eros, g, settings=episode)) for g in GENOMES]
            check([without_timing(a) for a in answers[:3]] == expected, "settings.episode differs from eval --settings")
            check(without_timing(answers[3]) == evals[0], "settings.episode {seconds} differs from eval --seconds")
            try:
                server.evaluate(GENOMES[:1], {"episode": {"world": {"no_such_field": 1}}})
                check(False, "a bad settings.episode did not raise")
            except client.RequestError as e:
                check(e.code == "bad_settings" and "no_such_field" in e.message, f"bad settings.episode: {e}")

    # A server that dies mid-batch.
    server = client.Server(eros, threads=1)
    threading.Timer(0.3, lambda: os.kill(server.process.pid, signal.SIGKILL)).start()
    try:
        server.evaluate(GENOMES * 20, {"seconds": 9})
        check(False, "a killed server did not raise")
    except client.ServerError as e:
        check("exit -9" in str(e), f"unclear error for a killed server: {e}")
    finally:
        server.kill()

    # eros eval failures carry the command and stderr.
    try:
        client.run_eval(eros, [3.0] * 7, seconds=SECONDS)
        check(False, "a bad genome did not raise")
    except client.EvalError as e:
        check(e.returncode != 0 and "S1" in e.stderr and e.command[:2] == [eros, "eval"], f"EvalError: {e}")

    # JSON lines: a growing file's last partial line is left out; in a finished one it is an error.
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        f.write('{"a": 1}\n\n{"b": 2}\n{"c": ')
    try:
        check(read_json_lines(f.name, growing=True) == [{"a": 1}, {"b": 2}], "growing read")
        try:
            read_json_lines(f.name)
            check(False, "a partial line in a finished file did not raise")
        except ValueError as e:
            check(":4 " in str(e), f"the error does not name the line: {e}")
    finally:
        os.remove(f.name)
    print("client_check: ok")


if __name__ == "__main__":
    main()
