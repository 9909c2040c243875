"""What the end-to-end checks in tests/scripts/ share: a run's events without their timing
fields, the lines of a growing file, and the environment mpirun needs here. A module, not a
script."""
import json
import os
import time

TIMING = ("wall_ms", "wall_s", "evaluations_per_s", "started_utc", "threads", "host_threads")


def events(path):
    """The events in `path`, each without its timing fields (docs/events.md). Raises
    ValueError when the file ends inside a line."""
    with open(path) as f:
        text = f.read()
    if text and not text.endswith("\n"):
        raise ValueError(f"{path} ends inside a line: {text[-80:]!r}")
    out = []
    for line in text.splitlines():
        event = json.loads(line)
        for field in TIMING:
            event.pop(field, None)
        for trial in event.get("trials", []):  # each trial of a multi-trial evaluation has its own wall_ms
            trial.pop("wall_ms", None)
        out.append(event)
    return out


def lines(path):
    """Complete and partial lines in `path` so far (0 while it does not exist)."""
    try:
        with open(path) as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def wait_for(condition, seconds, what, fail, poll_s=0.02):
    """Polls `condition` until it holds; after `seconds`, calls fail("timed out ...")."""
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            fail(f"timed out after {seconds} s waiting for {what}")
        time.sleep(poll_s)


def mpi_env():
    """The environment for mpirun: as root Open MPI needs the two ALLOW variables, and under
    AddressSanitizer there is no leak check, since Open MPI does not free all it allocated
    by MPI_Finalize (its components are unloaded, so not even a suppression can name them);
    the pool's own code is leak-checked in process (tests/evaluator/mpi_pool/)."""
    return dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0")
