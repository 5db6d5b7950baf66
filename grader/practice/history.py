"""The practice history: every attempt of ``rob1 quiz`` in an embedded SQLite database.

Where: ``--history PATH``, else the environment variable ``ROB1_HISTORY``, else
``history.sqlite3`` in the user's data folder (``platformdirs.user_data_path("rob1")``:
``~/.local/share/rob1`` on Linux, ``~/Library/Application Support/rob1`` on macOS,
``%LOCALAPPDATA%\\rob1`` on Windows).

What: one row per attempt (the template, the variant seed, the part, the answer exactly
as typed, the verdict, the score, the message, the time in UTC, the number of parts of
the question), and one row per
session (its seed, whether it was a review, the rob1 version). Each attempt is
committed as it is made, so a session cut short keeps what it did. The database runs
in WAL mode (a ``rob1 progress`` may read while a quiz writes).

The schema is versioned with ``PRAGMA user_version``: :data:`MIGRATIONS` lists the
steps from version 0 (an empty file) up, and :func:`migrate` applies the missing ones
in one transaction. A database of a newer rob1, or a file that is not a rob1 history,
is refused with :class:`HistoryError` (the quiz then runs without a history).
"""

from __future__ import annotations

import math
import os
import sqlite3
import time
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from grader import __version__

__all__ = ["ENV_VAR", "MIGRATIONS", "SCHEMA_VERSION", "History", "HistoryError", "Record", "Recorder", "default_path", "migrate",
           "record_of_row"]

ENV_VAR = "ROB1_HISTORY"

MIGRATIONS: tuple[str, ...] = (
    # 1: the first layout: one row per attempt
    """
    CREATE TABLE attempts (
        id INTEGER PRIMARY KEY,
        at TEXT NOT NULL,
        session TEXT NOT NULL,
        template TEXT NOT NULL,
        topic TEXT NOT NULL,
        seed INTEGER,
        part TEXT NOT NULL,
        answer TEXT NOT NULL,
        verdict TEXT NOT NULL,
        score REAL NOT NULL,
        points REAL NOT NULL
    );
    """,
    # 2: the sessions (seed, review or not, rob1 version), each attempt's message, and an
    # index for the review's look-up by template
    """
    CREATE TABLE sessions (
        id TEXT PRIMARY KEY,
        started TEXT NOT NULL,
        seed INTEGER,
        mode TEXT NOT NULL DEFAULT 'quiz',
        rob1_version TEXT NOT NULL DEFAULT ''
    );
    INSERT INTO sessions (id, started) SELECT session, MIN(at) FROM attempts GROUP BY session;
    ALTER TABLE attempts ADD COLUMN message TEXT NOT NULL DEFAULT '';
    CREATE INDEX attempts_by_template ON attempts (template, at);
    """,
    # 3: each attempt's question's number of parts, so a question cut short (quit after
    # part a) is not read as answered right in every part
    """
    ALTER TABLE attempts ADD COLUMN parts INTEGER;
    """,
)
SCHEMA_VERSION = len(MIGRATIONS)


class HistoryError(Exception):
    """The history cannot be used (corrupted, locked, of a newer rob1, not a history):
    the message says which file and what to do."""


@dataclass(frozen=True)
class Record:
    """One attempt as stored."""

    at: datetime
    session: str
    template: str
    topic: str
    seed: int | None
    part: str
    answer: str
    verdict: str
    score: float
    points: float
    message: str = ""
    parts: int | None = None
    """how many parts the attempt's question has (None in a history older than schema 3)"""

    def to_dict(self) -> dict:
        """The attempt as JSON-ready values (the time in ISO 8601, UTC)."""
        return {"at": _iso(self.at), "session": self.session, "template": self.template, "topic": self.topic,
                "seed": self.seed, "part": self.part, "answer": self.answer, "verdict": self.verdict,
                "score": self.score, "points": self.points, "message": self.message, "parts": self.parts}


def _iso(when: datetime) -> str:
    return when.astimezone(UTC).strftime("%Y-%m-%dT%H:%M:%S.%fZ")


def _parse_time(text: str) -> datetime:
    return datetime.fromisoformat(text.replace("Z", "+00:00"))


def _text(name: str, value) -> str:
    if not isinstance(value, str):
        raise ValueError(f"its {name} {value!r} is not text")
    return value


def _fraction_or_amount(name: str, value, top: float | None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"its {name} {value!r} is not a number")
    value = float(value)
    if not math.isfinite(value) or value < 0 or (top is not None and value > top):
        raise ValueError(f"its {name} {value!r} is not " + ("in [0, 1]" if top is not None else "a finite amount >= 0"))
    return value


