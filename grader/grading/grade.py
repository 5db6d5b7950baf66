"""Grading a submission against its variant, and a batch of them against an exam."""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from grader.answers import Verdict, grade_answer
from grader.bank import Bank, Exam, Variant, build_variant, student_seed

from .submission import Submission, SubmissionError, load_submission

if TYPE_CHECKING:
    from .overrides import Override

__all__ = ["BatchResult", "GradedSubmission", "PartResult", "Problem", "grade_batch", "grade_submission",
           "handed_in", "mixed_variant", "submission_files", "variant_text"]

SUFFIXES = (".yaml", ".yml", ".json")


@dataclass(frozen=True, slots=True)
class PartResult:
    key: str
    answer: str | None
    """what the student wrote, untouched (None: no answer)"""
    verdict: Verdict
    points: float
    earned: float
    expected: Any
    kind: str
    unit: str = ""
    mistake: str | None = None
    """the feedback of the predicted mistake the answer matched, if any"""
    override: Override | None = None
    """the instructor's decision on this part, when one was applied (``earned`` is then its points)"""
    automatic: float | None = None
    """the points the automatic grading gave, when an override replaced them"""

    @property
    def answered(self) -> bool:
        return self.answer is not None and bool(self.answer.strip())

    @property
    def unreadable(self) -> bool:
        """The student wrote something that could not be read (it scores 0)."""
        return self.answered and not self.verdict.readable

    @property
    def right(self) -> bool:
        """Counted as right: the verdict was, or the instructor accepted the answer or gave full points."""
        if self.override is not None:
            return self.override.accept or self.earned >= self.points
        return self.verdict.correct

    def to_dict(self) -> dict:
        """The part as ``rob1 grade --json`` reports it: the answer as typed, points, the
        verdict's fields, and the instructor's decision (with the automatic points)."""
        decision = None if self.override is None else {**self.override.to_dict(), "automatic": self.automatic}
        return {"key": self.key, "answer": self.answer, "points": self.points, "earned": self.earned,
                "mistake": self.mistake, **self.verdict.to_dict(), "override": decision}


@dataclass(frozen=True, slots=True)
class GradedSubmission:
    student: str
    exam: str
    seed: int
    parts: tuple[PartResult, ...]
    path: Path | None = None
    notes: tuple[str, ...] = ()
    claimed_variant: bool = False
    """the file gave a variant number (and, with a secret, it was the student's own)"""
    submission: Submission | None = field(default=None, repr=False, compare=False)
    """what was graded, answers exactly as typed (kept so that a run can be stored and regraded)"""

    @property
    def total(self) -> float:
        return round(sum(p.earned for p in self.parts), 4)

    @property
    def max_points(self) -> float:
        return round(sum(p.points for p in self.parts), 4)

    @property
    def percent(self) -> float:
        return round(100.0 * self.total / self.max_points, 2) if self.max_points else 0.0

    def to_dict(self) -> dict:
        """The graded submission as ``rob1 grade --json`` reports it."""
        return {"student": self.student, "variant": self.seed, "file": None if self.path is None else str(self.path),
                "total": self.total, "max": self.max_points, "percent": self.percent,
                "parts": [p.to_dict() for p in self.parts]}


@dataclass(frozen=True)
class Problem:
    path: Path | None
    message: str
    student: str | None = None
    mismatch: bool = False
    """the file's variant is not its student's under the exam secret"""

    def __str__(self) -> str:
        who = f" ({self.student})" if self.student else ""
        return f"{self.path or '<submission>'}{who}: {self.message}"

    def to_dict(self) -> dict:
        """``{"file", "student", "message"}``; the file is null for a problem of the whole
        batch (such as a secret that fits no submission)."""
        return {"file": None if self.path is None else str(self.path), "student": self.student,
                "message": self.message}


@dataclass
class BatchResult:
    graded: list[GradedSubmission] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)
    variants: dict[str, int] = field(default_factory=dict)
    """how the variants were had: ``from_keys`` (the manifest's answer keys), ``built``
    (solved from the bank), ``questions_solved`` (questions of keyed variants solved
    again, their template having changed)"""


