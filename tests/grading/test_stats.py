"""Item statistics against values worked by hand and against independent formulas
(the point-biserial's own formula, alpha from covariances, the standard library's
correlation), their undefined cases, and the reading of gradebooks and run files."""

import json
import math
import random
import statistics

import pytest

from grader.grading.runs import PartRecord, RunEntry, RunRecord
from grader.grading.scores import ScoresError, find_sources, read_scores, sheet_from_gradebook, sheet_from_run
from grader.grading.stats import (ItemScore, ItemStats, ScoreSheet, correlation, cronbach_alpha, item_analysis,
                                  item_flags, mean_sd)


def sheet(*rows, mistakes=True):
    """Rows of {part: (earned, points[, mistake][, "blank"|"unreadable"])}."""
    def score(v):
        earned, points, *rest = v
        mistake = next((r for r in rest if r not in ("blank", "unreadable")), None)
        return ItemScore(earned, points, "blank" in rest, "unreadable" in rest, mistake)
    return ScoreSheet(tuple(f"s{i}" for i in range(len(rows))),
                      tuple({k: score(v) for k, v in r.items()} for r in rows),
                      mistakes_known=mistakes, blanks_known=True)


# -- the formulas ---------------------------------------------------------------------

def test_mean_and_population_sd_by_hand():
    assert mean_sd([2, 4, 4, 4, 5, 5, 7, 9]) == (5.0, 2.0)  # the textbook example: sd 2
    assert mean_sd([]) == (None, None) and mean_sd([3]) == (3.0, 0.0)


def test_correlation_worked_by_hand():
    # x = 1..5, y = 2, 4, 5, 4, 5: Sxy = 6, Sxx = 10, Syy = 6, r = 6 / sqrt(60)
    assert correlation([1, 2, 3, 4, 5], [2, 4, 5, 4, 5]) == pytest.approx(6 / math.sqrt(60), abs=1e-12)
    assert correlation([1, 2, 3], [3, 2, 1]) == pytest.approx(-1.0)


def test_correlation_agrees_with_the_standard_library():
    rng = random.Random(3)
    for _ in range(50):
        n = rng.randint(3, 40)
        xs = [rng.choice([0, 0.5, 1, 2]) for _ in range(n)]
        ys = [x + rng.gauss(0, 1) for x in xs]
        if len(set(xs)) > 1:
            assert correlation(xs, ys) == pytest.approx(statistics.correlation(xs, ys), abs=1e-12)


def test_the_point_biserial_of_a_right_wrong_item_is_its_own_formula():
    """r_pb = (M1 - M0) / s * sqrt(p q), s the population sd of the totals."""
    rng = random.Random(5)
    item = [rng.randint(0, 1) for _ in range(30)]
    total = [3 * i + rng.randint(0, 6) for i in item]
    m1 = statistics.fmean(t for t, i in zip(total, item) if i)
    m0 = statistics.fmean(t for t, i in zip(total, item) if not i)
    p = sum(item) / len(item)
    expected = (m1 - m0) / statistics.pstdev(total) * math.sqrt(p * (1 - p))
    assert correlation(item, total) == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize("xs, ys", [([], []), ([1], [2]), ([1, 1, 1], [1, 2, 3]), ([1, 2, 3], [4, 4, 4]),
                                    ([0.1 + 0.2] * 3, [1, 2, 3])])
def test_correlation_is_undefined_not_nan(xs, ys):
    assert correlation(xs, ys) is None


def test_alpha_worked_by_hand():
    # items var 0.1875, 0.25, 0.1875 (sum 0.625); totals 3, 2, 1, 0: var 1.25 -> 3/2 (1 - 0.5) = 0.75
    assert cronbach_alpha([[1, 1, 1], [1, 1, 0], [1, 0, 0], [0, 0, 0]]) == pytest.approx(0.75)


