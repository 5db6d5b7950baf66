"""Work spread over worker processes that start once and stream results back in order.

Grading a folder and generating an exam both do the same independent work for many
students. :func:`ordered_map` forks the workers after the caller has loaded what they
need (the bank, the exam, the answer keys, the heavy modules), so that no worker
reads or imports anything again; each takes chunks of the items and the results come
back in the items' order, whatever the number of workers, so the outputs do not depend
on it. By default the first items are timed in-process and :func:`worker_count` keeps
a batch in-process when starting workers would cost more than it saves.

>>> list(ordered_map(_square, [1, 2, 3], state=10, jobs=1))
[10, 40, 90]
"""

from __future__ import annotations

import gc
import os
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from functools import partial
from typing import Any

__all__ = ["WorkerError", "cores", "no_cycle_collection", "ordered_map", "worker_count"]

_STATE: dict[str, Any] = {}


def cores() -> int:
    """The cores this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


MEASURED = 8
"""With the default number of workers, at least this many items are done in-process
first, and timed: the rest go to workers only when they would take longer than
:data:`WORTH`."""
WARM = 1.0
"""...and at least this many seconds of them: the first items of a batch also pay for
warming caches up (templates compiled, fonts loaded), so that a rate taken on eight
items of 3 ms after a first one of 300 ms sent a hundred midterms to workers, 40 %
slower than one process (docs/benchmarks.md, issue 14). At most this second of work
is done before the workers start."""
WORTH = 3.0
"""Seconds of work left below which starting workers does not pay: forking them costs
about 0.1 s, sending each result back to this process costs more (a graded final is
tens of kB of pickle), and two cores of this machine do only about 1.6 times the work
of one (docs/benchmarks.md, issues 13 and 14: at 1 s, a hundred finals were graded
10 % slower by two workers than by one process)."""
ITEM_WORTH = 0.005
"""Seconds an item must take for workers to pay: reading an item's result back in the
parent costs 0.2-0.4 ms, and below this the second core saves no more (a midterm
submission, 2-3 ms, is graded as fast in one process; a final, 10-15 ms, is not)."""


def worker_count(jobs: int | None, items: int, seconds_per_item: float) -> int:
    """How many worker processes ``items`` pieces of work get (1: in-process): ``jobs``
    when given, else one per core when doing them here would take longer than
    :data:`WORTH` seconds at the rate measured, each item at least :data:`ITEM_WORTH`.

    >>> worker_count(None, 80, 0.004), worker_count(None, 5000, 0.002), worker_count(1, 5000, 0.02)
    (1, 1, 1)
    >>> worker_count(3, 10, 0.0)
    3
    """
    if jobs is not None:
        return max(1, jobs)
    return cores() if items * seconds_per_item > WORTH and seconds_per_item >= ITEM_WORTH else 1


@contextmanager
def no_cycle_collection() -> Iterator[None]:
    """Python's cyclic garbage collector paused for a batch that keeps what it makes (a
    graded class: millions of small objects, none in a cycle, that each full collection
    would walk again: a 5,000-student midterm graded 23 % faster without). Reference
    counting still frees everything else; the collector resumes afterwards."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


class WorkerError(RuntimeError):
    """An error in a worker process that could not be sent back as itself."""


def _worker_start(parent: int) -> None:
    """Make a worker end with the process that started it, however that one ends.

    A parent killed outright (SIGKILL, or SIGTERM without a handler) runs no clean-up,
    and its workers would wait for work forever. On Linux the kernel sends the worker
    SIGKILL when its parent dies (``prctl(PR_SET_PDEATHSIG)``); elsewhere, and should
    that call fail, a thread checks every 0.2 s that the parent is still there. Ctrl-C
    in a terminal reaches the whole process group: the workers ignore it and the parent
    stops them, so that an interruption is handled once, in one place.
    """
    import signal
    import threading

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):  # not Linux: the thread alone
        pass
    if os.getppid() != parent:  # the parent died before the call above took effect
        os._exit(1)

    def watch() -> None:
        while True:
            time.sleep(0.2)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="rob1-parent-watch", daemon=True).start()


def _run(fn: Callable[[Any, Any], Any], chunk: Sequence[Any]) -> list[Any]:
    state = _STATE["state"]
    try:
        return [fn(state, item) for item in chunk]
    except BaseException as exc:  # noqa: BLE001 -- sent back whole, or as text: never lost, never a hang
        import pickle

        try:
            pickle.loads(pickle.dumps(exc))  # safe: the bytes are this process's own pickle of its own exception
        except Exception:  # noqa: BLE001 -- an exception that cannot travel between processes
            raise WorkerError(f"{type(exc).__name__}: {exc}") from None
        if not isinstance(exc, Exception):  # SystemExit, KeyboardInterrupt: an error of the batch
            raise WorkerError(f"{type(exc).__name__}: {exc}") from None
        raise


def ordered_map(fn: Callable[[Any, Any], Any], items: Sequence[Any], *, state: Any, jobs: int | None = None,
                chunk: int | None = None) -> Iterator[Any]:
    """``fn(state, item)`` for every item, in order.

    ``jobs`` worker processes do the work (1: in-process); None measures: the first
    :data:`MEASURED` items, and at least :data:`WARM` seconds of them, are done here (the
    rate is taken on the second half of them, the first also warm caches up), and the
    rest by one worker per core when :func:`worker_count` says they pay. Workers are forked: they inherit ``state`` (it is
    never pickled) and everything the caller loaded; ``fn`` must be a module-level
    function and its results picklable. An exception in ``fn`` is raised here (callers
    that must not stop catch inside ``fn``).
    """
    times: list[float] = []
    while jobs is None and len(times) < len(items) and (len(times) < MEASURED or sum(times) < WARM):
        start = time.perf_counter()
        result = fn(state, items[len(times)])
        times.append(time.perf_counter() - start)  # the work alone, not what the caller does between items
        yield result
    rest = items[len(times):]
    warm = times[len(times) // 2:]  # the first items also pay for warming caches up
    workers = worker_count(jobs, len(rest), sum(warm) / max(1, len(warm)))
    if workers <= 1 or len(rest) <= 1:
        for item in rest:
            yield fn(state, item)
        return
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    size = chunk or max(1, min(32, len(rest) // (workers * 8) or 1))
    chunks = [rest[i:i + size] for i in range(0, len(rest), size)]
    _STATE["state"] = state
    pool = ProcessPoolExecutor(workers, mp_context=mp.get_context("fork"), initializer=_worker_start,
                               initargs=(os.getpid(),))
    try:  # a worker that dies raises BrokenProcessPool here (multiprocessing.Pool would wait forever)
        for results in pool.map(partial(_run, fn), chunks):  # fn travels by its name
            yield from results
    finally:  # done, failed, interrupted or abandoned by the caller: the chunks not started are dropped
        pool.shutdown(wait=True, cancel_futures=True)
        _STATE.clear()


def _square(state: int, x: int) -> int:
    return state * x * x
