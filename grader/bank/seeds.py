"""Seeds of variants (DESIGN.md, contract 2).

A student's seed is ``HMAC-SHA256(secret, exam_id \\x1f student_id)``, its first six
bytes read as an integer: the same on every machine, and nobody without the exam's
secret can compute another student's variant. Never Python's ``hash()``.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets as _secrets
from pathlib import Path

__all__ = ["SEED_BYTES", "load_secret", "new_secret", "question_key", "student_seed", "template_key"]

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
