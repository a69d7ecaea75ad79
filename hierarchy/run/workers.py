"""Worker processes for episodes (libsumo runs one simulation per process) that end cleanly on any exit."""

from __future__ import annotations

import pickle
import signal
import traceback
from collections.abc import Callable, Iterable, Iterator
from functools import partial
from multiprocessing import get_context
from typing import TypeVar

Job = TypeVar("Job")
Result = TypeVar("Result")


def _raise_system_exit(signum: int, frame: object) -> None:
    signal.signal(signum, signal.SIG_DFL)  # once: a second SIGTERM during the clean-up ends the process plainly
    raise SystemExit(128 + signum)


def exit_on_sigterm() -> None:
    """Turn SIGTERM into SystemExit, so that ``finally`` blocks run: SUMO closed, its temporary files removed."""
    signal.signal(signal.SIGTERM, _raise_system_exit)


class WorkerError(RuntimeError):
    """An error in a worker that could not be sent back as itself (libsumo's cannot be pickled)."""


def call_picklably(fn: Callable[[Job], Result], job: Job) -> Result:
    """``fn(job)``; an exception that cannot be pickled comes back as a WorkerError with its traceback (a raw one
    would leave the pool waiting for a result that never arrives)."""
    try:
        return fn(job)
    except Exception as err:
        try:
            pickle.dumps(err)
        except Exception:  # noqa: BLE001 - whatever stops it being sent, send its text instead
            raise WorkerError(f"{type(err).__name__}: {err}\n{traceback.format_exc()}") from None
        raise


def run_in_workers(fn: Callable[[Job], Result], jobs: Iterable[Job], workers: int) -> Iterator[Result]:
    """``fn`` of every job, in order, in ``workers`` spawned processes.

    However the caller stops (done, an error, SIGTERM or Ctrl-C in this process), the workers
    are ended at once, and each closes its SUMO and removes its files on the way out. When all
    jobs are done they are let finish on their own instead (a SIGTERM then would land in their
    interpreter's shutdown).
    """
    with get_context("spawn").Pool(workers, initializer=exit_on_sigterm) as pool:
        yield from pool.imap(partial(call_picklably, fn), jobs)
        pool.close()
        pool.join()
