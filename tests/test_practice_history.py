"""The practice history (SQLite): what rob1 quiz records, the schema's migrations from
older databases, and a corrupted, locked, foreign or newer file that never stops a quiz;
then rob1 progress over a synthetic history."""

import json
import math
import sqlite3
import threading
import time
from datetime import UTC, datetime, timedelta, timezone

import pytest
from typer.testing import CliRunner

from grader import __version__
from grader.bank import Bank
from grader.cli import app
from grader.practice import choose_questions
from grader.practice.history import (MIGRATIONS, SCHEMA_VERSION, History, HistoryError, Record, default_path,
                                     migrate)
from grader.practice.progress import progress, streaks

BANK = Bank.bundled()
runner = CliRunner()
TEMPLATE = "multiturn-encoder-sizing"


def right_answers(template=TEMPLATE, seed=1):
    return [str(p.expected) for p in choose_questions(BANK, template=template, seed=seed)[0].parts]


def rows(path, sql="SELECT part, answer, verdict, score, points, template, topic, seed FROM attempts ORDER BY id"):
    with sqlite3.connect(path) as conn:
        return conn.execute(sql).fetchall()


def test_quiz_records_every_attempt_exactly_as_typed(tmp_path):
    path = tmp_path / "h.sqlite3"
    a, b, _, _ = right_answers()
    typed = [f"  {a} ", "((", "0", "skip", "solution"]
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path), "--json"],
                           input="\n".join(typed) + "\n")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    seed = data["questions"][0]["seed"]
    assert data["history"] == str(path) and isinstance(seed, int)
    got = rows(path)
    assert [r[:3] for r in got] == [("a", f"  {a} ", "correct"), ("b", "((", "unreadable"), ("b", "0", "wrong"),
                                    ("c", "skip", "skipped"), ("d", "solution", "revealed")]
    assert {r[5:] for r in got} == {(TEMPLATE, "encoders", seed)} and got[0][3:5] == (1.0, 2.0)
    (session,) = rows(path, "SELECT seed, mode, rob1_version FROM sessions")
    assert session == (1, "quiz", __version__)
    assert rows(path, "PRAGMA user_version") == [(SCHEMA_VERSION,)]
    assert rows(path, "PRAGMA journal_mode") == [("wal",)]
    # --no-history records nothing; ROB1_HISTORY chooses the file when --history is not given
    runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--no-history"], input="quit\n")
    assert len(rows(path)) == 5
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1"], input=f"{a}\nquit\n",
                           env={"ROB1_HISTORY": str(path)})
    assert result.exit_code == 0 and len(rows(path)) == 6
    result = runner.invoke(app, ["quiz", "--history", str(path), "--no-history"])
    assert result.exit_code == 2 and "not both" in result.stderr