def test_alpha_agrees_with_its_covariance_form():
    """alpha = k c / (v + (k - 1) c), c the mean covariance between items, v their mean variance."""
    rng = random.Random(11)
    ability = [rng.gauss(0, 1) for _ in range(25)]
    rows = [[round(max(0, min(2, 1 + a + rng.gauss(0, 0.8))) * 2) / 2 for _ in range(5)] for a in ability]
    k = 5
    cols = list(zip(*rows))
    cov = [[statistics.covariance(cols[i], cols[j]) for j in range(k)] for i in range(k)]
    v = sum(cov[i][i] for i in range(k)) / k
    c = sum(cov[i][j] for i in range(k) for j in range(k) if i != j) / (k * (k - 1))
    assert cronbach_alpha(rows) == pytest.approx(k * c / (v + (k - 1) * c), abs=1e-12)


@pytest.mark.parametrize("rows", [[], [[1, 2]], [[1], [2]], [[1, 0], [0, 1]], [[1, 2], [1]]])
def test_alpha_is_undefined_for_too_little(rows):
    assert cronbach_alpha(rows) is None


# -- the analysis ---------------------------------------------------------------------

def test_item_analysis_worked_by_hand():
    """Four students, question 1 with parts a (2 points) and b (1 point), question 2 with
    part a (2 points). Totals: 5, 3, 2, 0."""
    s = sheet({"1.a": (2, 2), "1.b": (1, 1), "2.a": (2, 2)},
              {"1.a": (2, 2), "1.b": (0, 1, "swapped"), "2.a": (1, 2)},
              {"1.a": (0, 2, "swapped"), "1.b": (0, 1, "blank"), "2.a": (2, 2)},
              {"1.a": (0, 2, "unreadable"), "1.b": (0, 1, "swapped"), "2.a": (0, 2, "blank")})
    stats = item_analysis(s)
    a = stats.parts[0]
    assert (a.item, a.n, a.points, a.mean, a.sd, a.facility) == ("1.a", 4, 2, 1.0, 1.0, 0.5)
    # 1.a = 2, 2, 0, 0 against totals 5, 3, 2, 0 and rests 3, 1, 2, 0
    assert a.point_biserial == pytest.approx(statistics.correlation([2, 2, 0, 0], [5, 3, 2, 0]))
    assert a.discrimination == pytest.approx(statistics.correlation([2, 2, 0, 0], [3, 1, 2, 0]))
    assert (a.blank, a.unreadable, a.mistakes) == (0, 1, (("1.a", "swapped", 1),))
    q1 = stats.questions[0]
    assert (q1.item, q1.points, q1.mean, q1.answers, q1.blank, q1.unreadable) == ("1", 3, 1.25, 8, 1, 1)
    assert q1.facility == pytest.approx(5 / 12)
    # question 1 = 3, 2, 0, 0; rest = question 2's points 2, 1, 2, 0
    assert q1.discrimination == pytest.approx(statistics.correlation([3, 2, 0, 0], [2, 1, 2, 0]))
    assert q1.mistakes == (("1.b", "swapped", 2), ("1.a", "swapped", 1))
    assert stats.alpha_items == "parts" and stats.alpha_k == 3
    assert stats.alpha == pytest.approx(cronbach_alpha([[2, 1, 2], [2, 0, 1], [0, 0, 2], [0, 0, 0]]))
    assert (stats.mean_total, stats.max_total) == (2.5, 5)
    assert [i.item for i in stats.items] == ["1", "1.a", "1.b", "2", "2.a"]
    data = stats.to_dict()
    assert data["questions"][0]["mistakes"][0] == {"part": "1.b", "feedback": "swapped", "count": 2, "share": 0.5}
    assert data["parts"][0]["blank_or_unreadable_share"] == 0.25


def test_degenerate_items_give_null_never_nan():
    s = sheet({"1.a": (2, 2), "1.b": (0, 1)}, {"1.a": (2, 2), "1.b": (1, 1)})
    stats = item_analysis(s)
    a, b = stats.parts
    assert a.discrimination is None and a.point_biserial is None and a.sd == 0
    assert any("every student scored the same" in f for f in a.flags)
    # 1.b's rest is 1.a, constant: the corrected one is undefined, the plain one is 1
    assert b.discrimination is None and b.point_biserial == pytest.approx(1.0)
    json.dumps(stats.to_dict(), allow_nan=False)  # raises on a NaN
    one = item_analysis(sheet({"1.a": (1, 2)}))
    assert one.parts[0].discrimination is None and one.alpha is None and one.parts[0].flags == ()
    json.dumps(one.to_dict(), allow_nan=False)


