"""SIGTERM to a running evaluation: the workers end with it and no SUMO temporary directory is left behind."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path


def children_of(pid: int) -> set[int]:
    """Process ids whose parent is ``pid`` (from /proc)."""
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z":
                found.add(int(entry.name))
    return found


def state_of(pid: int) -> str | None:
    """The process state letter (R, S, Z, ...), or None when there is no such process."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return None


def test_sigterm_to_eval_ends_its_workers_and_leaves_no_temporary_files(tmp_path):
    env = {**os.environ, "TMPDIR": str(tmp_path)}  # SUMO's episode directories go here
    command = [sys.executable, "-m", "hierarchy.cli", "eval", "--policies", "fsm", "--episodes", "4", "--workers",
               "2", "--duration", "120", "--out", str(tmp_path / "out")]
    process = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while len(list(tmp_path.glob("drivestack-*"))) < 2 and time.monotonic() < deadline:
        time.sleep(0.2)
    assert len(list(tmp_path.glob("drivestack-*"))) == 2, "both workers should be running an episode"
    workers = children_of(process.pid)
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=30) != 0
    time.sleep(1.0)
    assert not [pid for pid in workers if state_of(pid) not in (None, "Z")]  # gone, or dead and not yet reaped
    assert not list(tmp_path.glob("drivestack-*")) and not (tmp_path / "out" / "metrics.json").exists()


def _fails_with_a_libsumo_error(job: int) -> int:
    import libsumo

    if job == 1:
        raise libsumo.TraCIException(f"job {job} failed")  # cannot be pickled back to the parent
    return job


def test_an_error_that_cannot_be_pickled_comes_back_named_instead_of_hanging_the_pool():
    import pytest

    from hierarchy.run.workers import WorkerError, run_in_workers

    with pytest.raises(WorkerError, match="TraCIException: job 1 failed"):
        list(run_in_workers(_fails_with_a_libsumo_error, [0, 1, 2], workers=2))
