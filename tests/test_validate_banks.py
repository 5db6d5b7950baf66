"""rob1 validate A B: several banks validated as one, and an id used in two is named."""

import shutil

from grader.bank import Bank
from grader.paths import data_dir
from grader.validation import validate_banks


def test_a_template_id_in_two_banks_is_an_error(tmp_path):
    roots = []
    for name in ("a", "b"):
        (tmp_path / name / "templates").mkdir(parents=True)
        shutil.copy(data_dir("exercise_bank") / "templates" / "absolute-encoder-reduction.yaml",
                    tmp_path / name / "templates")
        roots.append(tmp_path / name)
    seen = []
    report = validate_banks([Bank(r) for r in roots], samples=2, progress=lambda b: lambda done, total: seen.append(
        (b.root.name, done, total)))
    assert [t.id for t in report.templates] == ["absolute-encoder-reduction"] * 2
    [error] = report.errors
    assert error.endswith("the id 'absolute-encoder-reduction' is also used by "
                          f"{roots[0] / 'templates' / 'absolute-encoder-reduction.yaml'}")
    assert not report.ok and seen == [("a", 1, 1), ("b", 1, 1)]
    assert validate_banks([Bank(roots[0])], samples=2).ok