def test_alpha_over_questions_when_variants_have_different_parts():
    s = sheet({"1.a": (2, 2), "2.a": (1, 1)}, {"1.b": (1, 2), "2.a": (0, 1)}, {"1.a": (0, 2), "2.a": (0, 1)})
    stats = item_analysis(s)
    assert (stats.alpha_items, stats.alpha_k) == ("questions", 2)
    assert [(p.item, p.n) for p in stats.parts] == [("1.a", 2), ("1.b", 1), ("2.a", 3)]


def test_flags_say_why_an_item_is_worth_a_look():
    def item(d, facility, blank=0):
        return ItemStats("1.a", "part", 20, 2.0, 2 * facility, 0.5, facility, d, d, 20, blank, 0)
    assert item_flags(item(0.5, 0.5)) == ()
    assert "low discrimination (0.15 < 0.2)" in item_flags(item(0.15, 0.5))
    assert item_flags(item(-0.3, 0.5))[0].startswith("negative discrimination (-0.30)")
    assert item_flags(item(0.5, 0.95)) == ("very easy (facility 0.95)",)
    assert item_flags(item(0.5, 0.05)) == ("very hard (facility 0.05)",)
    assert item_flags(item(0.5, 0.5, blank=6)) == ("30% of the answers blank or unreadable",)
    assert item_flags(item(None, 0.5)) == ()  # undefined for a reason of the other side: no claim


def test_the_plain_discrimination_flatters_an_item_and_either_can_be_the_one_flagged():
    """Two unrelated right/wrong parts: each is half the total, so item-total is 0.71,
    while item-rest (the other part) is 0: only the corrected one sees it."""
    s = sheet(*({"1.a": (a, 1), "1.b": (b, 1)} for a, b in [(0, 0), (1, 0), (0, 1), (1, 1)]))
    corrected, plain = item_analysis(s).parts[0], item_analysis(s, shown="plain").parts[0]
    assert corrected.discrimination == pytest.approx(0) and plain.point_biserial == pytest.approx(math.sqrt(0.5))
    assert "low discrimination (0.00 < 0.2)" in corrected.flags and plain.flags == ()
    with pytest.raises(ValueError, match="corrected' or 'plain"):
        item_analysis(s, shown="other")


# -- reading scores -------------------------------------------------------------------

def test_a_gradebook_alone_gives_points_and_leaves_absent_students_out():
    text = ("student,exam,variant,1.a,1.b,2.a,total,max,percent,status\n"
            "s1,e,1,2,1,0,3,5,60,graded\n"
            "'=x,e,2,0,1,2,3,5,60,\n"
            "s3,e,3,,,,,,,absent\n"
            "s4,e,4,,,,,,,\n"
            "s5,e,5,1,oops,2,3,5,60,graded\n"
            "s6,e,6,1,1,1,3,5,60,Absent\n")
    s = sheet_from_gradebook(text, "g.csv")
    assert s.students == ("s1", "=x") and s.left_out == ("s3", "s4", "s6")
    assert s.problems == ("g.csv, row 6, column 1.b: 'oops' is not a number of points (at most 1e+06); the row "
                          "was skipped",)
    for cell in ("nan", "inf", "-1e300"):
        assert sheet_from_gradebook(f"student,1.a\ns1,{cell}\n").problems[0].startswith(
            "<gradebook>, row 2, column 1.a: ")
    assert s.rows[0]["1.b"] == ItemScore(1.0, None) and not s.mistakes_known and not s.blanks_known
    stats = item_analysis(s)
    assert stats.parts[0].facility is None and stats.parts[0].points is None and stats.parts[0].blank is None
    assert "gradebook alone" in s.notes[0]


