"""Spaced review by Leitner boxes over a synthetic history: the boxes, the order (due,
then new by topic weakness, then not yet due), determinism, and rob1 quiz --review."""

import json
from datetime import UTC, datetime, timedelta

from typer.testing import CliRunner

from grader.bank import Bank
from grader.cli import app
from grader.practice.history import History, Record
from grader.practice.review import INTERVALS, cards, choose_review, review_order

BANK = Bank.bundled()
runner = CliRunner()
T0 = datetime(2026, 3, 2, 9, tzinfo=UTC)


def asked(template, topic, when, *verdicts, session=None):
    """The records of one question asked at ``when``, one verdict per part."""
    session = session or f"{template}@{when.isoformat()}"
    return [Record(when + timedelta(seconds=i), session, template, topic, 1, chr(97 + i), "x", v,
                   1.0 if v == "correct" else 0.0, 1.0) for i, v in enumerate(verdicts)]


def test_boxes_go_up_when_right_and_back_to_one_when_wrong():
    history = (asked("enc", "encoders", T0, "correct", "correct")
               + asked("enc", "encoders", T0 + timedelta(days=1), "correct", "correct")
               + asked("enc", "encoders", T0 + timedelta(days=4), "correct", "correct")
               + asked("rot", "rotations", T0, "correct", "correct")
               + asked("rot", "rotations", T0 + timedelta(days=2), "correct", "skipped"))
    c = cards(history)
    assert (c["enc"].box, c["enc"].right, c["enc"].wrong) == (4, 3, 0)
    assert c["enc"].due == T0 + timedelta(days=4 + INTERVALS[3], seconds=1)
    assert (c["rot"].box, c["rot"].wrong) == (1, 1)  # a skipped part is not right
    many = [r for d in range(10) for r in asked("enc", "encoders", T0 + timedelta(days=30 * d), "correct")]
    assert cards(many)["enc"].box == len(INTERVALS)  # the top box holds


class T:
    def __init__(self, id, topic):
        self.id, self.topic = id, topic


def test_order_due_then_new_by_weak_topic_then_not_due():
    ts = [T("a", "x"), T("b", "x"), T("c", "y"), T("d", "z"), T("e", "x")]
    history = (asked("a", "x", T0, "correct") + asked("b", "x", T0, "wrong")
               + asked("c", "y", T0, "correct") + asked("c", "y", T0 + timedelta(days=1), "correct"))
    now = T0 + timedelta(days=1, hours=2)
    order = review_order(ts, history, now=now, seed=3)
    ids = [t.id for t, _ in order]
    # b wrong (box 1, due), a right once (box 2, due a day later: now); then the new ones, e in topic x
    # (50 % right) and d in topic z (never practised: counted 50 %), in the tie-break's order; c last,
    # in box 3 and not due for 3 days
    assert ids[:2] == ["b", "a"] and ids[-1] == "c" and set(ids[2:4]) == {"d", "e"}
    assert order[0][1] == "due (box 1 of 5: answered wrongly last time)"
    assert order[-1][1].startswith("due 2026-03-06 (box 3 of 5)")
    assert order == review_order(ts, history, now=now, seed=3)  # deterministic
    history += asked("a", "x", T0 + timedelta(hours=1), "wrong") + asked("b", "x", T0 + timedelta(hours=1), "wrong")
    ids = [t.id for t, _ in review_order(ts, history, now=now, seed=3)]
    assert ids.index("e") < ids.index("d")  # topic x is now 25 % right: its new template comes before z's


def test_new_templates_of_weak_topics_come_first():
    ts = [T("new-x", "x"), T("new-y", "y"), T("old-x", "x"), T("old-y", "y")]
    history = (asked("old-x", "x", T0, "wrong", "wrong") + asked("old-y", "y", T0, "correct", "correct"))
    now = T0 + timedelta(hours=1)
    for seed in range(5):
        ids = [t.id for t, _ in review_order(ts, history, now=now, seed=seed)]
        assert ids == ["old-x", "new-x", "new-y", "old-y"]


def test_choose_review_draws_new_variants_deterministically():
    history = asked("multiturn-encoder-sizing", "encoders", T0, "wrong")
    now = T0 + timedelta(hours=1)
    a = choose_review(BANK, history, topic="encoders", count=3, seed=7, now=now)
    assert a[0][0].id == "multiturn-encoder-sizing" and all(t.topic == "encoders" for t, _, _ in a)
    assert [(t.id, s) for t, s, _ in a] == [(t.id, s) for t, s, _ in
                                            choose_review(BANK, history, topic="encoders", count=3, seed=7, now=now)]
    assert len({t.id for t, _, _ in a}) == 3


def test_quiz_review_through_rob1(tmp_path):
    path = tmp_path / "h.sqlite3"
    h = History.open(path)
    yesterday = datetime.now(UTC) - timedelta(days=1)
    for r in (asked("multiturn-encoder-sizing", "encoders", yesterday, "wrong", "correct")
              + asked("absolute-encoder-reduction", "encoders", yesterday, *["correct"] * 4)):
        h.add(r)
    h.close()
    args = ["quiz", "--review", "--topic", "encoders", "--count", "2", "--seed", "4", "--history", str(path), "--json"]
    result = runner.invoke(app, args, input="quit\n")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["review"][0] == {"template": "multiturn-encoder-sizing",
                                 "why": "due (box 1 of 5: answered wrongly last time)"}
    assert data["review"][1]["why"] == "new (topic encoders)"  # absolute-encoder-reduction: box 2, due today
    assert data["questions"][0]["template"] == "multiturn-encoder-sizing"
    assert "Review: multiturn-encoder-sizing (due" in result.stderr
    assert json.loads(runner.invoke(app, args, input="quit\n").stdout)["review"] == data["review"]
    h = History.open(path)
    assert [s["mode"] for s in h.sessions()][-1] == "review"
    h.close()
    result = runner.invoke(app, ["quiz", "--review", "--template", "gray-code-multiturn", "--no-history"])
    assert result.exit_code == 2 and "--review chooses the templates itself" in result.stderr