def test_default_path_is_in_the_user_data_folder(monkeypatch, tmp_path):
    monkeypatch.delenv("ROB1_HISTORY", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    assert default_path() == tmp_path / "rob1" / "history.sqlite3"
    monkeypatch.setenv("ROB1_HISTORY", "~/elsewhere.sqlite3")
    assert default_path().name == "elsewhere.sqlite3" and "~" not in str(default_path())


# The schemas older rob1 versions wrote, frozen here as they shipped (not read from
# MIGRATIONS: editing an old migration must fail these tests, not move them along).
OLD_SCHEMAS = {
    1: """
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
    2: """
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
        points REAL NOT NULL,
        message TEXT NOT NULL DEFAULT ''
    );
    CREATE TABLE sessions (
        id TEXT PRIMARY KEY,
        started TEXT NOT NULL,
        seed INTEGER,
        mode TEXT NOT NULL DEFAULT 'quiz',
        rob1_version TEXT NOT NULL DEFAULT ''
    );
    CREATE INDEX attempts_by_template ON attempts (template, at);
    """,
}
OLD_ATTEMPT = ("INSERT INTO attempts (at, session, template, topic, seed, part, answer, verdict, score, points) "
               "VALUES ('2026-01-05T10:00:00.000000Z', 's1', 'enc', 'encoders', 3, 'a', ' 0,5 ', 'wrong', 0, 2)")


def _database_at(path, version):
    """A database as rob1 with schema ``version`` left it (0: an empty file)."""
    conn = sqlite3.connect(path)
    if version:
        conn.executescript(OLD_SCHEMAS[version])
    conn.execute(f"PRAGMA user_version = {version}")
    conn.commit()
    return conn


def test_the_frozen_schemas_are_the_migrations_steps(tmp_path):
    """Migrating an empty file step by step gives the frozen tables (a guard on the test
    itself: the frozen SQL is what the shipped migrations made)."""
    def tables(conn):
        return {name: [c[1:3] for c in conn.execute(f"PRAGMA table_info({name})")]
                for (name,) in conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}

    for version in OLD_SCHEMAS:
        conn = sqlite3.connect(tmp_path / f"m{version}.sqlite3")
        for script in MIGRATIONS[:version]:
            conn.executescript(script)
        frozen = _database_at(tmp_path / f"f{version}.sqlite3", version)
        assert tables(conn) == tables(frozen), f"schema {version}"
        conn.close()
        frozen.close()


def test_migrations_from_every_older_version_keep_the_attempts(tmp_path):
    for version in range(SCHEMA_VERSION):
        path = tmp_path / f"v{version}.sqlite3"
        conn = _database_at(path, version)
        if version >= 1:
            conn.execute(OLD_ATTEMPT)
            if version >= 2:
                conn.execute("INSERT INTO sessions (id, started) VALUES ('s1', '2026-01-05T10:00:00.000000Z')")
            conn.commit()
        conn.close()
        h = History.open(path)
        records = h.records()
        assert rows(path, "PRAGMA user_version") == [(SCHEMA_VERSION,)]
        if version >= 1:
            assert [(r.answer, r.verdict, r.message, r.at, r.parts) for r in records] == [
                (" 0,5 ", "wrong", "", datetime(2026, 1, 5, 10, tzinfo=UTC), None)]
            assert [s["id"] for s in h.sessions()] == ["s1"]
        h.add(Record(datetime.now(UTC), "s2", "enc", "encoders", 4, "a", "1", "correct", 1.0, 2.0, "Correct.", 4))
        assert len(h.records()) == 1 + (version >= 1) and h.records()[-1].parts == 4
        h.close()


def test_a_failed_migration_leaves_the_database_as_it_was(tmp_path, monkeypatch):
    path = tmp_path / "v1.sqlite3"
    _database_at(path, 1).close()
    import grader.practice.history as history

    monkeypatch.setattr(history, "MIGRATIONS", MIGRATIONS[:-1] + (MIGRATIONS[-1] + "\nCREATE TABLE sessions (x);",))
    conn = sqlite3.connect(path, isolation_level=None)
    with pytest.raises(sqlite3.OperationalError):
        migrate(conn)
    assert conn.execute("PRAGMA user_version").fetchone() == (1,)
    assert not conn.execute("SELECT name FROM sqlite_master WHERE name = 'sessions'").fetchall()


@pytest.mark.parametrize("version", range(SCHEMA_VERSION))
def test_a_second_rob1_migrating_at_once_finds_the_file_current(tmp_path, version):
    """Two rob1 open an old file at once: the second waits for the first's migration
    and then finds the file current; it replays nothing ("table attempts already
    exists", "duplicate column" before the fix) and its history is not called broken."""
    path = tmp_path / f"v{version}.sqlite3"
    _database_at(path, version).close()
    first = sqlite3.connect(path, isolation_level=None)
    first.execute("BEGIN IMMEDIATE")  # the first rob1, migrating
    outcome = []

    def second():
        try:
            outcome.append(migrate(sqlite3.connect(path, timeout=10, isolation_level=None)))
        except Exception as exc:  # noqa: BLE001 -- the test reports it
            outcome.append(exc)

    thread = threading.Thread(target=second)
    thread.start()
    time.sleep(0.3)  # the second has looked at the file and waits for the lock
    for script in MIGRATIONS[version:]:
        for statement in script.split(";"):
            if statement.strip():
                first.execute(statement)
    first.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
    first.execute("COMMIT")
    thread.join(10)
    assert outcome == [SCHEMA_VERSION]
    History.open(path).close()


def test_rob1_processes_opening_a_new_history_at_once_all_succeed(tmp_path):
    """The reviewer's race through real processes: several rob1 open the same new file
    at the same moment; every one gets a usable history."""
    import multiprocessing

    ctx = multiprocessing.get_context("fork")
    for round_ in range(3):
        path = tmp_path / f"race{round_}.sqlite3"
        with ctx.Pool(3) as pool:
            said = pool.map(_open_and_close, [(str(path), time.time() + 0.2)] * 3)
        assert said == ["ok"] * 3


def _open_and_close(args):
    path, start = args
    while time.time() < start:
        pass
    try:
        History.open(path).close()
    except HistoryError as exc:
        return str(exc)
    return "ok"


@pytest.mark.parametrize("damage, said", [
    ("garbage", "cannot use the practice history"),
    ("newer", "written by a newer rob1"),
    ("foreign", "not a rob1 history"),
])
def test_an_unusable_history_never_stops_a_quiz(tmp_path, damage, said):
    path = tmp_path / "h.sqlite3"
    if damage == "garbage":
        path.write_bytes(b"this is not a database\0" * 100)
    else:
        conn = sqlite3.connect(path)
        conn.execute("CREATE TABLE notes (x)" if damage == "foreign" else "PRAGMA user_version = 99")
        conn.commit()
        conn.close()
    before = path.read_bytes()
    a = right_answers()[0]
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path), "--json"],
                           input=f"{a}\nquit\n")
    assert result.exit_code == 0
    assert said in result.stderr and "the quiz goes on" in result.stderr and "Correct." in result.stderr
    data = json.loads(result.stdout)
    assert data["history"] is None and data["questions"][0]["parts"][0]["earned"] == 2
    assert path.read_bytes() == before  # left alone
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert result.exit_code == 1 and said in result.stderr


