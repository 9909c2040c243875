#!/usr/bin/python3
"""The Slurm examples (scripts/examples/slurm/) without a Slurm cluster: each script run as
Slurm would run it, with mpirun for srun and the variables Slurm sets.

- evolve.sbatch: USR1 to its shell (what `#SBATCH --signal=B:USR1@300` sends before the
  time limit) stops the evolution cleanly (exit 130); run again, as a requeued job is, it
  resumes, and the events equal an unbroken run's;
- sweep_array.sbatch: one point per SLURM_ARRAY_TASK_ID; after every task,
  `sweep.py --summary-only` summarises them all;
- submit_sweep.sh: with a stand-in `sbatch` on PATH, it submits an array of 0..count-1
  and a summary job that depends on it.

    /usr/bin/python3 tests/scripts/slurm_check.py build/eros

Exits 77 (CTest: skipped) without mpirun or the MPI module.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
SLURM = os.path.join(ROOT, "scripts", "examples", "slurm")
TIMING = ("wall_ms", "wall_s", "evaluations_per_s", "started_utc", "threads", "host_threads")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def fail(message):
    print(f"slurm_check: {message}", file=sys.stderr)
    sys.exit(1)


def events(path):
    out = []
    with open(path) as f:
        for line in f:
            e = json.loads(line)
            for field in TIMING:
                e.pop(field, None)
            out.append(e)
    return out


def lines(path):
    try:
        with open(path) as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def check_evolve(eros, work):
    config = os.path.join(work, "config.json")
    with open(config, "w") as f:
        json.dump({"seed": 6, "ga": {"population": 8, "generations": 150}, "episode": {"seconds": 2.0}}, f)
    reference = os.path.join(work, "unbroken.jsonl")
    subprocess.run([eros, "evolve", "--threads", "2", "--config", config, "--out", reference], check=True,
                   capture_output=True)
    out = os.path.join(work, "night", "evolution.jsonl")
    env = dict(ENV, EROS=eros, OUT=out, CONFIG=config, EROS_LAUNCH="mpirun -n 3 --oversubscribe")
    env.pop("SLURM_JOB_ID", None)  # not in Slurm: no requeue, the test runs it again instead
    job = subprocess.Popen([os.path.join(SLURM, "evolve.sbatch")], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 120
    while lines(out) < 40:
        if time.monotonic() > deadline or job.poll() is not None:
            job.kill()
            fail(f"evolve.sbatch: no 40 events (exit {job.poll()}): {job.stdout.read()}")
        time.sleep(0.02)
    job.send_signal(signal.SIGUSR1)
    log, _ = job.communicate(timeout=120)
    if job.returncode != 130 or "time limit near" not in log:
        fail(f"evolve.sbatch on USR1: exit {job.returncode}, expected 130: {log}")
    if events(out)[-1].get("status") != "interrupted":
        fail("evolve.sbatch on USR1: the events do not end with an interrupted done event")
    again = subprocess.run([os.path.join(SLURM, "evolve.sbatch")], cwd=ROOT, env=env, capture_output=True, text=True,
                           timeout=300)
    if again.returncode != 0 or "--resume" not in again.stdout:
        fail(f"evolve.sbatch run again: exit {again.returncode}: {again.stdout} {again.stderr}")
    if events(out) != events(reference):
        fail("evolve.sbatch: the requeued run's events differ from the unbroken run's")
    print("slurm_check: evolve.sbatch stopped on USR1 (exit 130) and, run again, resumed to the unbroken run")


def check_sweep(eros, work):
    spec = os.path.join(ROOT, "scripts", "examples", "sweep_small.json")
    out = os.path.join(work, "sweep")
    count = int(subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "sweep.py"), spec, "--count"],
                               capture_output=True, text=True, check=True).stdout)
    for task in range(count):
        env = dict(ENV, SPEC=spec, OUT=out, EROS=eros, SLURM_ARRAY_TASK_ID=str(task))
        done = subprocess.run([os.path.join(SLURM, "sweep_array.sbatch")], cwd=ROOT, env=env, capture_output=True,
                              text=True, timeout=300)
        if done.returncode != 0:
            fail(f"sweep_array.sbatch task {task}: exit {done.returncode}: {done.stderr}")
    summary = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "sweep.py"), spec, "--out", out,
                              "--summary-only"], capture_output=True, text=True)
    if summary.returncode != 0 or "missing" in summary.stderr:
        fail(f"after the array, --summary-only: exit {summary.returncode}: {summary.stderr}")
    no_task = subprocess.run([os.path.join(SLURM, "sweep_array.sbatch")], cwd=ROOT,
                             env=dict(ENV, SPEC=spec, OUT=out), capture_output=True, text=True)
    if no_task.returncode == 0 or "job array" not in no_task.stderr:
        fail(f"sweep_array.sbatch outside an array: exit {no_task.returncode}: {no_task.stderr}")
    print(f"slurm_check: sweep_array.sbatch ran {count} points as array tasks; the summary found them all")

    bin_dir = os.path.join(work, "bin")
    os.makedirs(bin_dir)
    record = os.path.join(work, "sbatch.log")
    with open(os.path.join(bin_dir, "sbatch"), "w") as f:  # stands in for Slurm's: logs, answers a job id
        f.write(f'#!/usr/bin/env bash\necho "$*" >> {record}\necho $((1000 + $(wc -l < {record})))\n')
    os.chmod(os.path.join(bin_dir, "sbatch"), 0o755)
    env = dict(ENV, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    done = subprocess.run([os.path.join(SLURM, "submit_sweep.sh"), spec, out], cwd=ROOT, env=env, capture_output=True,
                          text=True)
    calls = open(record).read().splitlines()
    if done.returncode != 0 or len(calls) != 2 or f"--array=0-{count - 1}" not in calls[0] or \
            "--dependency=afterany:1001" not in calls[1] or "--summary-only" not in calls[1]:
        fail(f"submit_sweep.sh: exit {done.returncode}, sbatch calls {calls}: {done.stderr}")
    print(f"slurm_check: submit_sweep.sh submitted an array 0-{count - 1} and a summary after it")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("eros", help="the eros binary")
    eros = os.path.abspath(ap.parse_args().eros)
    if shutil.which("mpirun") is None or not os.path.exists(
            os.path.join(os.path.dirname(eros), "lib", "eros", "liberos_mpi.so")):
        print("slurm_check: skipped: no mpirun, or this build has no MPI module")
        sys.exit(77)
    for script in os.listdir(SLURM):
        if subprocess.run(["bash", "-n", os.path.join(SLURM, script)]).returncode != 0:
            fail(f"{script}: bash finds a syntax error")
    with tempfile.TemporaryDirectory(prefix="eros_slurm_") as work:
        check_evolve(eros, work)
        check_sweep(eros, work)


if __name__ == "__main__":
    main()