@pytest.mark.parametrize("text, words", [("", "no 'student' column"), ("name,1.a\nx,1\n", "no 'student' column"),
                                         ("student,total\ns1,3\n", "no column is a part key"),
                                         ("student,1.a\ns1," + "9" * 200_000 + "\n", "line 2: field larger")])
def test_a_file_that_is_no_gradebook_is_refused(text, words):
    with pytest.raises(ScoresError, match=words):
        sheet_from_gradebook(text)


def run_of(*entries):
    return RunRecord("e", "e", "/bank", "/g.csv", "/g-feedback", tuple(entries))


def test_a_run_gives_maxima_blanks_and_mistakes():
    e1 = RunEntry("s1", "e", 1, None, {"1.a": "3", "1.b": "  "},
                  parts={"1.a": PartRecord(2, 0, 0, None, "swapped", False),
                         "1.b": PartRecord(1, 0, 0, None, None, False)})
    e2 = RunEntry("s2", "e", 2, None, {"1.a": "2*(3"},
                  parts={"1.a": PartRecord(2, 0, 0, None, None, True), "1.b": PartRecord(1, 0, 0, None, None, False)})
    absent = RunEntry("s3", "e", 3, None, {}, parts={})
    s = sheet_from_run(run_of(e1, e2, absent))
    assert s.students == ("s1", "s2") and s.left_out == ("s3",) and s.mistakes_known and s.notes == ()
    assert s.rows[0]["1.b"].blank and s.rows[1]["1.b"].blank and not s.rows[0]["1.a"].blank
    assert s.rows[1]["1.a"].unreadable and s.rows[0]["1.a"].mistake == "swapped"
    assert sheet_from_run(run_of(e1, e2), {"s2", "s9"}).left_out == ("s2", "s9")
    odd = RunEntry("s4", "e", 4, None, {}, parts={"1.a": PartRecord(2, math.inf, 0)})
    s = sheet_from_run(run_of(e1, odd))
    assert s.students == ("s1",) and s.problems[0].startswith("the run file's points for student 's4', part 1.a")


def test_a_run_of_an_older_rob1_says_mistakes_are_unavailable():
    e = RunEntry("s1", "e", 1, None, {"1.a": "3"}, parts={"1.a": PartRecord(2, 0, 0)})
    s = sheet_from_run(run_of(e))
    assert not s.mistakes_known and s.blanks_known and "rob1 regrade" in s.notes[0]
    part = item_analysis(s).parts[0]
    assert part.mistakes == () and part.unreadable is None and part.blank == 0


def test_sources_are_found_from_a_gradebook_a_run_file_or_their_folder(tmp_path):
    book, run = tmp_path / "grades.csv", tmp_path / "grades.run.json"
    book.write_text("student,1.a\ns1,1\n")
    assert find_sources(book) == (book, None) and find_sources(tmp_path) == (book, None)
    run.write_text("{}")
    assert find_sources(book) == (book, run) == find_sources(run) == find_sources(tmp_path)
    (tmp_path / "other.run.json").write_text("{}")
    with pytest.raises(ScoresError, match="several gradebooks"):
        find_sources(tmp_path)
    with pytest.raises(ScoresError, match="no run file at"):
        find_sources(tmp_path / "none.run.json")
    (tmp_path / "grades-feedback").mkdir()
    with pytest.raises(ScoresError, match="holds no gradebook"):
        find_sources(tmp_path / "grades-feedback")
    with pytest.raises(ScoresError, match="not a usable run file: format version None"):
        read_scores(run)


def test_a_gradebook_cell_is_read_as_a_gradebook_writes_numbers():
    """float() reads 1_0 as 10 and 'inf' as infinity; a gradebook cell is a plain number."""
    from grader.grading.scores import sheet_from_gradebook

    text = "student,exam,variant,1.a,1.b,total,max,percent\ns1,e,1,1_0,2,12,4,3\ns2,e,2,1,1e0,2,4,50\n"
    sheet = sheet_from_gradebook(text, "g.csv")
    assert sheet.students == ("s2",) and sheet.rows[0]["1.b"].earned == 1.0
    assert any("row 2, column 1.a: '1_0' is not a number of points" in p for p in sheet.problems)
