"""grader.pool: work in forked workers, results in order, the default measured."""

from __future__ import annotations

import os
import time

import pytest

import grader.pool as pool


def _pid_and_square(state, x):
    return os.getpid(), state["k"] * x * x


def _slow(state, x):
    time.sleep(state)
    return os.getpid(), x


def _fails(state, x):
    if x == 7:
        raise ValueError("seven")
    return x


def test_results_come_back_in_order_whatever_the_workers():
    items = list(range(200))
    state = {"k": 3}  # inherited by the workers, never pickled
    one = list(pool.ordered_map(_pid_and_square, items, state=state, jobs=1))
    two = list(pool.ordered_map(_pid_and_square, items, state=state, jobs=2, chunk=7))
    assert [v for _, v in one] == [v for _, v in two] == [3 * x * x for x in items]
    assert {p for p, _ in one} == {os.getpid()} and os.getpid() not in {p for p, _ in two}


def test_the_default_measures_and_keeps_quick_work_in_process(monkeypatch):
    quick = list(pool.ordered_map(_pid_and_square, list(range(500)), state={"k": 1}))
    assert {p for p, _ in quick} == {os.getpid()}  # half a millisecond of work: no worker
    monkeypatch.setattr(pool, "cores", lambda: 2)
    monkeypatch.setattr(pool, "WORTH", 0.05)
    monkeypatch.setattr(pool, "ITEM_WORTH", 0.001)
    monkeypatch.setattr(pool, "WARM", 0.0)
    slow = list(pool.ordered_map(_slow, list(range(40)), state=0.005))
    assert [x for _, x in slow] == list(range(40))
    pids = [p for p, _ in slow]
    assert set(pids[:pool.MEASURED]) == {os.getpid()} and os.getpid() not in set(pids[pool.MEASURED:])
    # a slow first item (caches warming up) among quick ones: measured for WARM seconds, it stays in-process
    monkeypatch.setattr(pool, "WARM", 0.6)
    monkeypatch.setattr(pool, "WORTH", 0.05)
    monkeypatch.setattr(pool, "ITEM_WORTH", 0.002)
    _WARMED.clear()
    warming = list(pool.ordered_map(_warming, list(range(300)), state=None))
    assert {p for p, _ in warming} == {os.getpid()}
    monkeypatch.setattr(pool, "WARM", 0.0)  # taken on the first eight alone, the rate would send it to workers
    _WARMED.clear()
    assert os.getpid() not in {p for p, _ in list(pool.ordered_map(_warming, list(range(300)), state=None))[8:]}


_WARMED = set()


def _warming(state, x):
    """1 ms a call, 60 ms the first eight calls in a process (a cache warming up)."""
    import time

    time.sleep(0.06 if len(_WARMED) < 8 else 0.001)
    _WARMED.add(x)
    return os.getpid(), x


def test_an_error_in_a_worker_is_raised_in_the_caller():
    with pytest.raises(ValueError, match="seven"):
        list(pool.ordered_map(_fails, list(range(20)), state=None, jobs=2))


class _Unpicklable(Exception):
    def __init__(self, a, b):
        super().__init__(f"{a} {b}")


def _raises_unpicklable(state, x):
    if x == 5:
        raise _Unpicklable("no", "way")
    return x


def _exits(state, x):
    if x == 3:
        raise SystemExit(3)
    return x


def _dies(state, x):
    if x == 3:
        os._exit(1)
    return x


def test_a_worker_error_that_cannot_travel_or_a_dead_worker_never_hangs():
    from concurrent.futures.process import BrokenProcessPool

    with pytest.raises(pool.WorkerError, match="_Unpicklable: no way"):
        list(pool.ordered_map(_raises_unpicklable, list(range(20)), state=None, jobs=2))
    with pytest.raises(pool.WorkerError, match="SystemExit"):
        list(pool.ordered_map(_exits, list(range(20)), state=None, jobs=2))
    with pytest.raises(BrokenProcessPool):
        list(pool.ordered_map(_dies, list(range(20)), state=None, jobs=2))
    from grader.bank import SchemaError
    import pickle

    e = pickle.loads(pickle.dumps(SchemaError("t.yaml", 3, "id", "bad")))
    assert (str(e), e.line) == ("t.yaml:3: id: bad", 3)
