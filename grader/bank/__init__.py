"""The exercise bank: templates and exams read from YAML, checked, and drawn as variants.

>>> bank = Bank.bundled()
>>> "sample-midterm" in bank.exams
True
"""

from __future__ import annotations

import dataclasses

from functools import cached_property
from pathlib import Path

from .schema import TOPICS, Exam, ExamQuestion, PartSpec, Template, parse_exam, parse_template
from .seeds import load_secret, new_secret, student_seed
from .variants import Part, Question, Variant, build_variant, template_variant
from .yamlsafe import SchemaError

__all__ = [
    "Bank", "Exam", "ExamQuestion", "Part", "PartSpec", "Question", "SchemaError", "TOPICS", "Template",
    "UnknownId", "Variant", "build_variant", "load_secret", "new_secret", "student_seed", "template_variant",
]

MAX_FILE_BYTES = 1_000_000


class UnknownId(KeyError):
    """No template or exam with this id in the bank; the message names the closest ids.

    A KeyError (``bank.templates[id]`` raised one before), with the message as its
    text rather than its quoted repr, and a type of its own so that a KeyError from
    elsewhere (a bug in a solver) is never taken for a mistyped id.

    >>> str(UnknownId("no template 'x' in bank"))
    "no template 'x' in bank"
    """

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


def _read(path: Path) -> str:
    if path.stat().st_size > MAX_FILE_BYTES:
        raise SchemaError(path, None, "", f"the file is larger than {MAX_FILE_BYTES:,} bytes")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise SchemaError(path, None, "", f"the file is not UTF-8 text ({exc.reason} at byte {exc.start})") from None


class Bank:
    """A folder with ``templates/*.yaml`` and ``exams/*.yaml``.

    Files are read on first use; :attr:`errors` collects the ones that fail the
    schema (a bad file does not hide the good ones).
    """

    def __init__(self, root: str | Path):
        self.root = Path(root)
        if not self.root.is_dir():
            raise FileNotFoundError(f"no exercise bank at {self.root}")
        self.errors: list[SchemaError] = []

    @classmethod
    def bundled(cls) -> Bank:
        from grader.paths import data_dir

        return cls(data_dir("exercise_bank"))

    def _files(self, sub: str) -> list[Path]:
        folder = self.root / sub
        return sorted(p for p in folder.glob("*.y*ml") if p.suffix in (".yaml", ".yml")) if folder.is_dir() else []

    @cached_property
    def templates(self) -> dict[str, Template]:
        out: dict[str, Template] = {}
        for path in self._files("templates"):
            try:
                t = parse_template(_read(path), path)
            except SchemaError as exc:
                self.errors.append(exc)
                continue
            if t.id in out:
                self.errors.append(SchemaError(path, 1, "id", f"the id '{t.id}' is already used by {out[t.id].source}"))
                continue
            out[t.id] = t
        return out

    @cached_property
    def exams(self) -> dict[str, Exam]:
        out: dict[str, Exam] = {}
        for path in self._files("exams"):
            try:
                exam = parse_exam(_read(path), path)
                exam = self._check_exam(exam)
            except SchemaError as exc:
                self.errors.append(exc)
                continue
            if exam.id in out:
                self.errors.append(SchemaError(path, 1, "id", f"the id '{exam.id}' is already used by {out[exam.id].source}"))
                continue
            out[exam.id] = exam
        return out

    def _check_exam(self, exam: Exam) -> Exam:
        """The exam with its given parameters checked against its templates (and typed
        like drawn ones), or :class:`SchemaError`."""
        questions = []
        for i, q in enumerate(exam.questions):
            if q.template is not None and q.template not in self.templates:
                raise SchemaError(exam.source, None, f"questions.{i}.template",
                                  f"no template '{q.template}' in {self.root / 'templates'}")
            if q.params:
                template = self.templates[q.template]
                checked = {}
                for name, value in q.params.items():
                    where = f"questions.{i}.params.{name}"
                    try:
                        checked[name] = template.param(name).check(value)
                    except KeyError:
                        known = ", ".join(p.name for p in template.params)
                        raise SchemaError(exam.source, None, where,
                                          f"the template {template.id} has no parameter '{name}'; it has {known}") from None
                    except ValueError as exc:
                        raise SchemaError(exam.source, None, where, str(exc)) from None
                for c in template.constraints:
                    if c.formula.names <= checked.keys() and not c.holds(checked):
                        raise SchemaError(exam.source, None, f"questions.{i}.params",
                                          f"the values given break the constraint '{c.text}' of the template "
                                          f"{template.id}")
                q = dataclasses.replace(q, params=checked)
            questions.append(q)
            if q.topic is not None and not self.candidates(q):
                level = f" of difficulty {q.difficulty}" if q.difficulty else ""
                raise SchemaError(exam.source, None, f"questions.{i}.topic",
                                  f"no template of topic '{q.topic}'{level} in {self.root / 'templates'}")
        return dataclasses.replace(exam, questions=tuple(questions))

    def candidates(self, question: ExamQuestion) -> list[Template]:
        """The templates an exam question may be drawn from, in id order."""
        if question.template is not None:
            return [self.templates[question.template]]
        return sorted((t for t in self.templates.values() if t.topic == question.topic
                       and (question.difficulty is None or t.difficulty == question.difficulty)), key=lambda t: t.id)

    def template(self, template_id: str) -> Template:
        """The template with this id, or :class:`UnknownId`."""
        try:
            return self.templates[template_id]
        except KeyError:
            raise UnknownId(self._unknown("template", template_id, self.templates)) from None

    def exam(self, ref: str | Path) -> Exam:
        """An exam by id, or from a file path (checked against this bank's templates);
        :class:`UnknownId` when there is neither."""
        path = Path(ref)
        if path.suffix in (".yaml", ".yml") and path.is_file():
            return self._check_exam(parse_exam(_read(path), path))
        try:
            return self.exams[str(ref)]
        except KeyError:
            raise UnknownId(self._unknown("exam", str(ref), self.exams)) from None

    def variant(self, exam: Exam, seed: int, student: str | None = None, render: bool = True) -> Variant:
        """The variant ``seed`` of ``exam``; ``render=False`` for grading (no statements,
        prompts, steps or figures: :func:`~grader.bank.variants.build_question`)."""
        return build_variant(exam, [self.candidates(q) for q in exam.questions], seed, student, render)

    def _unknown(self, what: str, name: str, known: dict) -> str:
        import difflib

        close = difflib.get_close_matches(name, list(known), n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else f"; known: {', '.join(sorted(known)) or 'none'}"
        return f"no {what} '{name}' in {self.root}{hint}"
