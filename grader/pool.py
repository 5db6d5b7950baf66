"""Work spread over worker processes that start once and stream results back in order.

Grading a folder and generating an exam both do the same independent work for many
students. :func:`ordered_map` forks the workers after the caller has loaded what they
need (the bank, the exam, the answer keys, the heavy modules), so that no worker
reads or imports anything again; each takes chunks of the items and the results come
back in the items' order, whatever the number of workers, so the outputs do not depend
on it. :func:`worker_count` keeps small batches in-process, where starting workers
would cost more than it saves.

>>> list(ordered_map(_square, [1, 2, 3], state=10, workers=1))
[10, 40, 90]
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from typing import Any

__all__ = ["cores", "ordered_map", "worker_count"]

_STATE: dict[str, Any] = {}


def cores() -> int:
    """The cores this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def worker_count(jobs: int | None, items: int, per_worker: int) -> int:
    """How many worker processes ``items`` pieces of work get: ``jobs`` when given (1:
    in-process), else one per core, but never more than one per ``per_worker`` items
    (below that, starting a worker costs more than it saves).

    >>> worker_count(None, 10, 24), worker_count(1, 5000, 24), worker_count(4, 60, 24)
    (1, 1, 2)
    """
    wanted = cores() if jobs is None else jobs
    return max(1, min(wanted, items // max(1, per_worker)))


def _run(fn: Callable[[Any, Any], Any], chunk: Sequence[Any]) -> list[Any]:
    state = _STATE["state"]
    return [fn(state, item) for item in chunk]


def ordered_map(fn: Callable[[Any, Any], Any], items: Sequence[Any], *, state: Any, workers: int,
                chunk: int | None = None) -> Iterator[Any]:
    """``fn(state, item)`` for every item, in order. With ``workers > 1`` the items are
    cut into chunks done by that many forked processes, which inherit ``state`` (it is
    never pickled); ``fn`` must be a module-level function, and its results picklable.
    An exception in ``fn`` is raised here (callers that must not stop catch inside ``fn``).
    """
    if workers <= 1 or len(items) <= 1:
        for item in items:
            yield fn(state, item)
        return
    import multiprocessing as mp

    size = chunk or max(1, min(32, len(items) // (workers * 8) or 1))
    chunks = [items[i:i + size] for i in range(0, len(items), size)]
    _STATE["state"] = state
    try:
        with mp.get_context("fork").Pool(workers) as pool:
            for results in pool.imap(_Call(fn), chunks):
                yield from results
    finally:
        _STATE.clear()


class _Call:
    """``_run`` bound to ``fn``, picklable (``fn`` travels by its qualified name)."""

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, chunk):
        return _run(self.fn, chunk)


def _square(state: int, x: int) -> int:
    return state * x * x