def answer_options(part, decimal_comma: bool = False) -> dict:
    """What the answer kind needs to know of a part: its options, its unit, and whether
    the class writes decimal commas."""
    return {**(part.options or {}), "unit": part.unit, "decimal_comma": decimal_comma}


def grade_part(part, text: str | None, decimal_comma: bool = False) -> tuple[Verdict, str | None]:
    """The verdict on one answer, and the predicted mistake it matches (if it is wrong
    in a way the template foresaw, its feedback is added to the message).

    An answer that is not the key but one of the part's alternative answers (the other
    standard reading of its prompt, ``alternatives:``) is right with that alternative's
    share of the points, and its feedback says which reading it took:
    ``Right, taking the torque gravity exerts on the link: ...``. Alternatives are
    tried before the predicted mistakes.
    """
    if text is None or not text.strip():
        return Verdict(False, 0.0, "No answer.", None, None, readable=False), None
    options = answer_options(part, decimal_comma)
    verdict = grade_answer(part.kind, part.expected, text, **options)
    if verdict.correct or not verdict.readable:
        return verdict, None
    for other, feedback, score in getattr(part, "alternatives", ()):
        accepted = grade_answer(part.kind, other, text, **options)
        if accepted.correct:
            return alternative_verdict(accepted, feedback, score), None
    for wrong, feedback in part.mistakes:
        if grade_answer(part.kind, wrong, text, **options).correct:
            return replace(verdict, message=f"{verdict.message} {feedback}"), feedback
    return verdict, None


def alternative_verdict(accepted: Verdict, feedback: str, score: float) -> Verdict:
    """The verdict on an answer that matches an alternative answer of its part: right
    (full credit at ``score`` 1, else that share of the points), with the feedback.

    >>> alternative_verdict(Verdict(True, 1.0, "Correct."), "taking the other sign.", 1.0).message
    'Right, taking the other sign.'
    >>> v = alternative_verdict(Verdict(True, 1.0, "Correct."), "with the rotor left out.", 0.5)
    >>> v.correct, v.score, v.message
    (False, 0.5, 'Partly right (50% of the points), with the rotor left out.')
    """
    score = float(score)
    if score >= 1:
        return replace(accepted, correct=True, score=1.0, message=f"Right, {feedback.strip()}")
    return replace(accepted, correct=False, score=score,
                   message=f"Partly right ({score:.0%} of the points), {feedback.strip()}")


def carried_forward(question, part, earlier: Verdict | None, text: str | None,
                    decimal_comma: bool = False) -> Verdict | None:
    """The verdict on ``part`` with the student's (wrong) answer to the earlier part it
    builds on carried forward, when that makes the answer right; else None."""
    if part.carry is None or earlier is None or earlier.correct or not earlier.readable or earlier.value is None:
        return None
    if text is None or not text.strip():
        return None
    source_key, source_answer, credit = part.carry
    from grader.bank.solve import solve

    try:
        solved = solve(question.template, question.params, given={source_answer: earlier.value}, steps=False)
        expected = solved.answers[part.label]
        verdict = grade_answer(part.kind, expected, text, **answer_options(part, decimal_comma))
    except (ValueError, ArithmeticError, KeyError):
        return None  # the student's earlier value leads nowhere: no carry
    if not verdict.correct:
        return None
    share = "full credit" if credit >= 1 else f"{credit:.0%} of the points"
    return replace(verdict, correct=credit >= 1, score=credit,
                   message=f"Right with your answer to {source_key} carried forward ({share}).")


