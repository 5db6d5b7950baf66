"""Seeds of variants (DESIGN.md, contract 2).

A student's seed is ``HMAC-SHA256(secret, exam_id \\x1f student_id)``, its first six
bytes read as an integer: the same on every machine, and nobody without the exam's
secret can compute another student's variant. Never Python's ``hash()``.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets as _secrets
from pathlib import Path

__all__ = ["SEED_BYTES", "ensure_secret", "load_secret", "new_secret", "question_key", "student_seed", "template_key"]

SEED_BYTES = 6
"""Seeds are 48-bit integers: exact in JSON everywhere (JavaScript included)."""


def student_seed(secret: bytes, exam_id: str, student_id: str) -> int:
    """The variant seed of a student in an exam.

    >>> student_seed(b"k" * 32, "midterm", "s123456")
    125170162194463
    """
    if not secret:
        raise ValueError("Expected a non-empty exam secret")
    msg = f"{exam_id}\x1f{student_id}".encode()
    return int.from_bytes(hmac.new(secret, msg, hashlib.sha256).digest()[:SEED_BYTES], "big")


def question_key(exam_id: str, seed: int, number: int, template_id: str) -> str:
    """Key of the random stream of question ``number`` of an exam variant."""
    return f"rob1/v1/exam/{exam_id}/{int(seed)}/{number}/{template_id}"


def template_key(template_id: str, seed: int) -> str:
    """Key of the random stream of a template drawn on its own (``rob1 solve``)."""
    return f"rob1/v1/template/{template_id}/{int(seed)}"


def new_secret() -> str:
    """A fresh exam secret: 64 hexadecimal characters."""
    return _secrets.token_hex(32)


def load_secret(path: str | Path) -> bytes:
    """Read an exam secret file (surrounding white space ignored)."""
    text = Path(path).read_text(encoding="utf-8").strip()
    if len(text) < 16:
        raise ValueError(f"{path}: an exam secret must be at least 16 characters, got {len(text)}")
    return text.encode()


def ensure_secret(path: str | Path) -> tuple[bytes, bool]:
    """The exam secret in ``path``, and whether it was created now.

    An existing file is read as :func:`load_secret` reads it (ValueError when it is too
    short). Without one, a new secret (:func:`new_secret`) is written there, folders
    included, readable by its owner only: the file is created with mode 0600, so the
    secret is never readable by others, not even for a moment.

    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "keep" / "exam.secret"
    >>> secret, created = ensure_secret(path)
    >>> created, len(secret), oct(path.stat().st_mode & 0o777), ensure_secret(path) == (secret, False)
    (True, 64, '0o600', True)
    """
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{path} is a folder, not an exam secret file")
    if path.exists():
        return load_secret(path), False
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(new_secret() + "\n")
    os.chmod(path, 0o600)  # whatever the umask
    return load_secret(path), True
