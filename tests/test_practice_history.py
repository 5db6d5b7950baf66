"""The practice history (SQLite): what rob1 quiz records, the schema's migrations from
older databases, and a corrupted, locked, foreign or newer file that never stops a quiz;
then rob1 progress over a synthetic history."""

import json
import sqlite3
from datetime import UTC, datetime, timedelta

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


def _database_at(path, version):
    """A database as rob1 with schema ``version`` left it."""
    conn = sqlite3.connect(path)
    for script in MIGRATIONS[:version]:
        conn.executescript(script)
    conn.execute(f"PRAGMA user_version = {version}")
    conn.commit()
    return conn


def test_migrations_from_every_older_version_keep_the_attempts(tmp_path):
    for version in range(SCHEMA_VERSION):
        path = tmp_path / f"v{version}.sqlite3"
        conn = _database_at(path, version)
        if version >= 1:
            conn.execute("INSERT INTO attempts (at, session, template, topic, seed, part, answer, verdict, score, "
                         "points) VALUES ('2026-01-05T10:00:00.000000Z', 's1', 'enc', 'encoders', 3, 'a', ' 0,5 ', "
                         "'wrong', 0, 2)")
            conn.commit()
        conn.close()
        h = History.open(path)
        records = h.records()
        assert rows(path, "PRAGMA user_version") == [(SCHEMA_VERSION,)]
        if version >= 1:
            assert [(r.answer, r.verdict, r.message, r.at) for r in records] == [
                (" 0,5 ", "wrong", "", datetime(2026, 1, 5, 10, tzinfo=UTC))]
            assert [s["id"] for s in h.sessions()] == ["s1"]
        h.add(Record(datetime.now(UTC), "s2", "enc", "encoders", 4, "a", "1", "correct", 1.0, 2.0, "Correct."))
        assert len(h.records()) == 1 + (version >= 1)
        h.close()


def test_a_failed_migration_leaves_the_database_as_it_was(tmp_path, monkeypatch):
    path = tmp_path / "v1.sqlite3"
    _database_at(path, 1).close()
    import grader.practice.history as history

    monkeypatch.setattr(history, "MIGRATIONS", (MIGRATIONS[0], MIGRATIONS[1] + "\nCREATE TABLE sessions (x);"))
    conn = sqlite3.connect(path, isolation_level=None)
    with pytest.raises(sqlite3.OperationalError):
        migrate(conn)
    assert conn.execute("PRAGMA user_version").fetchone() == (1,)
    assert not conn.execute("SELECT name FROM sqlite_master WHERE name = 'sessions'").fetchall()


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

NOW = datetime.now(UTC).replace(microsecond=0)


def synthetic(path):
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
        at = NOW - timedelta(days=days_ago)
        for part, verdict in zip("ab", verdicts):
            n += 1
            score = {"correct": 1.0, "partial": 0.5, "wrong": 0.0}[verdict]
            h.add(Record(at + timedelta(seconds=n), f"s{days_ago}", template, topic, days_ago, part,
                         f"answer {n}", verdict, score, 2.0))
    h.add(Record(NOW + timedelta(seconds=99), "s0", TEMPLATE, "encoders", 0, "c", "((", "unreadable", 0.0, 2.0))
    h.close()


def test_progress_figures_from_a_synthetic_history(tmp_path):
    path = tmp_path / "h.sqlite3"
    synthetic(path)
    h = History.open(path)
    p = progress(h.records(), now=NOW + timedelta(minutes=5), recent=3)
    h.close()
    by = {t.topic: t for t in p.topics}
    assert (by["encoders"].parts, by["encoders"].correct, by["encoders"].accuracy) == (4, 3, 0.875)
    assert (by["rotations"].parts, by["rotations"].accuracy, by["rotations"].last_week) == (4, 0.25, 0.5)
    assert p.streak == 3 and p.longest_streak == 3 and p.days == 4 and p.sessions == 4
    assert [r.answer for r in p.recent] == ["((", "answer 8", "answer 7"]
    assert sum(len(t.weeks) for t in p.topics) >= 3


def test_streak_counts_consecutive_days_up_to_today_or_yesterday():
    d = datetime(2026, 3, 10).date()
    assert streaks({d - timedelta(n) for n in (1, 2, 3, 7)}, d) == (3, 3)
    assert streaks({d - timedelta(n) for n in (2, 3)}, d) == (0, 2)


def test_progress_command(tmp_path):
    path = tmp_path / "h.sqlite3"
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert result.exit_code == 0 and "No practice history" in result.stdout and not path.exists()
    synthetic(path)
    result = runner.invoke(app, ["progress", "--history", str(path)])
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert "Streak: 3 day(s) in a row (longest 3); 4 day(s) practised in 4 session(s)" in out
    assert "encoders\t4\t3\t88%" in out and "rotations\t4\t1\t25%\t50%" in out
    assert "# The last 9 attempt(s)" in out  # all of them
    data = json.loads(runner.invoke(app, ["progress", "--history", str(path), "--json", "--recent", "2",
                                          "--topic", "rotations"]).stdout)
    assert [t["topic"] for t in data["topics"]] == ["rotations"] and data["topics"][0]["accuracy"] == 0.25
    assert [r["answer"] for r in data["recent"]] == ["answer 6", "answer 5"] and data["streak"] == 1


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
