"""Files written so that an interruption never leaves half of one.

Every file is written to a temporary file in its folder and renamed over the old one
(``os.replace``), so a reader, or a run killed half-way, sees the old file or the new
one, never half of one. Whether the data also survive a power cut is the other
question: :func:`write_bytes_atomic` syncs the file to disk first (about 1.7 ms a
file on this machine), which a folder of a thousand feedback files or sheets cannot
afford; those are written with ``durable=False`` and made durable together by one
:func:`sync_all` at the end.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

__all__ = ["sync_all", "write_atomic", "write_bytes_atomic"]


def write_bytes_atomic(path: str | Path, data: bytes, *, durable: bool = True) -> None:
    """Write ``data`` to ``path`` so that readers see the old file or the new one,
    never half of one (a temporary file in the same folder, then ``os.replace``).

    ``durable``: sync the data to disk before the rename (a single file that must
    survive a power cut: a gradebook, a manifest); without it, call :func:`sync_all`
    after a batch of files.
    """
    path = Path(path)
    fd, tmp = _temporary(path)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            if durable:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_atomic(path: str | Path, text: str, *, durable: bool = True) -> None:
    """Write UTF-8 ``text`` atomically (see :func:`write_bytes_atomic`)."""
    write_bytes_atomic(path, text.encode("utf-8"), durable=durable)


def _temporary(path: Path) -> tuple[int, str]:
    try:
        return tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except FileNotFoundError:  # the folder is new: made here, once (not a mkdir per file)
        path.parent.mkdir(parents=True, exist_ok=True)
        return tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)


def sync_all() -> None:
    """Make every file written so far durable, with one system call (``os.sync``; a
    no-op where the system has none)."""
    if hasattr(os, "sync"):
        os.sync()
