"""Files written so that an interruption never leaves half of one.

Every file is written to a temporary file in its folder and renamed over the old one
(``os.replace``), so a reader, or a run killed half-way, sees the old file or the new
one, never half of one. Whether the data also survive a power cut is the other
question: :func:`write_bytes_atomic` syncs the file to disk first (about 1.7 ms a
file on this machine), which a folder of a thousand feedback files or sheets cannot
afford; those are written with ``durable=False`` and made durable together by one
:func:`sync_all` at the end.

Who may read a file is decided for each, never left to chance: files are private
(:data:`PRIVATE`, 0600: answer keys, manifests, gradebooks, feedback, the secret)
unless written as :data:`PUBLIC`, the hand-outs (problem sheets, their figures, blank
submission files): 0644, or less if the user's umask says so (an instructor whose
umask is 077 keeps even the sheets to themselves until exam day).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

__all__ = ["PRIVATE", "PUBLIC", "sync_all", "write_atomic", "write_bytes_atomic"]

PRIVATE = 0o600
"""read and written by the user alone"""
PUBLIC = 0o644
"""readable by everyone (within the user's umask)"""


def _umask() -> int:
    """The process's umask, read without changing it where Linux tells it
    (``/proc/self/status``), else by setting and restoring it."""
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_bytes_atomic(path: str | Path, data: bytes, *, durable: bool = True, mode: int = PRIVATE) -> None:
    """Write ``data`` to ``path`` so that readers see the old file or the new one,
    never half of one (a temporary file in the same folder, then ``os.replace``).

    ``durable``: sync the data to disk before the rename (a single file that must
    survive a power cut: a gradebook, a manifest); without it, call :func:`sync_all`
    after a batch of files. ``mode``: :data:`PRIVATE` (0600), or :data:`PUBLIC` for a
    hand-out (0644 less the umask's bits); set on the temporary file, so the file is
    never readable by others, even for a moment, unless it is meant to be.

    >>> import tempfile, os
    >>> p = os.path.join(tempfile.mkdtemp(), "key.md")
    >>> write_bytes_atomic(p, b"x", durable=False)
    >>> oct(os.stat(p).st_mode & 0o777)
    '0o600'
    """
    path = Path(path)
    fd, tmp = _temporary(path)
    try:
        if mode != PRIVATE:  # mkstemp made it 0600
            os.fchmod(fd, mode & ~_umask())
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            if durable:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_atomic(path: str | Path, text: str, *, durable: bool = True, mode: int = PRIVATE) -> None:
    """Write UTF-8 ``text`` atomically (see :func:`write_bytes_atomic`)."""
    write_bytes_atomic(path, text.encode("utf-8"), durable=durable, mode=mode)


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
