"""PDF sheets: LaTeX compiled with pdflatex (Debian's texlive), without shell escape,
in a temporary folder, with a time limit."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = ["PdfError", "compile_pdf", "have_pdflatex"]


class PdfError(RuntimeError):
    """pdflatex is missing or failed; the message carries the end of its log."""


def have_pdflatex() -> bool:
    return shutil.which("pdflatex") is not None


def compile_pdf(tex: str, timeout: float = 60.0) -> bytes:
    """The PDF of a LaTeX document (two passes are not needed: sheets have no references)."""
    exe = shutil.which("pdflatex")
    if exe is None:
        raise PdfError("pdflatex is not installed; on Debian: apt-get install texlive-latex-base "
                       "texlive-latex-recommended lmodern")
    with tempfile.TemporaryDirectory(prefix="rob1-tex-") as tmp:
        src = Path(tmp) / "sheet.tex"
        src.write_text(tex, encoding="utf-8")
        cmd = [exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "sheet.tex"]
        try:
            run = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, timeout=timeout,
                                 env={"PATH": "/usr/bin:/bin", "HOME": tmp, "openout_any": "p"})
        except subprocess.TimeoutExpired:
            raise PdfError(f"pdflatex did not finish in {timeout:g} s") from None
        pdf = Path(tmp) / "sheet.pdf"
        if run.returncode != 0 or not pdf.exists():
            log = (Path(tmp) / "sheet.log")
            tail = log.read_text(errors="replace")[-2000:] if log.exists() else run.stdout[-2000:]
            raise PdfError(f"pdflatex failed:\n{tail}")
        return pdf.read_bytes()
