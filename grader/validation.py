"""Validation of a bank: every template checked on many sampled variants.

For each template: it loads (schema, solver, statement), and on ``samples`` seeds its
statement and prompts render with no undefined name, every answer is finite and
within its part's declared ``range``, the solver's own checks pass, every variant is
fair (no predicted mistake grades as right, no declared degeneracy holds: the draw
redraws such variants, and a variant that slips through is a problem), and the
samples vary (not one variant repeated). How often the draw had to redraw, and why,
is reported too. For each exam: its templates exist and a variant builds and renders.

Warnings (which never fail a bank): a predicted mistake that equals the key, or an
alternative answer, in a large share of the draws (:data:`REDRAW_SHARE`: the draw
redraws those, but the parameters then do not make the mistake matter), and the
statements with two readings of :mod:`grader.bank.readings` (a sign, a frame or an
angle unit left unstated; an alternative answer equal to the key).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from grader.bank import Bank
from grader.bank.schema import Template
from grader.bank.readings import reading_warnings
from grader.bank.variants import template_variant
from grader.render.figures import check_figure

__all__ = ["REDRAW_SHARE", "TemplateReport", "ValidationReport", "mistake_share_warnings", "validate_bank",
           "validate_banks", "validate_template"]


REDRAW_SHARE = 0.05
"""A predicted mistake that equals the key (or an alternative answer) in this share of
the draws, or more, is warned about: the parameters do not make it matter."""


@dataclass
class TemplateReport:
    id: str
    source: str
    samples: int = 0
    distinct: int = 0
    problems: list[str] = field(default_factory=list)
    redraws: Counter = field(default_factory=Counter)
    """why draws were rejected as unfair, with how many times"""
    warnings: list[str] = field(default_factory=list)
    """what a student may read two ways, or a mistake the parameters rarely tell apart
    (never a problem: the bank stays valid)"""

    @property
    def ok(self) -> bool:
        return not self.problems


@dataclass
class ValidationReport:
    templates: list[TemplateReport] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    """files that failed the schema, and exam problems"""

    @property
    def ok(self) -> bool:
        return not self.errors and all(t.ok for t in self.templates)

    @property
    def warnings(self) -> int:
        return sum(len(t.warnings) for t in self.templates)

    def to_dict(self) -> dict[str, Any]:
        return {
            "ok": self.ok, "errors": self.errors, "warnings": self.warnings,
            "templates": [{"id": t.id, "source": t.source, "samples": t.samples, "distinct": t.distinct,
                           "ok": t.ok, "problems": t.problems, "warnings": t.warnings,
                           "redraws": sum(t.redraws.values()),
                           "redraw_reasons": dict(t.redraws)} for t in self.templates],
        }


def finite_answer(value: Any) -> bool:
    """Whether an expected answer is finite (numbers, arrays, sympy objects, lists)."""
    if isinstance(value, (bool, str)) or value is None:
        return value is not None
    if isinstance(value, (int, float)):
        return math.isfinite(value)
    if hasattr(value, "free_symbols"):  # a sympy expression or matrix: no infinity or nan in it
        import sympy as sp

        return not value.has(sp.zoo, sp.nan, sp.oo, -sp.oo)
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return all(finite_answer(v) for v in value) if isinstance(value, (list, tuple)) else True
    return bool(np.all(np.isfinite(arr)))


def _fingerprint(params: dict[str, Any]) -> tuple:
    return tuple(sorted((k, repr(v)) for k, v in params.items()))


def validate_template(template: Template, samples: int = 200) -> TemplateReport:
    report = TemplateReport(template.id, str(template.source or ""))
    seen = set()
    first_error: dict[str, int] = {}
    drawn, seeds = [], []
    for seed in range(samples):
        try:
            q = template_variant(template, seed)
        except Exception as exc:  # noqa: BLE001 -- any failure of a sample is a finding
            key = f"{type(exc).__name__}: {exc}"
            first_error.setdefault(key, seed)
            continue
        drawn.append(q)
        seeds.append(seed)
        report.samples += 1
        seen.add(_fingerprint(q.params))
        for part, spec in zip(q.parts, template.parts):
            if not finite_answer(part.expected):
                first_error.setdefault(f"part {part.label}: the answer is not finite ({part.expected!r})", seed)
            elif spec.range is not None:
                values = np.asarray(part.expected, dtype=float).reshape(-1)
                lo, hi = spec.range
                if values.size and (values.min() < lo or values.max() > hi):
                    first_error.setdefault(f"part {part.label}: an answer is outside its declared range "
                                           f"[{lo:g}, {hi:g}]", seed)
        for name, ok in (q.checks or {}).items():
            if not ok:
                first_error.setdefault(f"the check '{name}' fails", seed)
        for reason in q.unfair:
            first_error.setdefault(f"an unfair variant: {reason}", seed)
        for fig in q.figures:
            try:
                check_figure(fig.kind, fig.data)
            except ValueError as exc:
                first_error.setdefault(f"figure '{fig.name}': {exc}", seed)
        report.redraws.update(r for draw in q.redraws for r in draw.split("; "))
    for message, seed in first_error.items():
        report.problems.append(f"{message} (first at seed {seed})")
    report.distinct = len(seen)
    report.warnings += mistake_share_warnings(report)
    try:
        report.warnings += reading_warnings(template, drawn, seeds)
    except Exception as exc:  # noqa: BLE001 -- a check that cannot run is a finding, not a crash
        report.problems.append(f"the readings of its prompts could not be checked: {type(exc).__name__}: {exc}")

    varied_params = [p for p in template.params if p.form not in ("value", "derived")]
    if varied_params and report.samples >= 20 and report.distinct < min(10, report.samples // 4):
        report.problems.append(f"only {report.distinct} distinct variants in {report.samples} samples; widen the "
                               "parameter ranges")
    return report


def mistake_share_warnings(report: TemplateReport, share: float = REDRAW_SHARE) -> list[str]:
    """A warning for each predicted mistake that equals the key (or an alternative
    answer) in ``share`` of the draws or more: the draw redraws those variants, so no
    student is marked right for the mistake, but the parameters do not make it matter
    (the helix whose rise is small beside its radius, a length forgetting the rise).

    >>> r = TemplateReport("t", "t.yaml", samples=80, redraws=Counter({"part a: predicted mistake 1 (L_flat) "
    ...                                                                "equals the key": 20}))
    >>> mistake_share_warnings(r)[0][:60]
    'part a: predicted mistake 1 (L_flat) equals the key in 20 of'
    """
    total = report.samples + sum(report.redraws.values())
    out = []
    for reason, count in report.redraws.most_common():
        if "predicted mistake" in reason and total and count / total >= share:
            out.append(f"{reason} in {count} of {total} draws ({count / total:.0%}), which were drawn again: the "
                       "parameters do not make the mistake matter; change the ranges (or tighten the part's "
                       "tolerance) so that it differs from the key in every draw")
    return out


def _validate_one(job: tuple[dict[str, Template], int], template_id: str) -> TemplateReport:
    templates, samples = job
    return validate_template(templates[template_id], samples)


def validate_bank(bank: Bank, samples: int = 200,
                  progress: Callable[[int, int], None] | None = None,
                  only: Sequence[str] = (), jobs: int | None = None) -> ValidationReport:
    """Validate every template and exam of ``bank`` (with ``only``: those templates, no
    exams). ``jobs`` worker processes share the templates (None: one per core when the
    first ones show it pays, :func:`grader.pool.ordered_map`); the report is the same."""
    from grader.pool import ordered_map

    report = ValidationReport()
    templates = bank.templates
    exams = {} if only else bank.exams
    report.errors.extend(str(e) for e in bank.errors)
    ids = sorted(t.id for t in templates.values() if not only or t.id in only)
    for i, result in enumerate(ordered_map(_validate_one, ids, state=(templates, samples), jobs=jobs, chunk=1)):
        report.templates.append(result)
        if progress:
            progress(i + 1, len(ids))
    from grader.render import render_key, render_sheet

    for exam in exams.values():
        try:
            v = bank.variant(exam, 1)
            for q in v.questions:
                for reason in q.unfair:
                    report.errors.append(f"{exam.source}: exam {exam.id}, question {q.number} "
                                         f"({q.template.id}): an unfair variant: {reason}")
            render_sheet(v, "2000-01-01")
            render_key(v, "2000-01-01")
        except Exception as exc:  # noqa: BLE001
            report.errors.append(f"{exam.source}: exam {exam.id} does not build or render: {type(exc).__name__}: {exc}")
    return report


def validate_banks(banks: Sequence[Bank], samples: int = 200,
                   progress: Callable[[Bank], Callable[[int, int], None] | None] | None = None,
                   only: Sequence[str] = (), jobs: int | None = None) -> ValidationReport:
    """Validate several banks as one (``rob1 validate A B``): each as :func:`validate_bank`
    does, and a template id found in two of them is an error, since a class drawing
    from both could not tell them apart. ``progress(bank)`` gives the progress callback
    of each bank's validation."""
    report = ValidationReport()
    for bank in banks:
        part = validate_bank(bank, samples, progress=progress(bank) if progress else None, only=only, jobs=jobs)
        report.templates += part.templates
        report.errors += part.errors
    ids: dict[str, str] = {}
    for t in report.templates:
        if t.id in ids:
            report.errors.append(f"{t.source}: the id '{t.id}' is also used by {ids[t.id]}")
        ids[t.id] = t.source
    return report