def test_a_locked_history_never_stops_a_quiz(tmp_path):
    path = tmp_path / "h.sqlite3"
    History.open(path).close()
    holder = sqlite3.connect(path, isolation_level=None)
    holder.execute("BEGIN EXCLUSIVE")  # another process writing
    try:
        a, b, _, _ = right_answers()
        result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path)],
                               input=f"{a}\n{b}\nquit\n")
    finally:
        holder.execute("ROLLBACK")
        holder.close()
    assert result.exit_code == 0
    assert "not recorded" in result.stderr and "locked" in result.stderr and result.stdout.count("Correct.") == 2
    assert result.stderr.count("rob1: ") == 1  # warned once, not at every answer


# -- rob1 progress ---------------------------------------------------------------------

@pytest.fixture
def local_noon(monkeypatch):
    """Pin the clock's local time zone so that now is between 12:00 and 13:00 local time
    (a fixed offset, no summer time): a test that counts local days, with records a few
    minutes from now, can then never cross midnight. Yields that zone."""
    offset = 12 - datetime.now(UTC).hour  # -11 to +12 hours
    monkeypatch.setenv("TZ", f"NOON{-offset:+d}")  # POSIX: the offset west of UTC
    time.tzset()
    yield timezone(timedelta(hours=offset))
    monkeypatch.undo()
    time.tzset()


def test_local_noon_pins_the_local_time(local_noon):
    local = datetime.now().astimezone()
    assert local.utcoffset() == local_noon.utcoffset(None) and local.hour == 12


def synthetic(path, now):
    """Three days in a row up to today, a gap, and an older day: encoders mostly right,
    rotations mostly wrong."""
    h = History.open(path)
    n = 0
    for days_ago, topic, template, verdicts in [
        (9, "rotations", "rpy-rotation-and-angles", ["wrong", "wrong"]),
        (2, "encoders", TEMPLATE, ["correct", "correct"]),
        (1, "rotations", "rpy-rotation-and-angles", ["correct", "wrong"]),
        (0, "encoders", TEMPLATE, ["correct", "partial"]),
    ]:
        at = now - timedelta(days=days_ago)
        for part, verdict in zip("ab", verdicts):
            n += 1
            score = {"correct": 1.0, "partial": 0.5, "wrong": 0.0}[verdict]
            h.add(Record(at + timedelta(seconds=n), f"s{days_ago}", template, topic, days_ago, part,
                         f"answer {n}", verdict, score, 2.0))
    h.add(Record(now + timedelta(seconds=99), "s0", TEMPLATE, "encoders", 0, "c", "((", "unreadable", 0.0, 2.0))
    h.close()


def test_progress_figures_from_a_synthetic_history(tmp_path, local_noon):
    path = tmp_path / "h.sqlite3"
    now = datetime.now(UTC).replace(microsecond=0)
    synthetic(path, now)
    h = History.open(path)
    p = progress(h.records(), now=now + timedelta(minutes=5), recent=3)
    h.close()
    by = {t.topic: t for t in p.topics}
    assert (by["encoders"].parts, by["encoders"].correct, by["encoders"].accuracy) == (4, 3, 0.875)
    assert (by["rotations"].parts, by["rotations"].accuracy, by["rotations"].last_week) == (4, 0.25, 0.5)
    assert p.streak == 3 and p.longest_streak == 3 and p.days == 4 and p.sessions == 4
    assert [r.answer for r in p.recent] == ["((", "answer 8", "answer 7"]
    assert sum(len(t.weeks) for t in p.topics) >= 3


