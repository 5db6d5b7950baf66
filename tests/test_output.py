"""The command line's tables show what users wrote, as written."""

from grader import output


def test_cells_are_text_not_markup(monkeypatch, capsys):
    monkeypatch.setattr(output, "is_terminal", lambda: True)
    output.table(["student", "answer"], [["[b]s1[/b]", "[red]0.5"]])
    shown = capsys.readouterr().out
    assert "[b]s1[/b]" in shown and "[red]0.5" in shown


def test_piped_cells_keep_one_line_each(monkeypatch, capsys):
    monkeypatch.setattr(output, "is_terminal", lambda: False)
    output.table(["student", "answer"], [["s1", "[1 2\n3 4]\tx"]])
    lines = capsys.readouterr().out.splitlines()
    assert lines == ["student\tanswer", "s1\t[1 2\\n3 4]\\tx"]
