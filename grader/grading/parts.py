"""Part keys (DESIGN.md contract 3): ``"<question>.<part>"``, as printed on the sheet, and
the order every table of parts follows: by question number, then by part.

>>> sorted(["10.a", "2.b", "2.a", "1.c"], key=part_order)
['1.c', '2.a', '2.b', '10.a']
"""

from __future__ import annotations

__all__ = ["part_order", "question_of"]


def part_order(key: str) -> tuple[int, str, str]:
    """The sort key of a part key (or a question number): the question as a number
    (0 when it is not one), then as text, then the part.

    >>> part_order("12.b"), part_order("3")
    ((12, '12', 'b'), (3, '3', ''))
    """
    q, _, part = key.partition(".")
    return (int(q) if q.isdigit() else 0, q, part)


def question_of(key: str) -> str:
    """The question of a part key.

    >>> question_of("3.b")
    '3'
    """
    return key.partition(".")[0]