def grade_submission(submission: Submission, variant: Variant) -> GradedSubmission:
    """Grade every part of ``variant`` from the answers in ``submission``.

    A part with no answer (absent or blank) scores 0. Answer keys that the variant does
    not have, and parts the submission leaves out entirely, are noted.
    """
    keys = [p.key for p in variant.parts]
    notes = list(submission.notes)
    unknown = [k for k in submission.answers if k not in keys]
    if unknown:
        notes.append(f"unknown part key(s) {', '.join(unknown)}: not graded (the keys are {', '.join(keys)})")
    absent = [k for k in keys if k not in submission.answers]
    if absent:
        notes.append(f"no entry for {', '.join(absent)} (counted as unanswered)")
    results = []
    verdicts: dict[str, Verdict] = {}
    for question, part in ((q, p) for q in variant.questions for p in q.parts):
        text = submission.answers.get(part.key)
        verdict, mistake = grade_part(part, text, variant.decimal_comma)
        if not verdict.correct and part.carry is not None:
            carried = carried_forward(question, part, verdicts.get(part.carry[0]), text, variant.decimal_comma)
            if carried is not None and carried.score > verdict.score:  # never below a partial alternative
                verdict, mistake = carried, None
        verdicts[part.key] = verdict
        if text is not None and text.strip() and not verdict.readable:
            notes.append(f"{part.key}: the answer could not be read: {verdict.message}")
        earned = round(part.points * verdict.score, 4)
        results.append(PartResult(part.key, text, verdict, part.points, earned, part.expected, part.kind, part.unit,
                                  mistake))
    return GradedSubmission(submission.student, variant.exam_id, variant.seed, tuple(results), submission.path,
                            tuple(notes), submission.variant is not None, submission)


def submission_files(paths: Iterable[str | Path]) -> list[Path]:
    """The submission files among ``paths``: files as given, folders searched recursively.

    Everything in a folder with a submission suffix that is not itself a folder is
    returned, links, pipes and devices included, and every link to a folder (which the
    search does not enter), so that each is reported (and none is passed over in
    silence, or followed out of the folder: :func:`~.submission.load_submission`).
    """
    found: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found.extend(sorted(f for f in p.rglob("*")
                                if (f.suffix.lower() in SUFFIXES and not (f.is_dir() and not f.is_symlink()))
                                or (f.is_symlink() and f.is_dir())))
        else:
            found.append(p)
    return found


def variant_text(graded: GradedSubmission) -> str:
    """The variant a gradebook or a feedback file names: the seed, or for a submission
    whose questions come from several variants, each question's (``1:seed 2:seed``).

    >>> variant_text(GradedSubmission("s1", "e", 42, ()))
    '42'
    """
    mixed = graded.submission.questions if graded.submission is not None else ()
    if not mixed or all(s == graded.seed for _, s in mixed):
        return str(graded.seed)
    seeds = dict(mixed)
    numbers = sorted({int(p.key.split(".")[0]) for p in graded.parts if p.key.split(".")[0].isdigit()} | set(seeds))
    return " ".join(f"{n}:{seeds.get(n, graded.seed)}" for n in numbers)


def handed_in(graded: GradedSubmission) -> float:
    """When a submission was handed in, which decides between two of one student (the
    newest is graded): the time the file gives (``submitted:``, as an LMS export
    writes it), else the file's modification time; 0 when neither is known."""
    if graded.submission is not None and graded.submission.submitted is not None:
        return graded.submission.submitted
    try:
        return graded.path.stat().st_mtime if graded.path is not None else 0.0
    except OSError:
        return 0.0


