"""The ``rob1`` command: thin wiring of the library, and presentation.

Every command parses its arguments, makes one call into the library (most of them in
:mod:`grader.workflow`), presents the result, and turns the library's exceptions into
one clean message. Exit codes (DESIGN.md, contract 5): 0 success; 1 the work ran but
found problems; 2 usage errors (bad flags, missing files, unknown ids). Any other
exception is a bug of rob1: it is reported as an internal error, with its traceback,
and exits 1.

Heavy modules (numpy, sympy, jinja2, the bank) are imported inside the commands, so
``rob1 --help`` starts at once.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

app = typer.Typer(
    name="rob1",
    help="Exercise generator, reference solvers and autograder for Robotics 1.\n\n"
    "Quick start: rob1 generate sample-midterm --variants 3 --out midterm",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # plain click help: rich would add ~90 ms to every start
    context_settings={"help_option_names": ["-h", "--help"]},
)

JsonOpt = Annotated[bool, typer.Option("--json", help="Print the result as JSON (for scripts).")]
BankOpt = Annotated[
    Optional[Path],
    typer.Option("--bank", envvar="ROB1_BANK", help="Exercise bank folder (default: the bundled bank).",
                 show_default=False),
]


class UsageError(Exception):
    """Raised by commands for exit code 2."""


def _bank(path: Path | None):
    from grader.bank import Bank

    try:
        return Bank(path) if path else Bank.bundled()
    except FileNotFoundError as exc:
        raise UsageError(str(exc)) from None


def _fail(code: int, message: str) -> typer.Exit:
    from grader.output import error

    error(message)
    return typer.Exit(code)


def _run(fn, *args, **kwargs):
    """Call a command body, mapping expected failures to exit codes."""
    from grader.bank import SchemaError, UnknownId
    from grader.workflow import InputError

    try:
        return fn(*args, **kwargs)
    except (UsageError, InputError, UnknownId) as exc:
        raise _fail(2, str(exc)) from None
    except SchemaError as exc:
        raise _fail(1, str(exc)) from None
    except (typer.Exit, typer.Abort, typer.TyperException):  # exit codes and messages already decided
        raise
    except BrokenPipeError:  # the reader went away (rob1 ... | head): not a bug; main() ends quietly
        raise
    except Exception as exc:  # noqa: BLE001 -- a bug: say so, never as a usage error
        import traceback

        traceback.print_exc()
        raise _fail(1, f"internal error ({type(exc).__name__}: {exc}); this is a bug in rob1, please report it "
                       "with the command that raised it") from None


def _report_bank_errors(bank) -> None:
    from grader.output import warn

    for err in bank.errors:
        warn(f"skipped: {err}")


# -- list ----------------------------------------------------------------------------

@app.command("list")
def list_templates(
    topic: Annotated[Optional[str], typer.Option(help="Only templates of this topic.")] = None,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """List the templates of the bank by topic, with their parameters.

    Example: rob1 list --topic encoders
    """
    _run(_list, topic, bank, json_)


def _list(topic, bank_path, json_):
    from grader.output import emit_json, table
    from grader.render.data import template_data
    from grader.workflow import templates_of

    bank = _bank(bank_path)
    templates = templates_of(bank, topic)
    _report_bank_errors(bank)
    if json_:
        emit_json([template_data(t) for t in templates])
    else:
        table(["topic", "section", "id", "title", "parts", "parameters"],
              [(t.topic, t.section, t.id, t.title, len(t.parts), ", ".join(p.name for p in t.params))
               for t in templates], title=f"{len(templates)} templates in {bank.root}")
    if bank.errors:
        raise typer.Exit(1)


# -- solve ---------------------------------------------------------------------------

@app.command()
def solve(
    template: Annotated[str, typer.Argument(help="Template id (see rob1 list).")],
    set_: Annotated[list[str], typer.Option("--set", help="Fix a parameter: --set name=value (repeatable).")] = [],
    seed: Annotated[int, typer.Option(help="Seed for the parameters not fixed with --set.")] = 0,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Solve one template: its parameters, every answer, and the worked steps.

    Example: rob1 solve absolute-encoder-reduction --set bits=12 --set eta=100 --set L=0.5
    """
    _run(_solve, template, set_, seed, bank, json_)


def _parse_sets(items: list[str]) -> dict[str, str]:
    """``--set name=value`` options as {name: value text}."""
    fixed = {}
    for item in items:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise UsageError(f"--set expects name=value, got {item!r}")
        fixed[name] = value.strip()
    return fixed


def _solve(template_id, sets, seed, bank_path, json_):
    from grader.output import emit_json, table
    from grader.render import expected_plain
    from grader.render.data import question_data
    from grader.render.terminal import markdown_to_text, worked_steps
    from grader.workflow import solve_template

    from grader.output import warn

    fixed = _parse_sets(sets)
    q = solve_template(_bank(bank_path), template_id, seed, fixed)
    for reason in q.unfair:  # given data the draw could not redraw
        warn(f"this variant does not test what it should: {reason}")
    if json_:
        emit_json(question_data(q, seed))
        return
    print(f"{q.template.title}  [{q.template.id}, seed {seed}]\n")
    print(markdown_to_text(q.statement) + "\n")
    table(["parameter", "value"], [(k, v) for k, v in q.params.items()])
    print()
    table(["part", "answer", "question"], [(p.label, expected_plain(p.kind, p.expected, p.unit, p.options),
                                            markdown_to_text(p.prompt))
                                           for p in q.parts], title="Answers")
    print("\nWorked solution")
    for line in worked_steps(q.steps):
        print(line)


# -- generate ------------------------------------------------------------------------

