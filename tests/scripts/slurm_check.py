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

Then, where Slurm (slurm-wlm, munge) is installed and this runs as root, the same on a real
single-node Slurm that the test starts in a temporary folder (its own munged, slurmctld and
slurmd on free ports; about 30 s): evolve.sbatch submitted with sbatch and srun --mpi=pmix,
USR1 to its batch shell, the job requeues itself and resumes to the unbroken run; the sweep
through submit_sweep.sh, the summary job after the array.

    /usr/bin/python3 tests/scripts/slurm_check.py build/eros

Exits 77 (CTest: skipped) without mpirun or the MPI module.
"""
import argparse
import glob
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

import checklib
from checklib import events, lines

ROOT = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
SLURM = os.path.join(ROOT, "scripts", "examples", "slurm")
ENV = checklib.mpi_env()


def fail(message):
    print(f"slurm_check: {message}", file=sys.stderr)
    sys.exit(1)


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
            "--dependency=afterany:1001" not in calls[1] or "--summary-only" not in calls[1] or \
            f"--output={out}/summary-%j.log" not in calls[1]:
        fail(f"submit_sweep.sh: exit {done.returncode}, sbatch calls {calls}: {done.stderr}")
    print(f"slurm_check: submit_sweep.sh submitted an array 0-{count - 1} and a summary after it")


SLURM_CONF = """ClusterName=erostest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={dir}/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
MinJobAge=900
ReturnToService=2
SlurmctldPidFile={dir}/slurmctld.pid
SlurmdPidFile={dir}/slurmd.pid
SlurmdSpoolDir={dir}/spool
StateSaveLocation={dir}/state
SlurmctldLogFile={dir}/slurmctld.log
SlurmdLogFile={dir}/slurmd.log
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost CPUs={cpus} State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
"""


ENDED = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE",
         "PREEMPTED"}


def resumed_run(log):
    """The lines evolve.sbatch wrote from its run with --resume on (empty before it starts)."""
    if not os.path.exists(log):
        return []
    text = open(log).read().splitlines()
    starts = [i for i, line in enumerate(text) if line.startswith("eros-evolve: ") and " --resume " in line]
    return text[starts[0]:] if starts else []


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(condition, seconds, what, cluster=None, job=None):
    def why_not(why):
        # What Slurm thought of it, and the controller's last words: enough to see the cause.
        detail = ""
        if cluster is not None:
            if job is not None:
                detail += "\n" + cluster.run(["scontrol", "show", "job", str(job)]).stdout
            detail += "\n" + cluster.run(["sinfo", "-N", "-l"]).stdout
            for name in ("slurmctld.log", "slurmd.log"):
                log = os.path.join(cluster.folder, name)
                if os.path.exists(log):
                    detail += f"\n{name} ends:\n" + "".join(open(log).readlines()[-25:])
        fail(f"real Slurm: {why}{detail}")
    checklib.wait_for(condition, seconds, what, why_not, poll_s=0.2)


class Cluster:
    """A single-node Slurm of its own: munged, slurmctld, slurmd, all under `folder`."""

    def __init__(self, folder):
        self.folder, self.daemons = folder, []
        self.requeued_again = {}  # job id: requeues after a kill before the script ran (start_now)
        os.makedirs(os.path.join(folder, "spool"))
        os.makedirs(os.path.join(folder, "state"))
        key = os.path.join(folder, "munge.key")
        subprocess.run(["mungekey", "--create", f"--keyfile={key}"], check=True, capture_output=True)
        os.chmod(key, 0o400)
        conf = os.path.join(folder, "slurm.conf")
        with open(conf, "w") as f:
            f.write(SLURM_CONF.format(dir=folder, cpus=os.cpu_count() or 1, ctld_port=free_port(),
                                      slurmd_port=free_port()))
        self.env = dict(ENV, SLURM_CONF=conf)
        self.start(["munged", "--foreground", "--force", f"--socket={folder}/munge.socket", f"--key-file={key}",
                    f"--pid-file={folder}/munged.pid", f"--log-file={folder}/munged.log",
                    f"--seed-file={folder}/munged.seed"])
        wait_until(lambda: os.path.exists(f"{folder}/munge.socket"), 30, "munged")
        self.start(["slurmctld", "-D", "-f", conf])
        # The node's name and address given outright: a host name that does not resolve would
        # cost the daemons DNS timeouts (10 s here, more where the resolver does not answer).
        self.start(["slurmd", "-D", "-N", "localhost", "-f", conf])
        wait_until(lambda: self.run(["sinfo", "-h", "-o", "%T"]).stdout.strip() == "idle", 180, "an idle node", self)

    def start(self, command):
        log = open(os.path.join(self.folder, os.path.basename(command[0]) + ".out"), "w")
        self.daemons.append(subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=self.env))

    def run(self, command, env=None, **kw):
        return subprocess.run(command, capture_output=True, text=True, env=env or self.env, timeout=120, **kw)

    def job(self, job):
        """`scontrol show job` as a dict, or None when the query fails (slurmctld busy on a loaded
        machine: an empty answer is not "the job has ended")."""
        shown = self.run(["scontrol", "-o", "show", "job", str(job)])
        if shown.returncode != 0 or "JobState=" not in shown.stdout:
            return None
        return dict(field.split("=", 1) for field in shown.stdout.split() if "=" in field)

    def start_now(self, job, log):
        """Skips the requeue delay (Slurm holds a requeued job back for a while); the update is
        refused while the job is still being requeued, so it is repeated until the job runs.
        Started that early, the job can be killed before its script runs ("Killing non-startable
        batch job: Job credential revoked": the first run's credential is still revoked, which
        the delay exists to wait out); then it is requeued again, once per such kill."""
        shown = self.job(job) or {}
        state = shown.get("JobState")
        if state in ENDED and not resumed_run(log) and self.killed_before_start(job) > self.requeued_again.get(job, 0):
            self.requeued_again[job] = self.requeued_again.get(job, 0) + 1
            self.run(["scontrol", "requeue", str(job)])
            return False
        if state not in {"RUNNING", "COMPLETING"} | ENDED:
            self.run(["scontrol", "update", f"jobid={job}", "StartTime=now"])
        return state in {"RUNNING", "COMPLETING"} | ENDED

    def killed_before_start(self, job):
        """How often slurmctld killed `job` as non-startable."""
        log = os.path.join(self.folder, "slurmctld.log")
        if not os.path.exists(log):
            return 0
        with open(log) as f:
            return sum(1 for line in f if f"Killing non-startable batch JobId={job}:" in line)

    def ended(self, job, restarts=0):
        """The job has run to an end state after `restarts` requeues (and any start_now repeated)."""
        shown = self.job(job)
        return (shown is not None and shown.get("Restarts") == str(restarts + self.requeued_again.get(job, 0))
                and shown["JobState"] in ENDED)

    def stop(self):
        self.run(["scancel", "--user=root"])
        for daemon in reversed(self.daemons):
            daemon.terminate()
            try:
                daemon.wait(timeout=20)
            except subprocess.TimeoutExpired:
                daemon.kill()


def check_real_slurm(eros, work):
    missing = [tool for tool in ("sbatch", "slurmctld", "slurmd", "munged", "mungekey") if shutil.which(tool) is None]
    if missing or os.geteuid() != 0:
        print(f"slurm_check: no real Slurm here ({'missing ' + ', '.join(missing) if missing else 'not root'}); "
              "the scripts were checked as Slurm runs them, above")
        return
    folder = os.path.join(work, "cluster")
    cluster = Cluster(folder)
    try:
        config = os.path.join(work, "config.json")  # written by check_evolve
        reference = os.path.join(work, "unbroken.jsonl")
        out = os.path.join(work, "slurm", "evolution.jsonl")
        env = dict(cluster.env, EROS=eros, OUT=out, CONFIG=config, EROS_LAUNCH="srun --mpi=pmix --overcommit")
        log = os.path.join(work, "slurm.log")
        job = cluster.run(["sbatch", "--parsable", "--ntasks=3", "--overcommit", f"--output={log}",
                           os.path.join(SLURM, "evolve.sbatch")], cwd=ROOT, env=env)
        if job.returncode != 0:
            fail(f"real Slurm: sbatch evolve.sbatch: {job.stderr}")
        job_id = job.stdout.strip().split(";")[0]
        wait_until(lambda: lines(out) >= 40, 300, "40 events from the Slurm job", cluster, job_id)
        cluster.run(["scancel", "--signal=USR1", "--batch", job_id])  # as --signal=B:USR1@300 does
        wait_until(lambda: (cluster.job(job_id) or {}).get("Restarts") == "1", 300, "a requeue", cluster, job_id)
        # Judged by the job's own log: while it is requeued, Slurm may show the first run's end
        # state (FAILED, exit 130) for a moment with Restarts=1 already counted.
        wait_until(lambda: cluster.start_now(job_id, log) and resumed_run(log), 300, "the requeued job to start", cluster,
                   job_id)
        wait_until(lambda: any(" exit " in line for line in resumed_run(log)) and cluster.ended(job_id, restarts=1),
                   300, "the requeued job to end", cluster, job_id)
        text = open(log).read()
        if "requeued" not in text or [line for line in resumed_run(log) if " exit " in line] != [
                line for line in resumed_run(log) if line.endswith(" exit 0")]:
            fail(f"real Slurm: the job did not requeue and resume: {text}")
        if cluster.job(job_id)["JobState"] != "COMPLETED" or events(out) != events(reference):
            fail(f"real Slurm: the requeued job ({cluster.job(job_id)['JobState']}) did not end as the unbroken run: "
                 f"{text}")
        print(f"slurm_check: real Slurm: evolve.sbatch (job {job_id}) stopped on USR1, requeued itself and resumed "
              "to the unbroken run")

        spec = os.path.join(ROOT, "scripts", "examples", "sweep_small.json")
        sweep_out = os.path.join(work, "slurm_sweep")
        submitted = cluster.run([os.path.join(SLURM, "submit_sweep.sh"), spec, sweep_out,
                                 f"--output={work}/sweep-%A_%a.log"], cwd=ROOT, env=dict(cluster.env, EROS=eros))
        if submitted.returncode != 0:
            fail(f"real Slurm: submit_sweep.sh: {submitted.stderr}")
        summary_job = submitted.stdout.split()[-1]
        wait_until(lambda: cluster.ended(summary_job), 300, "the sweep's summary job", cluster, summary_job)
        if cluster.job(summary_job)["JobState"] != "COMPLETED":
            fail(f"real Slurm: the summary job ended {cluster.job(summary_job)['JobState']}")
        rows = open(os.path.join(sweep_out, "summary.csv")).read()
        if "missing" in rows or "failed" in rows:
            fail(f"real Slurm: the sweep's summary: {rows}")
        if not glob.glob(os.path.join(sweep_out, "summary-*.log")) or glob.glob(os.path.join(ROOT, "slurm-*.out")):
            fail("real Slurm: the summary job's log is not in the sweep's folder (or a job wrote slurm-*.out into "
                 "the project)")
        print("slurm_check: real Slurm: submit_sweep.sh ran every point as an array task and summarised them")
    finally:
        cluster.stop()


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
        check_real_slurm(eros, work)


if __name__ == "__main__":
    main()
