"""The bank reads files as far as it is asked (grader.bank.Bank), and answers as a full
read would: the same templates, the same exams, broken files reported, never a
different template for an id."""

from __future__ import annotations

import shutil

import pytest

from grader.bank import Bank, SchemaError, UnknownId


@pytest.fixture()
def root(bank, tmp_path):
    shutil.copytree(bank.root, tmp_path / "bank")
    return tmp_path / "bank"


def test_one_template_is_read_alone(root):
    bank = Bank(root)
    t = bank.template("absolute-encoder-reduction")
    assert t.id == "absolute-encoder-reduction" and "templates" not in bank.__dict__
    assert len(bank._parsed) == 1
    with pytest.raises(UnknownId, match="did you mean"):
        bank.template("absolute-encoder-reductio")


def test_a_broken_template_fails_its_exam_and_is_left_out_of_a_topic(root):
    path = root / "templates" / "absolute-encoder-reduction.yaml"
    path.write_text(path.read_text().replace("difficulty: ", "difficulty: one #"))
    with pytest.raises(SchemaError, match="difficulty"):
        Bank(root).exam("sample-midterm")  # the exam asks for it by id
    lazy = Bank(root)
    drawn = lazy.candidates(lazy.exam("practice-set").questions[0])  # a topic it belongs to
    full = Bank(root)
    full.templates
    assert [t.id for t in drawn] == [t.id for t in full.candidates(full.exam("practice-set").questions[0])]
    assert "absolute-encoder-reduction" not in [t.id for t in drawn] and lazy.errors
    assert sorted(Bank(root).exams) == sorted(full.exams) and "sample-midterm" not in full.exams


def test_an_id_the_pattern_cannot_read_plainly_makes_the_bank_read_everything(root):
    path = root / "templates" / "absolute-encoder-reduction.yaml"
    path.write_text(path.read_text().replace("id: absolute-encoder-reduction", "id: !!str absolute-encoder-reduction"))
    bank = Bank(root)
    assert bank.exam("sample-midterm").id == "sample-midterm"
    assert bank.template("absolute-encoder-reduction").id == "absolute-encoder-reduction"
    assert "templates" in bank.__dict__ and not bank.errors
