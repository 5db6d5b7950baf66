"""PDF sheets: LaTeX compiled with pdflatex (Debian's texlive), without shell escape,
in a temporary folder, with a time limit, the same bytes for the same text (and files)."""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from collections.abc import Mapping
from pathlib import Path

__all__ = ["PdfError", "compile_pdf", "compile_pdf_and_log", "have_pdflatex", "overfull_boxes"]


def _fixed_date(date: str | None) -> dict[str, str]:
    """pdfTeX writes this date instead of the time of the run, in the PDF's creation
    and modification dates and in its /ID, so that one LaTeX text gives one PDF, byte
    for byte: the exam's date (ISO ``YYYY-MM-DD``, midnight UTC), or 1970-01-01.

    >>> _fixed_date("2027-01-20")["SOURCE_DATE_EPOCH"], _fixed_date(None)["SOURCE_DATE_EPOCH"]
    ('1800403200', '0')
    """
    import datetime as dt

    epoch = 0
    if date:
        try:
            day = dt.date.fromisoformat(date)
            epoch = int(dt.datetime(day.year, day.month, day.day, tzinfo=dt.timezone.utc).timestamp())
        except ValueError:  # a date printed as given ("Winter 2027"): the PDF keeps the fixed one
            epoch = 0
    return {"SOURCE_DATE_EPOCH": str(max(epoch, 0)), "FORCE_SOURCE_DATE": "1"}



class PdfError(RuntimeError):
    """pdflatex is missing or failed; the message carries the end of its log."""


def have_pdflatex() -> bool:
    return shutil.which("pdflatex") is not None


def compile_pdf(tex: str, timeout: float = 60.0, files: Mapping[str, bytes] | None = None,
                date: str | None = None) -> bytes:
    """The PDF of a LaTeX document (two passes are not needed: sheets have no references).

    ``files``: the files it includes (figures), by name, written beside it first; plain
    names only (no folders). ``date``: the exam's date, written as the PDF's dates
    (:func:`_fixed_date`); the same text, files and date give the same bytes.
    """
    return compile_pdf_and_log(tex, timeout, files, date)[0]


def overfull_boxes(log: str) -> list[tuple[float, int]]:
    r"""The lines that run past the margin, from a pdflatex log: (how far, in pt; the
    line of the source where it starts), for each ``Overfull \hbox``.

    >>> overfull_boxes("Overfull \\hbox (35.7pt too wide) in paragraph at lines 151--152\n"
    ...                "Overfull \\hbox (2.0pt too wide) detected at line 9\n")
    [(35.7, 151), (2.0, 9)]
    """
    return [(float(m.group(1)), int(m.group(2)))
            for m in re.finditer(r"Overfull \\hbox \(([\d.]+)pt too wide\)[^\n]*?lines? (\d+)", log)]


def compile_pdf_and_log(tex: str, timeout: float = 60.0, files: Mapping[str, bytes] | None = None,
                        date: str | None = None) -> tuple[bytes, str]:
    """:func:`compile_pdf`, with pdflatex's log (to read :func:`overfull_boxes` from)."""
    for name in files or {}:
        if not re.fullmatch(r"[A-Za-z0-9_-][A-Za-z0-9._-]*", name) or name == "sheet.tex":
            raise ValueError(f"Expected a plain file name for a file of the sheet, got {name!r}")
    exe = shutil.which("pdflatex")
    if exe is None:
        raise PdfError("pdflatex is not installed; on Debian: apt-get install texlive-latex-base "
                       "texlive-latex-recommended lmodern")
    with tempfile.TemporaryDirectory(prefix="rob1-tex-") as tmp:
        src = Path(tmp) / "sheet.tex"
        src.write_text(tex, encoding="utf-8")
        for name, data in (files or {}).items():
            (Path(tmp) / name).write_bytes(data)
        cmd = [exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "sheet.tex"]
        try:
            run = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, timeout=timeout,
                                 env={"PATH": "/usr/bin:/bin", "HOME": tmp, "openout_any": "p", **_fixed_date(date)})
        except subprocess.TimeoutExpired:
            raise PdfError(f"pdflatex did not finish in {timeout:g} s") from None
        pdf = Path(tmp) / "sheet.pdf"
        if run.returncode != 0 or not pdf.exists():
            log = (Path(tmp) / "sheet.log")
            tail = log.read_text(errors="replace")[-2000:] if log.exists() else run.stdout[-2000:]
            raise PdfError(f"pdflatex failed:\n{tail}")
        return pdf.read_bytes(), (Path(tmp) / "sheet.log").read_text(errors="replace")
