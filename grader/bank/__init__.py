"""The exercise bank: templates and exams read from YAML, checked, and drawn as variants.

>>> bank = Bank.bundled()
>>> "sample-midterm" in bank.exams
True
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from .schema import TOPICS, Exam, ExamQuestion, PartSpec, Template, parse_exam, parse_template
from .seeds import load_secret, new_secret, student_seed
from .variants import Part, Question, Variant, build_variant, picked_templates, template_variant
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


_HEADER = re.compile(r"^(id|topic|difficulty):[ \t]*(?:\"([^\"\n]*)\"|'([^'\n]*)'|([^\s#'\"][^#\n]*?))[ \t]*(?:#.*)?$",
                     re.MULTILINE)


_PLAIN = re.compile(r"[A-Za-z0-9._-]+")


def _header(text: str) -> dict[str, str]:
    r"""The top-level ``id``, ``topic`` and ``difficulty`` of a YAML file, read by
    pattern (a block mapping's keys start their lines), without parsing the file.

    >>> _header("id: 'x'  # the id\ntitle: T\ntopic: dh\nparts:\n  id: no\n")
    {'id': 'x', 'topic': 'dh'}
    """
    out: dict[str, str] = {}
    for m in _HEADER.finditer(text):
        out.setdefault(m.group(1), next(g for g in m.groups()[1:] if g is not None))
    return out


@dataclass(frozen=True)
class _Indexed:
    path: Path
    id: str | None
    topic: str | None
    difficulty: int | None


class Bank:
    """A folder with ``templates/*.yaml`` and ``exams/*.yaml``.

    Files are read on first use, and only those asked for: a template by id, an exam
    and the templates it draws from, or (:attr:`templates`, :attr:`exams`) all of them,
    which also checks ids are unique. :attr:`errors` collects the files that fail the
    schema when all are read (a bad file does not hide the good ones).
    """

    def __init__(self, root: str | Path):
        self.root = Path(root)
        if not self.root.is_dir():
            raise FileNotFoundError(f"no exercise bank at {self.root}")
        self.errors: list[SchemaError] = []
        self._parsed: dict[Path, Template] = {}

    @classmethod
    def bundled(cls) -> Bank:
        from grader.paths import data_dir

        return cls(data_dir("exercise_bank"))

    def _files(self, sub: str) -> list[Path]:
        folder = self.root / sub
        return sorted(p for p in folder.glob("*.y*ml") if p.suffix in (".yaml", ".yml")) if folder.is_dir() else []

    def _index(self, sub: str) -> list[_Indexed]:
        """Every file of ``templates/`` or ``exams/`` with the id, topic and difficulty its
        text shows (None where the pattern does not find them: the file is then read whole)."""
        cache = self.__dict__.setdefault("_indexes", {})
        if sub not in cache:
            entries = []
            for path in self._files(sub):
                try:
                    head = _header(_read(path))
                except (OSError, SchemaError):
                    head = {}
                level = head.get("difficulty")
                entries.append(_Indexed(path, head.get("id"), head.get("topic"),
                                        int(level) if level is not None and level.isdigit() else None))
            cache[sub] = entries
        return cache[sub]

    def _parse(self, path: Path) -> Template:
        if path not in self._parsed:
            self._parsed[path] = parse_template(_read(path), path)
        return self._parsed[path]

    @cached_property
    def templates(self) -> dict[str, Template]:
        out: dict[str, Template] = {}
        for path in self._files("templates"):
            try:
                t = self._parse(path)
            except SchemaError as exc:
                self.errors.append(exc)
                continue
            if t.id in out:
                self.errors.append(SchemaError(path, 1, "id", f"the id '{t.id}' is already used by {out[t.id].source}"))
                continue
            out[t.id] = t
        return out

    def _lazily(self, sub: str) -> bool:
        """Whether files of ``sub`` may be read one by one: every one shows a plain id (and
        topic) by pattern; else the whole folder is read, and its errors collected."""
        whole = "templates" if sub == "templates" else "exams"
        return whole not in self.__dict__ and all(
            e.id is not None and _PLAIN.fullmatch(e.id) and (e.topic is None or _PLAIN.fullmatch(e.topic))
            for e in self._index(sub))

    def has_template(self, template_id: str) -> bool:
        if self._lazily("templates"):
            return any(e.id == template_id for e in self._index("templates"))
        return template_id in self.templates

    @cached_property
    def exams(self) -> dict[str, Exam]:
        self.templates  # every exam is checked against the whole bank (and its errors, collected once)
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
            if q.template is not None and not self.has_template(q.template):
                raise SchemaError(exam.source, None, f"questions.{i}.template",
                                  f"no template '{q.template}' in {self.root / 'templates'}")
            if q.template is not None:
                self.template(q.template)  # read now: a broken template fails the exam, not its first variant
            if q.params:
                template = self.template(q.template)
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
            return [self.template(question.template)]
        if self._lazily("templates") and all(e.topic is not None for e in self._index("templates")):
            pool = []
            for e in self._index("templates"):
                if e.topic == question.topic:
                    try:
                        pool.append(self._parse(e.path))  # the difficulty as parsed, not as the pattern read it
                    except SchemaError as exc:  # a broken file is left out, as a full load leaves it out
                        if str(exc) not in map(str, self.errors):
                            self.errors.append(exc)
        else:
            pool = list(self.templates.values())
        return sorted((t for t in pool if t.topic == question.topic
                       and (question.difficulty is None or t.difficulty == question.difficulty)), key=lambda t: t.id)

    def template(self, template_id: str) -> Template:
        """The template with this id (its file alone is read, unless all were), or
        :class:`UnknownId`; :class:`SchemaError` when its file is wrong."""
        if self._lazily("templates"):
            paths = [e.path for e in self._index("templates") if e.id == template_id]
            if len(paths) == 1:
                t = self._parse(paths[0])
                if t.id == template_id:
                    return t
        try:
            return self.templates[template_id]
        except KeyError:
            raise UnknownId(self._unknown("template", template_id, self.templates)) from None

    def exam(self, ref: str | Path) -> Exam:
        """An exam by id (its file alone is read, and the templates it draws from), or
        from a file path (checked against this bank's templates); :class:`UnknownId`
        when there is neither."""
        path = Path(ref)
        if path.suffix in (".yaml", ".yml") and path.is_file():
            return self._check_exam(parse_exam(_read(path), path))
        if self._lazily("exams"):
            paths = [e.path for e in self._index("exams") if e.id == str(ref)]
            if len(paths) == 1:
                exam = self._check_exam(parse_exam(_read(paths[0]), paths[0]))
                if exam.id == str(ref):
                    return exam
        try:
            return self.exams[str(ref)]
        except KeyError:
            raise UnknownId(self._unknown("exam", str(ref), self.exams)) from None

    def variant(self, exam: Exam, seed: int, student: str | None = None, render: bool = True) -> Variant:
        """The variant ``seed`` of ``exam``; ``render=False`` for grading (no statements,
        prompts, steps or figures: :func:`~grader.bank.variants.build_question`)."""
        return build_variant(exam, [self.candidates(q) for q in exam.questions], seed, student, render)

    def part_keys(self, exam: Exam, seed: int) -> list[str]:
        """The part keys of variant ``seed`` (``"1.a"``...), without solving it."""
        templates = picked_templates(exam, [self.candidates(q) for q in exam.questions], seed)
        return [f"{n}.{p.key}" for n, t in enumerate(templates, start=1) for p in t.parts]

    def _unknown(self, what: str, name: str, known: dict) -> str:
        import difflib

        close = difflib.get_close_matches(name, list(known), n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else f"; known: {', '.join(sorted(known)) or 'none'}"
        return f"no {what} '{name}' in {self.root}{hint}"