def test_progress_counts_the_days_of_the_time_zone_given():
    """23:30 UTC and 00:30 UTC the next day: two days in UTC, one in UTC+1 (both are
    00:30 and 01:30 of the same local day there)."""
    t = datetime(2026, 1, 5, 23, 30, tzinfo=UTC)
    rs = [Record(t + timedelta(hours=h), f"s{h}", TEMPLATE, "encoders", h, "a", "1", "correct", 1.0, 2.0)
          for h in (0, 1)]
    assert progress(rs, now=t + timedelta(hours=1), tz=UTC).days == 2
    plus_one = progress(rs, now=t + timedelta(hours=1), tz=timezone(timedelta(hours=1)))
    assert plus_one.days == 1 and plus_one.last_day.isoformat() == "2026-01-06"


def test_streak_counts_consecutive_days_up_to_today_or_yesterday():
    d = datetime(2026, 3, 10).date()
    assert streaks({d - timedelta(n) for n in (1, 2, 3, 7)}, d) == (3, 3)
    assert streaks({d - timedelta(n) for n in (2, 3)}, d) == (0, 2)


def test_progress_command(tmp_path, local_noon):
    path = tmp_path / "h.sqlite3"
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert result.exit_code == 0 and "No practice history" in result.stdout and not path.exists()
    synthetic(path, datetime.now(UTC).replace(microsecond=0) - timedelta(minutes=5))
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert "Streak: 3 day(s) in a row (longest 3); 4 day(s) practised in 4 session(s)" in out
    assert "encoders\t4\t3\t88%" in out and "rotations\t4\t1\t25%\t50%" in out
    assert "# The last 9 attempt(s)" in out  # all of them
    data = json.loads(runner.invoke(app, ["progress", "--history", str(path), "--json", "--recent", "2",
                                          "--topic", "rotations"]).stdout)  # a topic of the history
    assert [t["topic"] for t in data["topics"]] == ["rotations"] and data["topics"][0]["accuracy"] == 0.25
    assert [r["answer"] for r in data["recent"]] == ["answer 6", "answer 5"] and data["streak"] == 1


def test_progress_with_a_topic_of_neither_bank_nor_history_is_a_usage_error(tmp_path):
    path = tmp_path / "h.sqlite3"
    for _ in range(2):  # no history yet, then one
        result = runner.invoke(app, ["progress", "--topic", "nosuch", "--history", str(path)])
        assert result.exit_code == 2, result.output
        assert "unknown topic 'nosuch'; topics: motors, " in result.stderr and "encoders" in result.stderr
        History.open(path).close()
    result = runner.invoke(app, ["progress", "--topic", "encoders", "--history", str(path)])
    assert result.exit_code == 0 and "No answered part yet in topic encoders." in result.stdout


# -- rows that cannot be read ---------------------------------------------------------

def _one_attempt_history(path, **change):
    """A history of one quiz (part a right, then quit), with ``column=value`` written
    over every attempt as another program might."""
    a = right_answers()[0]
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path)],
                           input=f"{a}\nquit\n")
    assert result.exit_code == 0, result.output
    with sqlite3.connect(path) as conn:
        for column, value in change.items():
            conn.execute(f"UPDATE attempts SET {column} = ?", (value,))


def _strict_json(text):
    def refuse(constant):
        raise AssertionError(f"{constant} is not JSON")

    return json.loads(text, parse_constant=refuse)


@pytest.mark.parametrize("column, value, said", [
    ("at", "2026-12-17 x", "its time '2026-12-17 x' is not an ISO 8601 time"),
    ("score", math.inf, "its score inf is not in [0, 1]"),
    ("score", 1.5, "its score 1.5 is not in [0, 1]"),
    ("score", "lots", "its score 'lots' is not a number"),
    ("answer", b"\x00\xff", "its answer b'\\x00\\xff' is not text"),
])
def test_a_row_that_cannot_be_read_is_left_out_with_one_warning(tmp_path, column, value, said):
    path = tmp_path / "h.sqlite3"
    _one_attempt_history(path, **{column: value})
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "2", "--history", str(path)],
                           input="0\nquit\n")  # a good attempt (wrong) beside the bad one
    assert result.exit_code == 0 and "rob1:" not in result.stderr
    result = runner.invoke(app, ["progress", "--history", str(path), "--json"])
    assert result.exit_code == 0, result.output
    data = _strict_json(result.stdout)
    assert [r["answer"] for r in data["recent"]] == ["0"] and data["topics"][0]["accuracy"] == 0.0
    assert result.stderr.count("rob1: ") == 1 and said in result.stderr and "left out" in result.stderr
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert result.exit_code == 0 and "encoders\t1\t0\t0%" in result.stdout
    # the review starts (it chooses as if the row were not there) and says why once
    result = runner.invoke(app, ["quiz", "--review", "--topic", "encoders", "--history", str(path), "--json"],
                           input="quit\n")
    assert result.exit_code == 0, result.output
    assert _strict_json(result.stdout)["review"] and said in result.stderr