@app.command()
def generate(
    exam: Annotated[str, typer.Argument(help="Exam id in the bank, or the path of an exam .yaml file.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Output folder (must not exist, unless --force).")],
    variants: Annotated[Optional[int], typer.Option(help="Number of anonymous variants.", min=1, max=10000)] = None,
    roster: Annotated[Optional[Path], typer.Option(help="CSV roster with a 'student' column (and 'name').")] = None,
    secret_file: Annotated[Optional[Path], typer.Option(
        help="Exam secret; created if the file does not exist. Default: OUT/exam.secret.")] = None,
    date: Annotated[Optional[str], typer.Option(help="Date printed on the sheets (default: today).")] = None,
    force: Annotated[bool, typer.Option(help="Replace the sheets, keys and submissions an earlier generation wrote in "
                                             "this folder (files rob1 did not write, or that were changed since, are "
                                             "never deleted).")] = False,
    format_: Annotated[str, typer.Option("--format", "-f",
                                         help="Sheet formats, comma-separated: md, tex, pdf (pdf needs pdflatex).")] = "md",
    jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", help="Worker processes (default: one per core when the "
                                                "class is large enough for them to pay). The files are the same.",
                                                min=1, max=256)] = None,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Generate exam variants: sheets, answer keys, blank submissions and a manifest
    (which also records the answer keys rob1 grade reads).

    Part points are whole or half points that add up to each question's points and
    the exam's total; grading uses the same. Each worked step of a key shows its
    formula, then = or => and the numbers (docs/keys.md).

    Example: rob1 generate sample-midterm --roster class.csv --out midterm --format md,pdf
    """
    _run(_generate, exam, out, variants, roster, secret_file, date, force, format_, bank, json_, jobs)


def _generate(exam_ref, out, n_variants, roster, secret_file, date, force, format_, bank_path, json_, jobs=None):
    from grader.output import Progress, emit_json
    from grader.render.folder import SHEET_FORMATS, FolderNotEmpty
    from grader.workflow import InputError, generate_exam

    if (n_variants is None) == (roster is None):
        raise UsageError("give either --variants N or --roster FILE")
    formats = [f.strip() for f in format_.split(",") if f.strip()]
    if not formats or any(f not in SHEET_FORMATS for f in formats):
        raise UsageError(f"--format takes md, tex and/or pdf, comma-separated; got {format_!r}")
    try:
        generated = generate_exam(_bank(bank_path), exam_ref, out, roster=roster, variants=n_variants,
                                  secret_file=secret_file, date=date, force=force, formats=formats,
                                  progress=Progress("generating"), jobs=jobs)
    except InputError as exc:
        if isinstance(exc.__cause__, FolderNotEmpty):
            raise UsageError(f"{out} exists and is not empty; choose another --out or add --force") from None
        raise
    if json_:
        emit_json(generated.to_dict())
        return
    print(f"{len(generated.variants)} variants of {generated.exam.id} written to {out}/ (sheets/, keys/, submissions/, "
          "manifest.json)")
    new = " (new: keep it private, grading needs it)" if generated.secret_created else ""
    print(f"exam secret: {generated.secret_file}{new}")
    from grader.output import warn

    for line in generated.unfair[:10]:
        warn(f"does not test what it should: {line} (the exam fixes its data; change them)")
    if generated.kept:
        shown = ", ".join(generated.kept[:5]) + (f" and {len(generated.kept) - 5} more" if len(generated.kept) > 5 else "")
        warn(f"kept {len(generated.kept)} file(s) --force did not write or that were changed since: {shown}")


# -- grade ---------------------------------------------------------------------------

OverridesOpt = Annotated[Optional[Path], typer.Option(
    "--overrides", help="Instructor decisions (YAML: a list of student, part, points or accept: true, note) "
                        "applied to the grades; see the README.", show_default=False)]


@app.command()
def grade(
    exam: Annotated[str, typer.Argument(help="Exam id in the bank, or the path of an exam .yaml file.")],
    paths: Annotated[list[Path], typer.Argument(help="Submission files or folders (searched recursively), or a "
                                                "Moodle responses report (.csv) of an exam rob1 export wrote.")],
    secret_file: Annotated[Optional[Path], typer.Option(
        help="The exam secret the sheets were generated with (checks each student's variant).")] = None,
    out: Annotated[Path, typer.Option("--out", "-o", help="Gradebook CSV to write.")] = Path("gradebook.csv"),
    feedback: Annotated[Optional[Path], typer.Option(
        help="Folder for one feedback file per student (default: next to the gradebook, <name>-feedback/).")] = None,
    jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", help="Worker processes (default: one per core when the batch is large enough "
                                                "for them to pay, measured on its first files).",
                                                min=1, max=256)] = None,
    manifest: Annotated[Optional[Path], typer.Option(
        help="The exam's manifest.json: students not on it are reported, not graded, and the answer keys it "
             "recorded are graded against without solving the variants again "
             "(default: the manifest.json beside --secret-file, if there is one).")] = None,
    overrides: OverridesOpt = None,
    solve_again: Annotated[bool, typer.Option(
        "--solve-again", help="Solve every variant again from the bank instead of reading the answer keys the "
                              "manifest recorded at generation (after a fix to a solver).")] = False,
    gradebook_format: Annotated[str, typer.Option(
        "--gradebook-format", help="rob1: a column per part, a row per student of the roster (absent ones too); "
                                   "moodle or canvas: one grade per graded student, in the columns Moodle's "
                                   "'Import CSV file' or Canvas's gradebook import read (see the README).")] = "rob1",
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Grade submission files into a CSV gradebook, feedback files and a summary;
    problems are listed by file, and unreadable answers in a table of their own.

    The run is stored beside the gradebook (<name>.run.json) for rob1 regrade.
    Exit code 1 when any file could not be graded or had problems (unreadable
    answers, an override matching no student or part); 2 for usage errors,
    a malformed overrides file among them.

    Example: rob1 grade sample-midterm midterm/submissions --secret-file midterm/exam.secret
    --overrides midterm/overrides.yaml

    A Moodle responses report (Quiz > Results > Responses, CSV, with the question
    text) of an exam exported by rob1 export is graded with the export's manifest,
    every part by rob1: rob1 grade sample-midterm responses.csv --manifest quiz/manifest.json
    """
    _run(_grade, exam, paths, secret_file, out, feedback, jobs, manifest, overrides, bank, json_, solve_again,
         gradebook_format)