def _when_text(graded: GradedSubmission) -> str:
    import datetime as dt

    said = graded.submission is not None and graded.submission.submitted is not None
    try:
        when = dt.datetime.fromtimestamp(handed_in(graded), dt.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    except (ValueError, OverflowError, OSError):  # a modification time no calendar shows
        when = f"at {handed_in(graded):.0f} s since 1970"
    return f"{'submitted' if said else 'modified'} {when}"


def _newest_by_student(graded: list[GradedSubmission]) -> tuple[dict[str, GradedSubmission],
                                                                  dict[str, list[GradedSubmission]]]:
    """The submission graded for each student (the newest, :func:`handed_in`; of two
    equally new, the later path, then the later in the batch: the later row of one
    LMS report), and the others of students who have several."""
    by: dict[str, list[tuple[int, GradedSubmission]]] = {}
    for i, g in enumerate(graded):
        by.setdefault(g.student, []).append((i, g))
    chosen, others = {}, {}
    for student, numbered in by.items():
        if len(numbered) == 1:  # the usual case: nothing to decide, no file to stat
            chosen[student] = numbered[0][1]
            continue
        best = max(numbered, key=lambda ig: (handed_in(ig[1]), str(ig[1].path), ig[0]))[1]
        chosen[student] = best
        others[student] = [g for _, g in numbered if g is not best]
    return chosen, others


class _Variants:
    """The variants of one exam by seed, for grading: from the answer keys the manifest
    recorded at generation when it has them (:mod:`grader.bank.keys`), else built from
    the bank (without what only sheets show). The last few are kept: students who share
    an anonymous variant build it once, and a class of thousands is never all in memory."""

    KEEP = 64

    def __init__(self, bank: Bank, exam: Exam, keys: dict[int, dict] | None = None):
        self.bank, self.exam, self.keys = bank, exam, keys or {}
        self.candidates = [bank.candidates(q) for q in exam.questions]
        self.cache: dict[int, Variant] = {}
        self.keyed = self.built = self.solved = 0
        """variants from keys, variants built from the bank, questions of keyed variants solved again"""

    def get(self, seed: int, student: str | None) -> Variant:
        variant = self.cache.pop(seed, None) or self._make(seed)
        self.cache[seed] = variant  # most recent last
        if len(self.cache) > self.KEEP:
            del self.cache[next(iter(self.cache))]
        return variant

    def _make(self, seed: int) -> Variant:
        entry = self.keys.get(seed)
        if entry is not None:
            from grader.bank.keys import keyed_variant

            try:
                variant, solved = keyed_variant(self.exam, entry, self.candidates)
            except (ValueError, KeyError, TypeError, IndexError):
                pass  # an entry that does not fit the exam: the bank decides
            else:
                self.keyed += 1
                self.solved += solved
                return variant
        self.built += 1
        return build_variant(self.exam, self.candidates, seed, None, render=False)

    def counts(self) -> dict[str, int]:
        return {"from_keys": self.keyed, "built": self.built, "questions_solved": self.solved}


def mixed_variant(variant_of: Callable[[int], Variant], seed: int, questions: Iterable[tuple[int, int]]) -> Variant:
    """The variant a submission answered: ``seed``'s, with each question of ``questions``
    (question number, seed) taken from that seed's variant instead (an LMS quiz that
    drew each exam question from its own category). ``variant_of`` gives a variant by
    seed.

    >>> from grader.bank import Bank
    >>> bank = Bank.bundled()
    >>> def of(seed): return bank.variant(bank.exam("sample-midterm"), seed, render=False)
    >>> v = mixed_variant(of, 1, [(2, 7)])
    >>> v.seed, [v.questions[i].params == of(s).questions[i].params for i, s in enumerate([1, 7, 1, 1, 1, 1])]
    (1, [True, True, True, True, True, True])
    """
    base = variant_of(seed)
    swap = dict(questions)
    if not swap or all(s == seed for s in swap.values()):
        return base
    chosen = []
    for q in base.questions:
        other = swap.get(q.number, seed)
        chosen.append(q if other == seed else next(x for x in variant_of(other).questions if x.number == q.number))
    return replace(base, questions=tuple(chosen))


class VariantMismatch(SubmissionError):
    """A submission's variant is not the one the exam secret gives its student."""


def _seed_for(sub: Submission, exam: Exam, secret: bytes | None) -> int:
    if secret is not None:
        own = student_seed(secret, exam.id, sub.student)
        if sub.variant is not None and sub.variant != own:
            raise VariantMismatch(
                f"the variant {sub.variant} is not the one of student '{sub.student}' under this exam's secret; "
                "check the student id, or that --secret-file is the secret the sheets were generated with"
            )
        return own
    if sub.variant is None:
        raise SubmissionError("no variant number in the file, and no exam secret (--secret-file) to derive it")
    return sub.variant


def _grade_one(item: Path | Submission, exam: Exam, variants: _Variants, secret: bytes | None,
               roster: Collection[str] | None = None) -> GradedSubmission | Problem:
    student = None
    path = item.path if isinstance(item, Submission) else item
    try:
        sub = item if isinstance(item, Submission) else load_submission(item)  # read already (an LMS report's row)
        student = sub.student
        if sub.exam != exam.id:
            raise SubmissionError(f"this submission is for exam '{sub.exam}', not '{exam.id}'")
        if roster is not None and sub.student not in roster:  # before any work on a variant nobody was given
            return Problem(path, f"student '{sub.student}' is not on this exam's roster (manifest.json); check the "
                           "id: the file was not graded", sub.student)
        seed = _seed_for(sub, exam, secret)
        if sub.questions:
            return grade_submission(sub, mixed_variant(lambda s: variants.get(s, sub.student), seed, sub.questions))
        return grade_submission(sub, variants.get(seed, sub.student))
    except VariantMismatch as exc:
        return Problem(path, str(exc), student, mismatch=True)
    except SubmissionError as exc:
        return Problem(path, str(exc), student)
    except Exception as exc:  # noqa: BLE001 -- a bug must not stop the batch; it is reported with the file
        return Problem(path, f"internal error while grading ({type(exc).__name__}: {exc})", student)


@dataclass
class _Batch:
    exam: Exam
    variants: _Variants
    secret: bytes | None
    roster: Collection[str] | None


def _grade_item(batch: _Batch, item: Path | Submission) -> tuple[GradedSubmission | Problem, dict[str, int]]:
    before = batch.variants.counts()
    outcome = _grade_one(item, batch.exam, batch.variants, batch.secret, batch.roster)
    return outcome, {k: v - before[k] for k, v in batch.variants.counts().items()}


def grade_batch(bank: Bank, exam: Exam, files: Iterable[str | Path], secret: bytes | None = None, *,
                jobs: int | None = 1, progress: Callable[[int, int], None] | None = None,
                roster: Collection[str] | None = None, keys: dict[int, dict] | None = None,
                submissions: Iterable[Submission] = ()) -> BatchResult:
    """Grade every file; a bad file becomes a :class:`Problem` and never stops the batch.

    ``submissions`` read already (the attempts of an LMS's responses report,
    :mod:`.lms`) are graded after the files, in their order, as files are.

    With ``roster`` (the students of the generated exam), a student not on it is a
    problem and is not graded: a mistyped id would otherwise get a variant nobody was
    given. ``keys``: the manifest's entries by seed (:func:`grader.bank.keys.manifest_keys`),
    whose recorded answer keys are graded against instead of solving each variant again.

    ``jobs`` worker processes grade (None: the first files are graded here, and timed,
    and the rest go to one worker per core when that pays: :func:`grader.pool.ordered_map`),
    forked once with the bank, exam and keys loaded. The result does not depend on
    ``jobs``: files are taken in sorted order, results come back in that order, and when
    a student has several files the newest is graded and the others are reported
    (:func:`handed_in`).
    """
    from grader.pool import no_cycle_collection, ordered_map

    paths: list[Path | Submission] = [*sorted(Path(f) for f in files), *submissions]
    outcomes: list[GradedSubmission | Problem] = []
    batch = _Batch(exam, _Variants(bank, exam, keys), secret, roster)
    counts = dict.fromkeys(batch.variants.counts(), 0)

    def take(results) -> None:
        for outcome, made in results:
            outcomes.append(outcome)
            for k, v in made.items():
                counts[k] += v
            if progress:
                progress(len(outcomes), len(paths))

    with no_cycle_collection():
        take(ordered_map(_grade_item, paths, state=batch, jobs=jobs))
    result = BatchResult(variants=counts)
    chosen, others = _newest_by_student([o for o in outcomes if isinstance(o, GradedSubmission)])
    for outcome in outcomes:
        if isinstance(outcome, Problem):
            result.problems.append(outcome)
        elif outcome.student in others and outcome is not chosen[outcome.student]:
            kept = chosen[outcome.student]
            result.problems.append(Problem(
                outcome.path, f"student '{outcome.student}' has {len(others[outcome.student]) + 1} submissions; the "
                f"newest was graded ({kept.path}, {_when_text(kept)}), not this one ({_when_text(outcome)})",
                outcome.student))
        else:
            result.graded.append(outcome)
            result.problems.extend(Problem(outcome.path, note, outcome.student) for note in outcome.notes)
    result.graded.sort(key=lambda g: g.student)
    mismatched = sum(p.mismatch for p in result.problems)
    if secret is not None and mismatched >= 2 and not any(g.claimed_variant for g in result.graded):
        result.problems.insert(0, Problem(None, f"none of the {mismatched} variant numbers in the submissions belongs "
                                          "to its student under this secret: --secret-file is probably not the "
                                          "secret these sheets were generated with"))
    return result
