"""A ``rob1 grade`` that is killed or interrupted leaves no worker process behind and
no temporary file: SIGKILL of the parent (no clean-up runs: the workers notice their
parent is gone), SIGTERM (handled as Ctrl-C: the clean-up runs, the workers are
stopped) and Ctrl-C of the whole process group (the workers ignore it, the parent
stops them)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc")

SECRET = "0123456789abcdef0123456789abcdef"


def _children(pid: int) -> list[int]:
    """Live (not zombie) processes whose parent is ``pid``."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
        except OSError:
            continue
        state, ppid = text.rsplit(")", 1)[1].split()[:2]
        if int(ppid) == pid and state != "Z":
            found.append(int(stat.parent.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _grading(tmp_path: Path, **popen) -> tuple[subprocess.Popen, Path]:
    subs = tmp_path / "subs"
    subs.mkdir()
    for i in range(400):  # every variant solved from the bank (no manifest): seconds of work for two workers
        (subs / f"s{i:03d}.yaml").write_text(f"student: s{i}\nexam: sample-midterm\nanswers: {{1.a: '12'}}\n")
    (tmp_path / "exam.secret").write_text(SECRET)
    book = tmp_path / "grades.csv"
    proc = subprocess.Popen([sys.executable, "-m", "grader", "grade", "sample-midterm", str(subs), "--secret-file",
                             str(tmp_path / "exam.secret"), "--out", str(book), "--jobs", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **popen)
    return proc, book


def _workers_of(proc: subprocess.Popen, count: int = 2, timeout: float = 60.0) -> list[int]:
    end = time.monotonic() + timeout
    while time.monotonic() < end and proc.poll() is None:
        workers = _children(proc.pid)
        if len(workers) >= count:
            time.sleep(0.3)  # let them take work
            return workers
        time.sleep(0.01)
    pytest.fail(f"rob1 grade started no {count} workers (exit {proc.poll()}: {proc.stderr.read().decode()[-500:]})")


def _gone(pids: list[int], timeout: float = 5.0) -> list[int]:
    end = time.monotonic() + timeout
    while time.monotonic() < end and any(map(_alive, pids)):
        time.sleep(0.05)
    return [p for p in pids if _alive(p)]


@pytest.mark.parametrize("how", ["SIGKILL", "SIGTERM"])
def test_a_killed_grading_leaves_no_worker_behind(tmp_path, how):
    proc, book = _grading(tmp_path)
    workers = _workers_of(proc)
    proc.send_signal(getattr(signal, how))
    proc.wait(timeout=30)
    assert _gone(workers) == [], f"workers left running after {how} of rob1 grade"
    if how == "SIGTERM":  # handled: the clean-up ran
        assert proc.returncode == 128 + signal.SIGTERM
        assert not book.exists()
        assert not [p.name for p in tmp_path.rglob(".*.tmp")]


def test_ctrl_c_stops_the_workers_and_rob1(tmp_path):
    proc, book = _grading(tmp_path, start_new_session=True)  # its own process group, as a terminal gives
    workers = _workers_of(proc)
    os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C does: the whole group
    proc.wait(timeout=30)
    assert proc.returncode != 0
    assert _gone(workers) == []
    assert not book.exists()
