"""Where episodes run: in this process, in worker processes, or as Ray tasks past one machine.

The multiprocessing pool (``hierarchy.run.workers``) stays the default on one machine; the Ray
backend runs the same jobs as tasks, one SUMO per Ray worker process, on a local Ray (``num_cpus``
= the worker count) or on a running cluster (``address``, e.g. ``ray://head:10001`` or ``auto``),
whose nodes need drivestack installed (``pip install 'drivestack[ray]'``). Results come back in
job order, so the same seeds give the same metrics on every backend.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any

from hierarchy.run.workers import Job, Result, call_picklably, run_in_workers

BACKENDS = ("process", "ray")


def import_ray() -> Any:
    """The ``ray`` module, or an error that says how to install it."""
    try:
        import ray
    except ImportError as err:
        raise ImportError("the 'ray' backend needs Ray: pip install 'drivestack[ray]' "
                          f"(or pip install ray); import failed: {err}") from None
    return ray


@contextmanager
def ray_session(num_cpus: int | None = None, address: str | None = None) -> Iterator[Any]:
    """A connected Ray: a running session as it is, else a new one (local with ``num_cpus``, or ``address``),
    shut down on the way out."""
    ray = import_ray()
    if ray.is_initialized():
        yield ray
        return
    options: dict[str, Any] = dict(include_dashboard=False, log_to_driver=False, logging_level="ERROR")
    if address:
        ray.init(address=address, **options)
    else:
        ray.init(num_cpus=num_cpus, **options)
    try:
        yield ray
    finally:
        ray.shutdown()


def run_on_ray(fn: Callable[[Job], Result], jobs: Iterable[Job], num_cpus: int | None = None,
               address: str | None = None) -> Iterator[Result]:
    """``fn`` of every job, in order, as Ray tasks of one CPU each; unfinished tasks are cancelled when the caller
    stops early (each closes its SUMO and removes its files on the way out)."""
    with ray_session(num_cpus, address) as ray:
        task = ray.remote(num_cpus=1)(call_picklably)
        pending = [task.remote(fn, job) for job in jobs]
        try:
            for ref in list(pending):
                yield ray.get(ref)
                pending.pop(0)
        finally:
            for ref in pending:
                ray.cancel(ref)


def run_episodes(fn: Callable[[Job], Result], jobs: Sequence[Job], workers: int = 1, backend: str = "process",
                 address: str | None = None) -> Iterator[Result]:
    """``fn`` of every job, in order: in this process (one worker), in worker processes, or as Ray tasks
    (``backend="ray"``: a local Ray of ``workers`` CPUs, or the cluster at ``address``)."""
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend '{backend}': available: {', '.join(BACKENDS)}")
    if backend == "ray":
        return run_on_ray(fn, jobs, num_cpus=workers, address=address)
    if address:
        raise ValueError("an address is for the 'ray' backend")
    if workers <= 1:
        return map(fn, jobs)
    return run_in_workers(fn, jobs, workers)  # libsumo runs one simulation per process
