"""Spaced review by Leitner boxes over a synthetic history: the boxes, the order (due,
then new by topic weakness, then not yet due), determinism, and rob1 quiz --review."""

import json
from datetime import UTC, datetime, timedelta, timezone

from test_practice_history import local_noon  # noqa: F401 -- a fixture: the local time pinned to noon
from typer.testing import CliRunner

from grader.bank import Bank
from grader.cli import app
from grader.practice import choose_questions
from grader.practice.history import History, Record
from grader.practice.review import INTERVALS, cards, choose_review, review_order

BANK = Bank.bundled()
runner = CliRunner()
T0 = datetime(2026, 3, 2, 9, tzinfo=UTC)


def asked(template, topic, when, *verdicts, session=None, size=None):
    """The records of one question asked at ``when``, one verdict per part (``size``: the
    question's number of parts, recorded; None as in a history older than schema 3)."""
    session = session or f"{template}@{when.isoformat()}"
    return [Record(when + timedelta(seconds=i), session, template, topic, 1, chr(97 + i), "x", v,
                   1.0 if v == "correct" else 0.0, 1.0, "", size) for i, v in enumerate(verdicts)]


def test_boxes_go_up_when_right_and_back_to_one_when_wrong():
    history = (asked("enc", "encoders", T0, "correct", "correct")
               + asked("enc", "encoders", T0 + timedelta(days=1), "correct", "correct")
               + asked("enc", "encoders", T0 + timedelta(days=4), "correct", "correct")
               + asked("rot", "rotations", T0, "correct", "correct")
               + asked("rot", "rotations", T0 + timedelta(days=2), "correct", "skipped"))
    c = cards(history, tz=UTC)
    assert (c["enc"].box, c["enc"].right, c["enc"].wrong) == (4, 3, 0)
    assert c["enc"].due == T0 + timedelta(days=4 + INTERVALS[3], seconds=1)
    assert (c["rot"].box, c["rot"].wrong) == (1, 1)  # a skipped part is not right
    many = [r for d in range(10) for r in asked("enc", "encoders", T0 + timedelta(days=30 * d), "correct")]
    assert cards(many, tz=UTC)["enc"].box == len(INTERVALS)  # the top box holds


def test_a_question_counts_right_only_when_every_part_was_decided_right():
    """Part a right, then quit: the question was not answered right (its other parts
    were never reached), as the recorded part count or, in an old history, the
    template's says. Each question is asked on the day it is due (days 0, 1, 4, 11)."""
    days = (0, 1, 4, 11)
    quit_after_a = [r for d in days for r in asked("enc", "encoders", T0 + timedelta(days=d), "correct", size=4)]
    assert (cards(quit_after_a, tz=UTC)["enc"].box, cards(quit_after_a, tz=UTC)["enc"].right) == (1, 0)
    old = [r for d in days for r in asked("enc", "encoders", T0 + timedelta(days=d), "correct")]
    assert cards(old, tz=UTC)["enc"].box == 5  # the part count unknown: the recorded parts are all
    assert cards(old, {"enc": 4}, tz=UTC)["enc"].box == 1  # known from the template
    whole = [r for d in days for r in asked("enc", "encoders", T0 + timedelta(days=d), *["correct"] * 4, size=4)]
    assert cards(whole, tz=UTC)["enc"].box == 5


def test_cramming_does_not_promote_a_card_before_it_is_due():
    """Right four times within an hour: box 2 (due the next day), not box 5; right
    again the next day (by the calendar day: at 08:00 after 09:00 the day before) it
    goes up to box 3, due three days later."""
    cram = [r for m in range(4) for r in asked("enc", "encoders", T0 + timedelta(minutes=10 * m), "correct")]
    c = cards(cram, tz=UTC)["enc"]
    assert (c.box, c.right, c.due_day(UTC).isoformat()) == (2, 4, "2026-03-03")
    c = cards(cram + asked("enc", "encoders", T0 + timedelta(hours=23), "correct"), tz=UTC)["enc"]
    assert (c.box, c.due_day(UTC).isoformat()) == (3, "2026-03-06")
    c = cards(cram + asked("enc", "encoders", T0 + timedelta(hours=2), "wrong"), tz=UTC)["enc"]
    assert c.box == 1  # wrong, due or not, goes back to box 1