def _grade(exam_ref, paths, secret_file, out, feedback, jobs, manifest, overrides_path, bank_path, json_,
           solve_again=False, gradebook_format="rob1"):
    from grader.grading.gradebook import GRADEBOOK_FORMATS
    from grader.output import Progress, emit_json
    from grader.workflow import grade_exam

    if gradebook_format not in GRADEBOOK_FORMATS:
        raise UsageError(f"--gradebook-format takes {', '.join(GRADEBOOK_FORMATS)}; got {gradebook_format!r}")
    report = grade_exam(_bank(bank_path), exam_ref, paths, gradebook=out, feedback=feedback, secret_file=secret_file,
                        manifest=manifest, overrides=overrides_path, jobs=jobs, progress=Progress("grading"),
                        use_keys=not solve_again, gradebook_format=gradebook_format)
    if json_:
        emit_json(report.to_dict())
    else:
        _print_grade(report)
    if report.problems:
        raise typer.Exit(1)


def _print_grade(report) -> None:
    from grader.output import table, warn

    graded, summary = report.graded, report.summary
    table(["student", "variant", "total", "max", "percent"],
          [(g.student, g.seed, g.total, g.max_points, f"{g.percent:.1f}") for g in graded],
          title=f"{report.exam.id}: {len(graded)} graded of {len(report.files)} files -> {report.paths.gradebook}, "
                f"{report.paths.feedback}/")
    if graded:
        print()
        table(["part", "points", "mean", "spread", "right", "answered", "students"],
              [(p.key, p.points, f"{p.mean:.2f}", f"{p.spread:.2f}", p.right, p.answered, p.count)
               for p in summary.parts],
              title=f"summary: mean {summary.mean_percent:.1f}%, spread {summary.spread_percent:.1f}%")
        wrong = summary.most_wrong()
        if wrong:
            print("most often wrong: " + ", ".join(f"{p.key} ({p.wrong})" for p in wrong))
        for key, fb, n in summary.mistakes[:5]:
            print(f"predicted mistake in {key}, made by {n}: {fb}")
    _print_unreadable(graded)
    _print_applied(report.outcome, report.overrides)
    if report.absent:
        absent = [a for a in report.absent if a["status"] == "absent"]
        failed = [a for a in report.absent if a["status"] != "absent"]
        for what, group in (("absent (no file)", absent), ("not graded (see the problems)", failed)):
            if group:
                names = ", ".join(a["student"] + (f" ({a['name']})" if a["name"] else "") for a in group[:10])
                more = f" and {len(group) - 10} more" if len(group) > 10 else ""
                warn(f"{len(group)} student(s) of the roster {what}: {names}{more}")
    unused = report.variants.get("keys_unused")
    if unused:
        warn(f"note: the manifest's answer keys were not used ({unused}); every variant was solved again")
    for p in report.problems:
        warn(f"problem: {p}")


def _shown(text: str, limit: int = 60, keep_end: bool = False) -> str:
    """Text a student typed, fit for one table cell: whitespace runs as one space,
    non-printable characters as '?', cut at ``limit`` (tables never read markup in
    cells), or with ``keep_end`` cut at the start (a path keeps its file name). The
    JSON output keeps the exact text."""
    flat = "".join(c if c.isprintable() else "?" for c in " ".join(text.split()))
    if len(flat) > limit:
        flat = "…" + flat[1 - limit:] if keep_end else flat[:limit - 1] + "…"
    return flat


def _print_unreadable(graded) -> None:
    """The answers that could not be read, for the instructor to look at (each scored 0)."""
    from grader.grading import unreadable_answers
    from grader.output import table

    rows = unreadable_answers(graded)
    if not rows:
        return
    print()
    table(["file", "student", "part", "answer", "reason"],
          [(_shown(str(u.file or "-"), 80, keep_end=True), _shown(u.student), u.part, _shown(u.answer), _shown(u.reason, 120))
           for u in rows],
          title=f"{len(rows)} unreadable answer(s), scored 0: read them, and decide with --overrides if need be")


def _decision_text(o) -> str:
    what = "accepted" if o.accept else f"{o.points:g} points"
    return what + (f" ({o.note})" if o.note else "")


def _print_applied(decided, overrides_path) -> None:
    """The instructor's decisions that were applied."""
    from grader.output import table

    if not decided.applied:
        return
    print()
    table(["student", "part", "automatic", "now", "decision", "line"],
          [(_shown(a.override.student), a.override.part, f"{a.automatic:g}", f"{a.earned:g}",
            _shown(_decision_text(a.override)),
            a.override.line) for a in decided.applied],
          title=f"{len(decided.applied)} instructor decision(s) applied from {overrides_path}")


# -- regrade -------------------------------------------------------------------------