def record_of_row(row: Sequence) -> Record:
    """The :class:`Record` of a row of the attempts table (``at, session, template,
    topic, seed, part, answer, verdict, score, points, message, parts``), checked; a
    ``ValueError`` that says which value is wrong. A time without a zone is UTC (rob1
    writes them with ``Z``).

    >>> record_of_row(("2026-01-05T10:00:00.000000Z", "s", "enc", "encoders", 3, "a", "9", "correct", 1, 2, "", 4)).at
    datetime.datetime(2026, 1, 5, 10, 0, tzinfo=datetime.timezone.utc)
    >>> record_of_row(("2026-12-17 x", "s", "enc", "encoders", 3, "a", "9", "correct", 1, 2, "", 4))
    Traceback (most recent call last):
    ValueError: its time '2026-12-17 x' is not an ISO 8601 time
    """
    at, session, template, topic, seed, part, answer, verdict, score, points, message, parts = row
    try:
        when = _parse_time(_text("time", at))
    except ValueError:
        raise ValueError(f"its time {at!r} is not an ISO 8601 time") from None
    if when.tzinfo is None:
        when = when.replace(tzinfo=UTC)
    for name, value in (("seed", seed), ("number of parts", parts)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int)):
            raise ValueError(f"its {name} {value!r} is not a whole number")
    if parts is not None and parts < 1:
        raise ValueError(f"its number of parts {parts!r} is not 1 or more")
    return Record(when, _text("session", session), _text("template", template), _text("topic", topic), seed,
                  _text("part", part), _text("answer", answer), _text("verdict", verdict),
                  _fraction_or_amount("score", score, 1.0), _fraction_or_amount("points", points, None),
                  _text("message", message), parts)


def default_path(environ=None) -> Path:
    """``$ROB1_HISTORY`` if set (in ``environ``, default ``os.environ``), else
    ``history.sqlite3`` in the user's data folder.

    >>> str(default_path({"ROB1_HISTORY": "/tmp/h.sqlite3"}))
    '/tmp/h.sqlite3'
    >>> default_path({}).name
    'history.sqlite3'
    """
    env = (os.environ if environ is None else environ).get(ENV_VAR)
    if env:
        return Path(env).expanduser()
    import platformdirs

    return platformdirs.user_data_path("rob1", appauthor=False) / "history.sqlite3"


def migrate(conn: sqlite3.Connection) -> int:
    """Bring the database to :data:`SCHEMA_VERSION`, in one transaction; the version it
    had. Raises :class:`HistoryError` for a newer version or a foreign database.

    The version and the tables are read inside the write transaction (``BEGIN
    IMMEDIATE``), so of two rob1 opening the same old file at once, the second waits for
    the first and then finds the file current: no step is replayed. Only a file already
    current (or newer) is recognised without taking the write lock, since a version
    never goes down.

    >>> conn = sqlite3.connect(":memory:", isolation_level=None); migrate(conn), conn.execute("PRAGMA user_version").fetchone()[0]
    (0, 3)
    """
    version = _version(conn)
    if version >= SCHEMA_VERSION:
        return version
    conn.execute("BEGIN IMMEDIATE")
    try:
        version = _version(conn)  # again, under the lock: another rob1 may have migrated it meanwhile
        if version == 0 and conn.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]:
            raise HistoryError("it is an SQLite database but not a rob1 history: choose another file with --history")
        for number in range(version + 1, SCHEMA_VERSION + 1):
            for statement in MIGRATIONS[number - 1].split(";"):
                if statement.strip():
                    conn.execute(statement)
        if version < SCHEMA_VERSION:
            conn.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
        conn.execute("COMMIT")
    except BaseException:
        conn.execute("ROLLBACK")
        raise
    return version


def _version(conn: sqlite3.Connection) -> int:
    """The schema version; :class:`HistoryError` for one of a newer rob1."""
    version = conn.execute("PRAGMA user_version").fetchone()[0]
    if version > SCHEMA_VERSION:
        raise HistoryError(f"it was written by a newer rob1 (schema {version}; this rob1 reads up to "
                           f"{SCHEMA_VERSION}): upgrade rob1, or choose another file with --history")
    return version


