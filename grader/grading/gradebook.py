"""Gradebooks and other output files, written atomically."""

from __future__ import annotations

import csv
import io
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

from .grade import GradedSubmission

__all__ = ["gradebook_csv", "write_atomic", "write_bytes_atomic"]


def write_bytes_atomic(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see the old file or the new one,
    never half of one (a temporary file in the same folder, then ``os.replace``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_atomic(path: str | Path, text: str) -> None:
    """Write UTF-8 ``text`` atomically (see :func:`write_bytes_atomic`)."""
    write_bytes_atomic(path, text.encode("utf-8"))


def _num(x: float) -> str:
    return f"{x:.4f}".rstrip("0").rstrip(".")


def gradebook_csv(graded: Sequence[GradedSubmission], part_keys: Sequence[str]) -> str:
    """CSV text: student, exam, variant, one column of points per part, total, max, percent."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "exam", "variant", *part_keys, "total", "max", "percent"])
    for g in sorted(graded, key=lambda g: g.student):
        earned = {p.key: p.earned for p in g.parts}
        w.writerow([g.student, g.exam, g.seed, *(_num(earned.get(k, 0.0)) for k in part_keys),
                    _num(g.total), _num(g.max_points), f"{g.percent:.2f}"])
    return buf.getvalue()
