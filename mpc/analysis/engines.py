"""Where a sweep's tasks run: in this process, a local process pool, or Ray.

Every engine yields ``(index, result)`` as tasks finish, in any order; a task is a
deterministic function of its arguments, so every engine gives the same results. A
Ctrl-C stops the workers at once (no task is left running) and propagates.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from mpc.errors import ConfigError, MpcError

ENGINES: tuple[str, ...] = ("local", "ray")
# Ray is an optional extra: pip install -e ".[ray]" (the test extra has it too).
RAY_HINT = 'install it with: pip install -e ".[ray]"'


def _ignore_sigint() -> None:
    """Workers leave Ctrl-C to the parent, which stops them."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _call(fn_args: tuple[Callable[..., Any], int, tuple]) -> tuple[int, Any]:
    fn, index, args = fn_args
    return index, fn(*args)


def run_local(
    fn: Callable[..., Any], tasks: Sequence[tuple], jobs: int | None = None
) -> Iterator[tuple[int, Any]]:
    """``fn(*task)`` for each task in ``jobs`` processes (1: in this process)."""
    workers = jobs or os.cpu_count() or 1
    if workers == 1 or len(tasks) <= 1:
        for i, args in enumerate(tasks):
            yield i, fn(*args)
        return
    pool = multiprocessing.Pool(min(workers, len(tasks)), initializer=_ignore_sigint)
    try:
        yield from pool.imap_unordered(_call, [(fn, i, a) for i, a in enumerate(tasks)])
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()


def run_ray(
    fn: Callable[..., Any],
    tasks: Sequence[tuple],
    jobs: int | None = None,
    address: str | None = None,
) -> Iterator[tuple[int, Any]]:
    """``fn(*task)`` for each task as Ray tasks: on a local Ray with ``jobs`` CPUs, or on
    the cluster at ``address`` (``ray://HOST:10001`` or ``HOST:6379``; ``auto`` for the one
    this machine belongs to), whose workers must have ``mpc`` installed."""
    check_engine("ray", address)
    import ray

    started = not ray.is_initialized()
    if started:
        try:
            if address:
                ray.init(address=address, log_to_driver=False, logging_level=logging.WARNING)
            else:
                ray.init(
                    num_cpus=jobs or os.cpu_count() or 1,
                    include_dashboard=False,
                    log_to_driver=False,
                    logging_level=logging.WARNING,
                )
        except (ConnectionError, RuntimeError, ValueError) as err:
            where = f"the Ray cluster at {address}" if address else "a local Ray"
            raise MpcError(f"--engine ray: cannot start {where}: {err}") from None
    remote = ray.remote(num_cpus=1, max_retries=0)(_call)
    pending = {remote.remote((fn, i, a)): i for i, a in enumerate(tasks)}
    try:
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                del pending[ref]
                try:
                    yield ray.get(ref)
                except ray.exceptions.RayTaskError as err:
                    raise err.as_instanceof_cause() from None
    except BaseException:
        for ref in pending:
            ray.cancel(ref, force=True)
        raise
    finally:
        if started:
            ray.shutdown()


def check_engine(engine: str, address: str | None = None) -> None:
    """Raise :class:`ConfigError` now, before any work, if ``engine`` cannot run here."""
    if engine not in ENGINES:
        raise ConfigError(f"must be one of {', '.join(ENGINES)}, got {engine!r}", source="--engine")
    if address and engine != "ray":
        raise ConfigError("is for --engine ray only", source="--address")
    if engine == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ConfigError(f"Ray is not installed; {RAY_HINT}", source="--engine ray") from None


def run_tasks(
    fn: Callable[..., Any],
    tasks: Sequence[tuple],
    engine: str = "local",
    jobs: int | None = None,
    address: str | None = None,
) -> Iterator[tuple[int, Any]]:
    """Run ``fn(*task)`` for every task on ``engine``; ``(index, result)`` as they finish."""
    check_engine(engine, address)
    if engine == "ray":
        return run_ray(fn, tasks, jobs, address)
    return run_local(fn, tasks, jobs)