def test_review_reasons_give_local_days():
    """Practised at 23:30 UTC on March 2, right: due a day later, on March 3 in UTC but
    on March 4 in UTC+2 (where it was practised on March 3)."""
    ts = [T("a", "x")]
    history = asked("a", "x", datetime(2026, 3, 2, 23, 30, tzinfo=UTC), "correct")
    now = datetime(2026, 3, 2, 23, 45, tzinfo=UTC)
    assert review_order(ts, history, now=now, tz=UTC)[0][1] == "due 2026-03-03 (box 2 of 5)"
    assert review_order(ts, history, now=now, tz=timezone(timedelta(hours=2)))[0][1] == "due 2026-03-04 (box 2 of 5)"
    # due by the day: on March 3 at 00:10 UTC it is due, though not 24 hours have passed
    assert review_order(ts, history, now=now + timedelta(minutes=25), tz=UTC)[0][1] == (
        "due (box 2 of 5: last practised 2026-03-02)")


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


def test_quiz_review_through_rob1(tmp_path, local_noon):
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
    # absolute-encoder-reduction: right yesterday, so in box 2 and due today (by the local day)
    assert data["review"][1] == {"template": "absolute-encoder-reduction", "why": "due (box 2 of 5: last practised "
                                 f"{yesterday.astimezone().date().isoformat()})"}
    assert data["questions"][0]["template"] == "multiturn-encoder-sizing"
    assert "Review: multiturn-encoder-sizing (due" in result.stderr
    assert json.loads(runner.invoke(app, args, input="quit\n").stdout)["review"] == data["review"]
    h = History.open(path)
    assert [s["mode"] for s in h.sessions()][-1] == "review"
    h.close()
    result = runner.invoke(app, ["quiz", "--review", "--template", "gray-code-multiturn", "--no-history"])
    assert result.exit_code == 2 and "--review chooses the templates itself" in result.stderr


def test_quit_after_part_a_four_times_leaves_the_template_in_box_1(tmp_path):
    """The reviewer's case through rob1: part a right, then quit, four times in a row:
    never a question answered right, so box 1 (it was box 5, not due for 14 days); the
    whole question right four times in a minute is box 2 (cramming skips no spacing)."""
    template = "multiturn-encoder-sizing"
    answers = [str(p.expected) for p in choose_questions(BANK, template=template, seed=1)[0].parts]
    for typed, box in ((f"{answers[0]}\nquit\n", 1), ("\n".join(answers) + "\n", 2)):
        path = tmp_path / f"box{box}.sqlite3"
        for _ in range(4):
            result = runner.invoke(app, ["quiz", "--template", template, "--seed", "1", "--history", str(path)],
                                   input=typed)
            assert result.exit_code == 0, result.output
        h = History.open(path)
        card = cards(h.records())[template]
        h.close()
        assert card.box == box and card.right == 4 * (box == 2)


def test_review_says_when_fewer_templates_match_than_asked(tmp_path):
    encoders = sum(t.topic == "encoders" for t in BANK.templates.values())
    result = runner.invoke(app, ["quiz", "--review", "--topic", "encoders", "--count", "50", "--seed", "1",
                                 "--no-history", "--json"], input="quit\n")
    assert result.exit_code == 0, result.output
    assert len(json.loads(result.stdout)["review"]) == encoders
    assert (f"Review: {encoders} question(s), not 50: only {encoders} template(s) match in topic encoders, "
            "and a review asks each template once.") in result.stderr
    result = runner.invoke(app, ["quiz", "--review", "--topic", "encoders", "--count", str(encoders),
                                 "--seed", "1", "--no-history"], input="quit\n")
    assert "not " + str(encoders) not in result.stdout