def test_a_time_without_a_zone_is_read_as_utc(tmp_path):
    path = tmp_path / "h.sqlite3"
    _one_attempt_history(path, at="2026-01-05T10:00:00")
    h = History.open(path)
    assert [r.at for r in h.records()] == [datetime(2026, 1, 5, 10, tzinfo=UTC)] and not h.skipped
    h.close()


def test_json_output_is_strict(capsys):
    from grader.output import emit_json

    emit_json({"x": 1.5})
    assert json.loads(capsys.readouterr().out) == {"x": 1.5}
    for bad in (math.inf, math.nan):
        with pytest.raises(ValueError):
            emit_json({"x": bad})


# -- what a quiz records ----------------------------------------------------------------

def test_solution_records_the_parts_not_asked_as_revealed(tmp_path):
    """solution at part b: the history has all four parts (c and d revealed, not
    asked), so progress counts 1 right of 4 parts, as the quiz's summary scores it."""
    path = tmp_path / "h.sqlite3"
    a = right_answers()[0]
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path)],
                           input=f"{a}\nsolution\n")
    assert result.exit_code == 0, result.output
    got = rows(path, "SELECT part, answer, verdict, score, message, parts FROM attempts ORDER BY id")
    assert [r[:4] for r in got] == [("a", a, "correct", 1.0), ("b", "solution", "revealed", 0.0),
                                    ("c", "", "revealed", 0.0), ("d", "", "revealed", 0.0)]
    assert {r[4] for r in got[2:]} == {"not asked: the solution was shown"} and {r[5] for r in got} == {4}
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert "encoders\t4\t1\t25%" in result.stdout


def test_the_quiz_closes_its_history_even_when_the_session_fails(tmp_path, monkeypatch):
    from grader.practice import PracticeSession
    from grader.practice.history import History as H

    closed = []
    monkeypatch.setattr(H, "close", lambda self: (closed.append(self.path), self.conn.close()))

    def broken(self):
        raise RuntimeError("boom")

    monkeypatch.setattr(PracticeSession, "run", broken)
    path = tmp_path / "h.sqlite3"
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path)])
    assert result.exit_code == 1 and "internal error (RuntimeError: boom)" in result.stderr
    assert closed == [path]


def test_history_error_names_the_file(tmp_path):
    with pytest.raises(HistoryError, match="no practice history at"):
        History.open(tmp_path / "none.sqlite3", create=False)


def test_rob1_reads_and_extends_a_version_1_history(tmp_path):
    path = tmp_path / "old.sqlite3"
    conn = _database_at(path, 1)
    conn.execute("INSERT INTO attempts (at, session, template, topic, seed, part, answer, verdict, score, points) "
                 "VALUES ('2026-01-05T10:00:00.000000Z', 'old', ?, 'encoders', 3, 'a', '9 bits', 'correct', 1, 2)",
                 (TEMPLATE,))
    conn.commit()
    conn.close()
    data = json.loads(runner.invoke(app, ["progress", "--history", str(path), "--json"]).stdout)
    assert [(r["answer"], r["session"]) for r in data["recent"]] == [("9 bits", "old")]
    a = right_answers()[0]
    result = runner.invoke(app, ["quiz", "--template", TEMPLATE, "--seed", "1", "--history", str(path)],
                           input=f"{a}\nquit\n")
    assert result.exit_code == 0 and "rob1:" not in result.stderr
    data = json.loads(runner.invoke(app, ["progress", "--history", str(path), "--json"]).stdout)
    assert data["sessions"] == 2 and data["topics"][0]["parts"] == 2
    assert rows(path, "PRAGMA user_version") == [(SCHEMA_VERSION,)]