@app.command()
def regrade(
    run_file: Annotated[Path, typer.Argument(help="The run file rob1 grade stored beside the gradebook "
                                                  "(<gradebook name>.run.json).")],
    overrides: Annotated[Optional[Path], typer.Option(
        "--overrides", help="Instructor decisions (YAML) to apply (default: the run's overrides file, read again).",
        show_default=False)] = None,
    out: Annotated[Optional[Path], typer.Option(
        "--out", "-o", help="Gradebook CSV to write, with its feedback folder and run file beside it "
                            "(default: overwrite the run's own).", show_default=False)] = None,
    bank: Annotated[Optional[Path], typer.Option(
        "--bank", envvar="ROB1_BANK", help="Exercise bank folder (default: the bank the run was graded with).",
        show_default=False)] = None,
    json_: JsonOpt = False,
) -> None:
    """Grade a stored run again (after a tolerance change in the bank, a new instructor
    decision, or a fix) and show which scores changed, and why: override or regraded.

    Each student's variant is rebuilt from the current bank with the stored seed, and
    the stored answers are graded again; the gradebook, feedback and run file are
    rewritten (atomically, file by file). Exit code 0 when it ran, whether or not
    scores changed (problems, such as unreadable answers, are listed but do not
    change it); 1 when a stored submission could not be graded again (then nothing
    is written); 2 for usage errors, a malformed overrides file among them.

    Example: rob1 regrade midterm/gradebook.run.json --overrides midterm/overrides.yaml
    """
    _run(_regrade, run_file, overrides, out, bank, json_)


def _regrade(run_file, overrides_path, out, bank_path, json_):
    from grader.grading import RunFileError, load_run
    from grader.output import emit_json, warn
    from grader.workflow import regrade_run

    try:
        run = load_run(run_file)
    except RunFileError as exc:
        raise UsageError(str(exc)) from None
    report = regrade_run(run, _bank(bank_path or Path(run.bank)), run_file=run_file, overrides=overrides_path,
                         out=out)
    if report.failures:
        for p in report.failures:
            warn(f"problem: {p}")
        warn(f"nothing written: {len(report.failures)} stored submission(s) could not be graded again")
        raise typer.Exit(1)
    if json_:
        emit_json(report.to_dict())
    else:
        _print_regrade(report)


def _points_text(x: float | None) -> str:
    return "-" if x is None else f"{x:g}"


def _print_regrade(report) -> None:
    from grader.output import table, warn

    n, changes, totals = len(report.graded), report.changes, report.totals
    where = f"{report.bank.root} -> {report.paths.gradebook}"
    if not changes and not totals:
        print(f"no scores changed: {n} submission(s) graded again against {where}")
    else:
        table(["student", "part", "old", "new", "why"],
              [(_shown(c.student), c.part, _points_text(c.old), _points_text(c.new), c.why) for c in changes],
              title=f"{len(changes)} part score(s) changed, {n} submission(s) graded again against {where}")
        print()
        table(["student", "old total", "new total", "max"],
              [(_shown(t.student), f"{t.old:g}", f"{t.new:g}",
                f"{t.new_max:g}" if t.new_max == t.old_max else f"{t.old_max:g} -> {t.new_max:g}") for t in totals],
              title=f"{len(totals)} total(s) changed")
    _print_unreadable(report.graded)
    _print_applied(report.outcome, report.overrides)
    for p in report.problems:
        warn(f"problem: {p}")


# -- quiz ----------------------------------------------------------------------------

HistoryOpt = Annotated[Optional[Path], typer.Option(
    "--history", help="The practice history (SQLite) to use (default: $ROB1_HISTORY, else history.sqlite3 in "
    "your data folder, e.g. ~/.local/share/rob1/).", show_default=False)]


