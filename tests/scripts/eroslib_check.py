#!/usr/bin/python3
"""scripts/eroslib.py against a real eros: the server's results equal `eros eval`'s bit for
bit (through a pipe and over several TCP connections; with per-request episode settings
when this eros has them), long genome lists are split into
several requests and put back in order, a refused request raises RequestError (or takes
its place with errors="return") and the server goes on, a server that dies raises
ServerError, an eval that fails raises EvalError with its stderr, and the JSON-lines
reader leaves out a growing file's last partial line. Short episodes: a few seconds.

    /usr/bin/python3 tests/scripts/eroslib_check.py EROS

Prints "eroslib_check: ok", or exits non-zero naming what failed.
"""
import argparse
import os
import signal
import sys
import tempfile
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "scripts"))
import eroslib  # noqa: E402

SECONDS = 0.5
GENOMES = [[1.546, 1.230, 1.901, 1.676, 2.158, 1.390, 1.120], [1.2, 2.4, 1.7, 1.1, 2.0, 1.5, 1.9],
           eroslib.six_decimals([1.23456789, 2.1111111, 1.5, 1.75, 2.4999999, 1.0000004, 1.3333333])]


def check(condition, message):
    if not condition:
        sys.exit(f"eroslib_check: {message}")


def without_timing(result):
    return {k: v for k, v in result.items() if k not in ("wall_ms", "cpg")}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("eros", help="the eros binary")
    eros = parser.parse_args().eros

    evals = [without_timing(eroslib.run_eval(eros, g, seconds=SECONDS)) for g in GENOMES]
    check(all("cpg" in eroslib.run_eval(eros, g, seconds=SECONDS) for g in GENOMES[:1]), "eval has no cpg")

    # One pipe; the batch split in pieces of 2 (MAX_BATCH) comes back whole and in order.
    saved, eroslib.MAX_BATCH = eroslib.MAX_BATCH, 2
    try:
        with eroslib.Server(eros, threads=2) as server:
            served = server.evaluate(GENOMES * 2, {"seconds": SECONDS})
            check([without_timing(r) for r in served] == evals * 2, "served results differ from eros eval")
            check(not any(k in served[0] for k in eroslib.PROTOCOL_FIELDS), "protocol fields left in a result")
            try:
                server.evaluate(GENOMES, {"no_such_setting": 1})
                check(False, "a refused request did not raise")
            except eroslib.RequestError as e:
                check(e.code == "unknown_field" and "no_such_setting" in e.message, f"wrong error: {e}")
            mixed = server.evaluate_many([(GENOMES[:1], {"seconds": SECONDS}), (GENOMES, {"seconds": -1}),
                                          (GENOMES[1:], {"seconds": SECONDS})], errors="return")
            check(isinstance(mixed[1], eroslib.RequestError) and mixed[1].code == "out_of_range",
                  f"errors='return' gave {mixed[1]!r}")
            check([without_timing(r) for r in mixed[0] + mixed[2]] == evals, "results around a refused request")
            check(server.status()["evaluations_done"] == 9, "status")
        check(server.returncode == 0, f"server exit {server.returncode}")
    finally:
        eroslib.MAX_BATCH = saved

    # Several TCP connections: one episode per batch, each with its own settings.
    episodes = [(g, {"seconds": SECONDS, "seed": s}) for s in range(2) for g in GENOMES]
    with eroslib.Server(eros, threads=2, connections=4) as server:
        answers = server.evaluate_episodes(episodes)
        check(server.transport == "tcp", "connections > 1 is not TCP")
    for (genome, settings), answer in zip(episodes, answers):
        check(answer["genome"] == genome, "episodes out of order")
    check([without_timing(a) for a in answers[:3]] == evals, "TCP results differ from eros eval")

    # Per-request episode settings (settings.episode, as `eros eval --settings`), when this eros has them.
    episode = {"seconds": SECONDS, "disturbance": {"seed": 3, "push_force_n": 4.0, "push_start_s": 0.1,
                                                   "tilt_noise_rad": 0.005},
               "sls": {"enabled": True, "eta_w": 0.1}, "world": {"time_step_s": 0.001, "ground_friction": 0.9}}
    with eroslib.Server(eros, threads=2, connections=2) as server:
        try:
            answers = server.evaluate_episodes([(g, {"episode": episode}) for g in GENOMES] +
                                               [(GENOMES[0], {"episode": {"seconds": SECONDS}})])
        except eroslib.RequestError as e:
            check(e.code == "unknown_field" and "'settings.episode'" in e.message, f"settings.episode: {e}")
            answers = None
            print("eroslib_check: this eros has no settings.episode; not checked")
        if answers:
            expected = [without_timing(eroslib.run_eval(eros, g, settings=episode)) for g in GENOMES]
            check([without_timing(a) for a in answers[:3]] == expected, "settings.episode differs from eval --settings")
            check(without_timing(answers[3]) == evals[0], "settings.episode {seconds} differs from eval --seconds")
            try:
                server.evaluate(GENOMES[:1], {"episode": {"world": {"no_such_field": 1}}})
                check(False, "a bad settings.episode did not raise")
            except eroslib.RequestError as e:
                check(e.code == "bad_settings" and "no_such_field" in e.message, f"bad settings.episode: {e}")

    # A server that dies mid-batch.
    server = eroslib.Server(eros, threads=1)
    threading.Timer(0.3, lambda: os.kill(server.process.pid, signal.SIGKILL)).start()
    try:
        server.evaluate(GENOMES * 20, {"seconds": 9})
        check(False, "a killed server did not raise")
    except eroslib.ServerError as e:
        check("exit -9" in str(e), f"unclear error for a killed server: {e}")
    finally:
        server.kill()

    # eros eval failures carry the command and stderr.
    try:
        eroslib.run_eval(eros, [3.0] * 7, seconds=SECONDS)
        check(False, "a bad genome did not raise")
    except eroslib.EvalError as e:
        check(e.returncode != 0 and "S1" in e.stderr and e.command[:2] == [eros, "eval"], f"EvalError: {e}")

    # JSON lines: a growing file's last partial line is left out; in a finished one it is an error.
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        f.write('{"a": 1}\n\n{"b": 2}\n{"c": ')
    try:
        check(eroslib.read_json_lines(f.name, growing=True) == [{"a": 1}, {"b": 2}], "growing read")
        try:
            eroslib.read_json_lines(f.name)
            check(False, "a partial line in a finished file did not raise")
        except ValueError as e:
            check(":4 " in str(e), f"the error does not name the line: {e}")
    finally:
        os.remove(f.name)
    print("eroslib_check: ok")


if __name__ == "__main__":
    main()