def _prepare(conn: sqlite3.Connection, timeout: float) -> None:
    """Migrate (refusing a newer or foreign database before anything is written to it),
    then switch to WAL. Switching takes the file for itself, and SQLite does not wait
    for that when another rob1 holds a read lock on a new file at the same moment: a
    "locked" answer is tried again until ``timeout`` seconds have passed."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            migrate(conn)
            conn.execute("PRAGMA journal_mode=WAL")
            return
        except sqlite3.OperationalError as exc:
            if "locked" not in str(exc) or time.monotonic() >= deadline:
                raise
            time.sleep(0.02)


class History:
    """An open practice history. ``History.open(path)`` creates or migrates it."""

    def __init__(self, conn: sqlite3.Connection, path: Path):
        self.conn, self.path = conn, path
        self.skipped: list[str] = []
        """the rows the last :meth:`records` left out, each with what is wrong"""

    @classmethod
    def open(cls, path: Path, *, timeout: float = 1.0, create: bool = True) -> History:
        """Open (and with ``create`` make or migrate) the history at ``path``; a
        :class:`HistoryError` that names the file if it cannot be used."""
        path = Path(path)
        try:
            if create:
                path.parent.mkdir(parents=True, exist_ok=True)
            elif not path.exists():
                raise HistoryError(f"no practice history at {path} yet: practise with rob1 quiz first")
            conn = sqlite3.connect(path, timeout=timeout, isolation_level=None)
        except (OSError, sqlite3.Error) as exc:
            raise HistoryError(f"cannot open the practice history {path}: {exc}") from None
        try:
            _prepare(conn, timeout)
        except HistoryError as exc:
            conn.close()
            raise HistoryError(f"cannot use the practice history {path}: {exc}") from None
        except sqlite3.Error as exc:
            conn.close()
            hint = ("another rob1 is writing it; try again" if "locked" in str(exc) else
                    "move it away (rob1 starts a new one) or choose another file with --history")
            raise HistoryError(f"cannot use the practice history {path} ({exc}): {hint}") from None
        return cls(conn, path)

    def close(self) -> None:
        self.conn.close()

    def start_session(self, session: str, seed: int | None, mode: str = "quiz", at: datetime | None = None) -> None:
        """Record the start of a session (``mode``: quiz or review)."""
        with self.conn:
            self.conn.execute("INSERT OR IGNORE INTO sessions (id, started, seed, mode, rob1_version) "
                              "VALUES (?, ?, ?, ?, ?)",
                              (session, _iso(at or datetime.now(UTC)), seed, mode, __version__))

    def add(self, record: Record) -> None:
        """Store one attempt (committed at once)."""
        with self.conn:
            self.conn.execute(
                "INSERT INTO attempts (at, session, template, topic, seed, part, answer, verdict, score, points, "
                "message, parts) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (_iso(record.at), record.session, record.template, record.topic, record.seed, record.part,
                 record.answer, record.verdict, record.score, record.points, record.message, record.parts))

    def records(self) -> list[Record]:
        """Every attempt that can be read, oldest first. A row that cannot (a time that is
        not ISO 8601, a score not in [0, 1], a text that is not text: a file edited by
        hand or by another program) is left out, and said in :attr:`skipped`."""
        try:
            rows = self.conn.execute("SELECT id, at, session, template, topic, seed, part, answer, verdict, score, "
                                     "points, message, parts FROM attempts ORDER BY at, id").fetchall()
        except sqlite3.Error as exc:
            raise HistoryError(f"cannot read the practice history {self.path} ({exc}): move it away or choose "
                               "another file with --history") from None
        out, self.skipped = [], []
        for row in rows:
            try:
                out.append(record_of_row(row[1:]))
            except ValueError as exc:
                self.skipped.append(f"row {row[0]}: {exc}")
        return sorted(out, key=lambda r: r.at)

    def skipped_warning(self) -> str | None:
        """One line on the rows :meth:`records` left out, or None when it read them all."""
        if not self.skipped:
            return None
        return (f"{len(self.skipped)} attempt(s) of the practice history {self.path} cannot be read and are left "
                f"out (first: {self.skipped[0]}); the others are used")

    def sessions(self) -> list[dict]:
        """Every session: ``{"id", "started", "seed", "mode", "rob1_version"}``, oldest first."""
        rows = self.conn.execute("SELECT id, started, seed, mode, rob1_version FROM sessions ORDER BY started").fetchall()
        return [dict(zip(("id", "started", "seed", "mode", "rob1_version"), r)) for r in rows]


class Recorder:
    """What a quiz records through: never raises. The first failure is reported through
    ``warn`` and recording stops (the quiz goes on)."""

    def __init__(self, history: History | None, session: str, warn):
        self.history, self.session, self.warn = history, session, warn
        self.failed = False

    def start(self, seed: int | None, mode: str) -> None:
        self._do(lambda h: h.start_session(self.session, seed, mode))

    def __call__(self, outcome, attempt, part) -> None:
        """Record ``attempt`` of ``part`` in the question ``outcome`` (a quiz's ``record``)."""
        record = Record(datetime.now(UTC), self.session, outcome.template, outcome.topic, outcome.seed, attempt.part,
                        attempt.text, attempt.verdict, attempt.score, float(part.points), attempt.message,
                        outcome.size)
        self._do(lambda h: h.add(record))

    def _do(self, action) -> None:
        if self.history is None or self.failed:
            return
        try:
            action(self.history)
        except sqlite3.Error as exc:
            self.failed = True
            self.warn(f"practice history not recorded from here on ({self.history.path}: {exc}); the quiz goes on")