@app.command()
def quiz(
    topic: Annotated[Optional[str], typer.Option(help="Only questions of this topic (see rob1 list).")] = None,
    template: Annotated[Optional[str], typer.Option(help="Only this template.")] = None,
    difficulty: Annotated[Optional[int], typer.Option(help="Only this difficulty: 1, 2 or 3.", min=1, max=3)] = None,
    count: Annotated[int, typer.Option(help="Number of questions.", min=1, max=100)] = 1,
    seed: Annotated[Optional[int], typer.Option(help="Seed of the session (default: random, printed).")] = None,
    review: Annotated[bool, typer.Option(
        "--review", help="Choose the questions by spaced repetition over your history: templates (and topics) "
        "answered wrongly come back sooner, those answered right less and less often (Leitner boxes, "
        "by local days; each template at most once a session; see docs/practice.md).")] = False,
    decimal_comma: Annotated[bool, typer.Option(
        "--decimal-comma", help="Read 1,5 as 1.5 everywhere, also inside brackets (then separate entries "
        "with ';', spaces or ', ').")] = False,
    history: HistoryOpt = None,
    no_history: Annotated[bool, typer.Option("--no-history", help="Record nothing of this session.")] = False,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Practise: questions asked part by part, each answer graded at once with the
    reason, then the worked solution; a score per topic at the end. Every attempt is
    recorded in your practice history (rob1 progress shows it) unless --no-history.

    At any prompt: help (how to write this part's answer), hint (the next worked step
    of this part), skip, solution (shows the worked solution; the question's
    remaining parts are then not asked and score 0), quit. The numbers of the
    statement can be pasted back as answers (1.2 × 10⁻³, 0.5 m, π/4).

    Ctrl-C ends the session with its summary (exit code 130); quit or the end of the
    input ends it with exit code 0. Reads answers from standard input, so it can be
    scripted:

    \b
    printf '9\\n189\\n8\\n17\\n' | rob1 quiz --template multiturn-encoder-sizing --seed 1 --no-history

    Example: rob1 quiz --topic encoders --count 3, then rob1 quiz --review --count 5
    """
    _run(_quiz, topic, template, difficulty, count, seed, decimal_comma, bank, json_, review, history, no_history)


def _open_history(path, warn):
    """The practice history at ``path`` (default: ROB1_HISTORY or the data folder), or
    None with a warning when it cannot be used: a quiz never stops for its history."""
    from grader.practice.history import History, HistoryError, default_path

    try:
        return History.open(path or default_path())
    except HistoryError as exc:
        warn(f"{exc}; the quiz goes on without recording (--no-history to skip it)")
        return None


def _quiz(topic, template, difficulty, count, seed, decimal_comma, bank_path, json_, review=False,
          history_path=None, no_history=False):
    import secrets

    from grader.output import warn
    from grader.workflow import templates_of

    if review and template:
        raise UsageError("--review chooses the templates itself: give --topic or --difficulty, not --template")
    if no_history and history_path:
        raise UsageError("give --history PATH or --no-history, not both")
    bank = _bank(bank_path)
    if topic:
        templates_of(bank, topic)  # an unknown topic is a usage error
    seed = secrets.randbelow(10**6) if seed is None else seed
    history = None if no_history else _open_history(history_path, warn)
    try:
        _quiz_session(bank, topic, template, difficulty, count, seed, decimal_comma, json_, review, history)
    finally:
        if history is not None:
            history.close()


def _quiz_session(bank, topic, template, difficulty, count, seed, decimal_comma, json_, review, history):
    """The quiz once its history is open (``history``: None records nothing); the
    caller closes the history, whatever happens here."""
    import secrets
    import sys

    from grader.bank import template_variant
    from grader.output import emit_json, table, warn
    from grader.practice import PracticeSession, choose_draws
    from grader.practice.history import HistoryError, Recorder

    reasons = []
    try:
        if review:
            from grader.practice.review import choose_review

            try:
                records = history.records() if history else []
            except HistoryError as exc:
                warn(f"{exc}; the review cannot read your history and chooses as if it were empty")
                records = []
            if history is not None and history.skipped_warning():
                warn(history.skipped_warning())
            chosen = choose_review(bank, records, topic=topic, difficulty=difficulty, count=count, seed=seed)
            draws = [(t, s) for t, s, _ in chosen]
            reasons = [{"template": t.id, "why": why} for t, _, why in chosen]
        else:
            draws = choose_draws(bank, topic=topic, template=template, difficulty=difficulty, count=count, seed=seed)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    questions = [template_variant(t, s) for t, s in draws]
    stream = sys.stderr if json_ else sys.stdout
    interactive = sys.stdin.isatty()

    def say(text: str) -> None:
        print(text, file=stream, flush=True)

    def ask(prompt: str) -> str | None:
        if interactive and not json_:
            try:
                return input(prompt)
            except EOFError:
                return None
        print(prompt, end="", file=stream, flush=True)
        line = sys.stdin.readline()
        if not line:
            print(file=stream)
            return None
        if not interactive:  # echo piped answers, so the transcript reads well (printable, and not too long)
            shown = "".join(c if c.isprintable() else "?" for c in line.rstrip("\n"))
            print(shown if len(shown) <= 200 else shown[:200] + f"... ({len(shown)} characters)", file=stream)
        return line.rstrip("\n")

    recorder = Recorder(history, secrets.token_hex(8), warn)
    recorder.start(seed, "review" if review else "quiz")
    panel = _rich_panel() if interactive and not json_ and sys.stdout.isatty() else None
    say(f"Practice session, seed {seed} (repeat it with --seed {seed}{' --review' if review else ''}).")
    if review and len(draws) < count:
        say(f"Review: {len(draws)} question(s), not {count}: only {len(draws)} template(s) match"
            + (f" in topic {topic}" if topic else "") + (f" at difficulty {difficulty}" if difficulty else "")
            + ", and a review asks each template once.")
    if reasons:
        say("Review: " + "; ".join(f"{r['template']} ({r['why']})" for r in reasons))
    session = PracticeSession(questions, ask, say, panel, decimal_comma=decimal_comma, seeds=[s for _, s in draws],
                              record=recorder)
    session.run()
    if json_:
        emit_json({"seed": seed, **session.to_dict(), "review": reasons if review else None,
                   "history": None if history is None or recorder.failed else str(history.path)})
    else:
        totals = session.by_topic()
        table(["topic", "score", "points", "percent"],
              [(k, f"{e:g}", f"{p:g}", f"{100 * e / p:.0f}%" if p else "-") for k, (e, p) in totals.items()],
              title="Summary")
    if session.interrupted:
        raise typer.Exit(130)


def _rich_panel():
    """Statements in a panel, for a practice session on a terminal."""
    from rich.console import Console
    from rich.panel import Panel

    console = Console()
    return lambda title, text: console.print(Panel(text, title=title, title_align="left", expand=False))


# -- show ----------------------------------------------------------------------------

@app.command()
def show(
    ref: Annotated[str, typer.Argument(help="A template id, an exam id, or the path of an exam .yaml file.")],
    seed: Annotated[int, typer.Option(help="Variant seed.")] = 0,
    key: Annotated[bool, typer.Option("--key", help="Show the answers and worked solutions too (each step: "
                                                          "the formula, then = or => and the numbers).")] = False,
    format_: Annotated[str, typer.Option("--format", "-f", help="text (terminal), md or tex.")] = "text",
    figures: Annotated[Optional[Path], typer.Option(
        help="Write the figures the sheet (or key) shows into this folder, as the md or tex output names them.")] = None,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Show a variant of a template or an exam, as a student (or, with --key, an
    examiner) would see it.

    Example: rob1 show gray-code-multiturn --seed 3 --key
    """
    _run(_show, ref, seed, key, format_, bank, json_, figures)


def _show(ref, seed, key, fmt, bank_path, json_, figures_dir=None):
    from grader.output import emit_json
    from grader.render import render_key, render_sheet
    from grader.render.data import variant_data
    from grader.render.terminal import variant_text
    from grader.workflow import variant_of

    if fmt not in ("text", "md", "tex"):
        raise UsageError(f"--format takes text, md or tex, got {fmt!r}")
    variant = variant_of(_bank(bank_path), ref, seed)
    if figures_dir is not None:
        from grader.files import write_bytes_atomic
        from grader.render import sheet_figures

        figures_dir.mkdir(parents=True, exist_ok=True)
        for f in sheet_figures(variant, key, "tex" if fmt == "tex" else "md"):
            write_bytes_atomic(figures_dir / f.file, f.draw())
    if json_:
        emit_json(variant_data(variant, key))
    elif fmt in ("md", "tex"):
        print((render_key if key else render_sheet)(variant, fmt=fmt), end="")
    else:
        print(variant_text(variant, key))


# -- validate --------------------------------------------------------------------------

@app.command()
def validate(
    paths: Annotated[Optional[list[Path]], typer.Argument(
        help="Bank folders (with templates/ and exams/) to check; default: --bank or the bundled bank.")] = None,
    samples: Annotated[int, typer.Option(help="Variants drawn per template.", min=1, max=100000)] = 200,
    template: Annotated[list[str], typer.Option(
        "--template", "-t", help="Check only this template (repeatable); exams are then skipped.")] = [],
    jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", help="Worker processes (default: one per core when "
                                                "the bank is large enough for them to pay). The report is the same.",
                                                min=1, max=256)] = None,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Check a bank: schema, unique ids, statements that render, and for each template
    SAMPLES variants with finite answers, passing checks, fair (no predicted mistake
    equal to the key, no declared degeneracy) and varied.

    It also warns (exit code unchanged) about prompts a student may read two ways: an
    answer that can be negative with no sign convention, direction or frame stated (for
    a torque or force, in the prompt itself), an angle with no unit, an alternative
    answer equal to the key, and a predicted mistake the draws often have to redraw
    because it equals the key (docs/authoring.md, "Sign conventions, frames and units").

    Exit code 1 with a report when anything fails.

    Example: rob1 validate exercise_bank --samples 200
    """
    _run(_validate, paths, samples, bank, json_, template, jobs)


def _validate(paths, samples, bank_path, json_, only=(), jobs=None):
    from grader.bank import Bank
    from grader.output import Progress, emit_json, table, warn
    from grader.validation import validate_banks

    roots = list(paths or []) or [bank_path]
    banks = [_bank(root) if root is not None else Bank.bundled() for root in roots]
    known = {t for b in banks for t in b.templates}
    unknown = [t for t in only if t not in known]
    if unknown:
        raise UsageError(f"no template {', '.join(repr(t) for t in unknown)} in {', '.join(str(b.root) for b in banks)}")
    report = validate_banks(banks, samples, progress=lambda b: Progress(f"validating {b.root}"), only=only, jobs=jobs)
    if json_:
        emit_json(report.to_dict())
    else:
        table(["template", "samples", "distinct", "redraws", "result"],
              [(t.id, t.samples, t.distinct, sum(t.redraws.values()),
                ("ok" if t.ok else f"{len(t.problems)} problem(s)")
                + (f", {len(t.warnings)} warning(s)" if t.warnings else "")) for t in report.templates],
              title=f"{len(report.templates)} templates, {samples} samples each")
        for t in report.templates:
            for reason, count in t.redraws.most_common(3):
                print(f"{t.id}: redrew {count} of {t.samples + sum(t.redraws.values())} draws: {reason}")
        for t in report.templates:
            for w in t.warnings:
                warn(f"{t.source}: {t.id}: warning: {w}")
        for t in report.templates:
            for p in t.problems:
                warn(f"{t.source}: {t.id}: {p}")
        for e in report.errors:
            warn(e)
        notes = f" ({report.warnings} warning(s), see above)" if report.warnings else ""
        print(("bank is valid" if report.ok else "bank has problems (see above)") + notes)
    if not report.ok:
        raise typer.Exit(1)


# -- stats ---------------------------------------------------------------------------

@app.command()
def stats(
    gradebook: Annotated[Path, typer.Argument(
        help="The gradebook CSV rob1 grade wrote, its run file (<name>.run.json), or their folder.")],
    discrimination: Annotated[str, typer.Option(
        help="The discrimination shown and flagged: corrected (item-rest correlation, as classical test theory "
             "recommends) or plain (item-total, the point-biserial). --json gives both.")] = "corrected",
    top: Annotated[int, typer.Option(help="Predicted mistakes listed per item, most frequent first.",
                                     min=0, max=100)] = 3,
    json_: JsonOpt = False,
) -> None:
    """Item analysis of a graded exam: for each question and part, the mean score and
    its spread, the facility (mean as a fraction of the points), the discrimination
    (correlation with the total), blank and unreadable answers, and the predicted
    mistakes most often made; Cronbach's alpha of the exam; and the items worth a look
    (discrimination below 0.2 or negative, facility 0.9 or more or 0.1 or less, many
    blank answers).

    Reads the run file beside the gradebook (mistakes, blanks and part maxima come from
    it); with a gradebook alone only the points are known, and it says so. Absent
    students (status column, or no points) are left out. See docs/stats.md.
    Exit code 0 when it ran (flags are advice); 1 when gradebook rows could not be
    read (listed, and left out); 2 for usage errors.

    Example: rob1 stats midterm/gradebook.csv
    """
    _run(_stats, gradebook, discrimination, top, json_)


def _stats(path, shown, top, json_):
    from grader.grading.scores import ScoresError, read_scores
    from grader.grading.stats import item_analysis
    from grader.output import emit_json, warn

    if shown not in ("corrected", "plain"):
        raise UsageError(f"--discrimination takes corrected or plain, got {shown!r}")
    try:
        sheet = read_scores(path)
    except ScoresError as exc:
        raise UsageError(str(exc)) from None
    if not sheet.rows:
        for problem in sheet.problems:
            warn(f"problem: {problem}")
        raise UsageError(f"{path}: no graded student to analyse"
                         + (f" ({len(sheet.left_out)} left out as absent)" if sheet.left_out else ""))
    result = item_analysis(sheet, top=top, shown=shown)
    if json_:
        emit_json(result.to_dict(shown))
    else:
        _print_stats(result, shown)
    if sheet.problems:
        raise typer.Exit(1)


def _stat(x, digits: int = 2) -> str:
    return "—" if x is None else f"{x:.{digits}f}"


def _print_stats(result, shown: str) -> None:
    from grader.output import table, warn

    sheet = result.sheet
    items = result.items
    where = sheet.source.get("run_file") or sheet.source.get("gradebook")
    left = f", {len(sheet.left_out)} absent left out" if sheet.left_out else ""
    disc = "disc (item-rest)" if shown == "corrected" else "disc (item-total)"
    table(["item", "n", "points", "mean", "sd", "facility", disc,
           "blank", "unreadable", "look"],
          [(i.item if i.level == "question" else "  " + i.item, i.n, "—" if i.points is None else f"{i.points:g}",
            _stat(i.mean), _stat(i.sd), _stat(i.facility), _stat(i.shown_discrimination(shown)),
            "—" if i.blank is None else i.blank, "—" if i.unreadable is None else i.unreadable,
            "!" if i.flags else "") for i in items],
          title=f"item analysis of {sheet.source.get('exam') or 'the exam'}: {result.students} student(s){left}, "
                f"from {where}")
    alpha = (f"Cronbach's alpha {_stat(result.alpha)} over {result.alpha_k} {result.alpha_items}"
             if result.alpha_items else "Cronbach's alpha undefined (students have different questions)")
    print(f"total: mean {_stat(result.mean_total)}, sd {_stat(result.sd_total)}"
          + ("" if result.max_total is None else f" of {result.max_total:g}") + f"; {alpha}")
    mistakes = sorted(((p.item, f, c, c / p.n) for p in result.parts for _, f, c in p.mistakes),
                      key=lambda m: (-m[2], m[0]))
    if mistakes:
        print()
        table(["part", "students", "share", "predicted mistake"],
              [(k, c, f"{share:.0%}", _shown(f, 120)) for k, f, c, share in mistakes],
              title="predicted mistakes most often made")
    flagged = result.flagged
    if flagged:
        print()
        print("worth a look:")
        for i in flagged:
            print(f"  {i.item}: " + "; ".join(i.flags))
    for note in sheet.notes:
        warn(f"note: {note}")
    for problem in sheet.problems:
        warn(f"problem: {problem}")


# -- progress --------------------------------------------------------------------------

@app.command()
def progress(
    topic: Annotated[Optional[str], typer.Option(help="Only this topic.")] = None,
    recent: Annotated[int, typer.Option(help="How many recent attempts to list.", min=0, max=1000)] = 10,
    history: HistoryOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Your practice so far, from the history rob1 quiz records: accuracy by topic
    (overall, in the last 7 days and by week), your streak of consecutive days
    practised, and the recent attempts.

    Accuracy is the mean score of the parts decided (skipped or revealed parts count
    0; an unreadable answer asked again does not count). Days are your local calendar
    days. Exit code 1 when the history cannot be read (it says how to fix it); an
    attempt that cannot be read (a file edited by hand) is left out with a warning. A
    --topic neither of the bank nor of your history is a usage error (exit 2) that
    lists the topics.

    Example: rob1 progress --topic encoders
    """
    _run(_progress, topic, recent, history, json_)


def _progress(topic, recent, history_path, json_):
    from grader.bank import TOPICS
    from grader.output import emit_json, table, warn
    from grader.practice.history import History, HistoryError, default_path
    from grader.practice.progress import progress as progress_of

    def check_topic(records=()) -> None:
        """A topic neither of the bank nor of the history is a usage error (a typo)."""
        others = sorted({r.topic for r in records} - set(TOPICS))
        if topic is not None and topic not in TOPICS and topic not in others:
            raise UsageError(f"unknown topic '{topic}'; topics: {', '.join(TOPICS)}"
                             + (f" (and in your history: {', '.join(others)})" if others else ""))

    path = history_path or default_path()
    if not path.exists():
        check_topic()
        summary = progress_of([], recent=recent)
        if json_:
            emit_json({"history": str(path), **summary.to_dict()})
        else:
            print(f"No practice history at {path} yet: start with rob1 quiz (or give --history PATH).")
        return
    try:
        h = History.open(path, create=False)
        try:
            records = h.records()
        finally:
            h.close()
    except HistoryError as exc:
        raise _fail(1, str(exc)) from None
    check_topic(records)
    if h.skipped_warning():
        warn(h.skipped_warning())
    summary = progress_of(records, recent=recent, topic=topic)
    if json_:
        emit_json({"history": str(path), **summary.to_dict()})
        return
    last = summary.last_day.isoformat() if summary.last_day else "never"
    print(f"Streak: {summary.streak} day(s) in a row (longest {summary.longest_streak}); "
          f"{summary.days} day(s) practised in {summary.sessions} session(s), last on {last}.")
    if not summary.topics:
        print("No answered part yet" + (f" in topic {topic}." if topic else "."))
        return
    print()
    table(["topic", "parts", "right", "accuracy", "last 7 days", "by week"],
          [(t.topic, t.parts, t.correct, f"{100 * t.accuracy:.0f}%",
            "-" if t.last_week is None else f"{100 * t.last_week:.0f}%",
            ", ".join(f"{w[5:]} {100 * a:.0f}%" for w, a in list(t.weeks.items())[-4:])) for t in summary.topics],
          title=f"Accuracy by topic ({path})")
    if summary.recent:
        print()
        table(["when", "template", "part", "answer", "verdict"],
              [(r.at.astimezone().strftime("%Y-%m-%d %H:%M"), r.template, r.part, _shown(r.answer, 40), r.verdict)
               for r in summary.recent],
              title=f"The last {len(summary.recent)} attempt(s)")


# -- export ---------------------------------------------------------------------------

@app.command()
def export(
    exam: Annotated[str, typer.Argument(help="Exam id in the bank, or the path of an exam .yaml file.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Output folder (must be empty, unless --force).")],
    format_: Annotated[str, typer.Option("--format", "-f", help="moodle (Moodle XML) or qti (IMS QTI 2.1 zip, "
                                                                 "for Canvas, Blackboard, ILIAS...).")] = "moodle",
    variants: Annotated[int, typer.Option(help="Number of variants in the file.", min=1, max=5000)] = 20,
    secret_file: Annotated[Optional[Path], typer.Option(
        help="Exam secret the variants are seeded from; created if the file does not exist. "
             "Default: OUT/exam.secret.")] = None,
    date: Annotated[Optional[str], typer.Option(help="Date recorded in the manifest (default: today).")] = None,
    force: Annotated[bool, typer.Option(help="Replace the quiz file and manifest in an existing folder.")] = False,
    questions: Annotated[str, typer.Option(
        "--questions", help="question: one LMS question per exam question of each variant, in a category per exam "
                            "question (a quiz with one random question from each mixes the variants, as R/exams "
                            "does); variant: one LMS question per whole variant, in one category.")] = "question",
    jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", help="Worker processes (default: one per core when "
                                                "the export is large enough for them to pay). The files are the same.",
                                                min=1, max=256)] = None,
    bank: BankOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Export variants of an exam for an LMS: Moodle XML (Cloze questions: by default
    one per exam question of each variant, in a category per exam question: add one
    random question from each category to a quiz; --questions variant makes each a
    whole variant) or a QTI 2.1 package (the same, as items), and the manifest rob1
    grade reads the LMS's responses with.

    Numbers, vectors and matrices become numeric boxes with the part's tolerance
    (absolute), choices and yes/no become menus; what an LMS cannot grade
    (expressions, symbolic matrices, sets, subspaces, rotations) is a free-text box
    of weight 0 that rob1 grades. The worked solution is the feedback. Grade
    Moodle's responses report (CSV) with the manifest: every part is graded by
    rob1 into the usual gradebook (docs/lms.md).

    Example: rob1 export sample-midterm --format moodle --variants 30 --out quiz

    Then: rob1 grade sample-midterm responses.csv --manifest quiz/manifest.json
    """
    _run(_export, exam, out, format_, variants, secret_file, date, force, bank, json_, jobs, questions)


def _export(exam_ref, out, fmt, n_variants, secret_file, date, force, bank_path, json_, jobs=None,
            questions="question"):
    from grader.output import Progress, emit_json
    from grader.render.export import EXPORT_FORMATS
    from grader.workflow import export_exam

    if fmt not in EXPORT_FORMATS:
        raise UsageError(f"--format takes {' or '.join(EXPORT_FORMATS)}, got {fmt!r}")
    if questions not in ("question", "variant"):
        raise UsageError(f"--questions takes question or variant, got {questions!r}")
    exported = export_exam(_bank(bank_path), exam_ref, out, fmt=fmt, variants=n_variants, secret_file=secret_file,
                           date=date, force=force, progress=Progress("exporting"), jobs=jobs,
                           by_question=questions == "question")
    if json_:
        emit_json(exported.to_dict())
        return
    print(f"{len(exported.seeds)} variants of {exported.exam.id} written to {exported.file} (and {exported.manifest})")
    new = " (new: keep it private)" if exported.secret_created else ""
    print(f"exam secret: {exported.secret_file}{new}")
    if exported.by_question:
        how = ("Moodle: Question bank > Import > Moodle XML format; then add to a quiz one random question from each "
               f"category rob1/{exported.exam.id}/question-N, in order" if fmt == "moodle" else
               "import the zip as a QTI 2.1 content package; each item is one exam question of one variant")
    else:
        how = ("Moodle: Question bank > Import > Moodle XML format; then add one random question from the category "
               f"rob1/{exported.exam.id} to a quiz" if fmt == "moodle" else
               "import the zip as a QTI 2.1 content package; each item is one whole variant")
    print(f"{how}. Grade the responses with: rob1 grade {exported.exam.id} RESPONSES.csv --manifest {exported.manifest}")


def _terminated(signum, frame) -> None:
    """SIGTERM (``kill``, a batch system's time limit) ends rob1 as Ctrl-C does: the
    ``finally`` clauses run, so temporary files are removed and workers are stopped."""
    raise SystemExit(128 + signum)


def main() -> None:
    import signal

    signal.signal(signal.SIGTERM, _terminated)
    try:
        app()
    except BrokenPipeError:  # rob1 ... | head: what was read was printed; say nothing more (as cat does)
        import os
        import sys

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error when Python flushes stdout
        raise SystemExit(141) from None  # 128 + SIGPIPE, what a shell reports for a command killed by it


if __name__ == "__main__":
    main()
