"""Moodle's Cloze reader for the tests: the subquestions Moodle's importer makes of an
Embedded answers (Cloze) question text, with the regular expressions of Moodle's
``question/type/multianswer/questiontype.php`` (``qtype_multianswer_extract_question``).
PHP's variable-width look-behind ``(?<!\\\\|&|&amp;)`` is three fixed-width ones here."""

from __future__ import annotations

import html
import re

_FRACTION = r"=|%(-?[0-9]+(?:[.,][0-9]*)?)%"
_ANSWER = r".+?(?<!\\)(?<!&)(?<!&amp;)(?=[~#}]|$)"
_FEEDBACK = r".*?(?<!\\)(?=[~}]|$)"
_ALTERNATIVE = f"({_FRACTION})?({_ANSWER})(#({_FEEDBACK}))?"
_TYPES = ("(NUMERICAL|NM)|(MULTICHOICE|MC)|(MULTICHOICE_V|MCV)|(MULTICHOICE_H|MCH)|(SHORTANSWER|SA|MW)|"
          "(SHORTANSWER_C|SAC|MWC)|(MULTICHOICE_S|MCS)|(MULTICHOICE_VS|MCVS)|(MULTICHOICE_HS|MCHS)|"
          "(MULTIRESPONSE|MR)|(MULTIRESPONSE_H|MRH)|(MULTIRESPONSE_S|MRS)|(MULTIRESPONSE_HS|MRHS)")
CLOZE = re.compile(r"\{([0-9]*):(" + _TYPES + "):(" + _ALTERNATIVE + "(~" + _ALTERNATIVE + ")*)\\}", re.S)
ALTERNATIVE = re.compile("~?" + _ALTERNATIVE, re.S)
_NUMBER = r"-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?)"
NUMERICAL = re.compile(f"^({_NUMBER})(:{_NUMBER})?$")


def cloze_subquestions(text: str) -> list[dict]:
    """The subquestions Moodle's importer makes of a Cloze text: weight, type and the
    alternatives (fraction, answer decoded as Moodle decodes it, tolerance)."""
    subs = []
    while (m := CLOZE.search(text)) is not None:
        kind = "numerical" if m.group(3) else "shortanswer" if m.group(7) or m.group(8) else "multichoice"
        alternatives, rest = [], m.group(16)
        while (a := ALTERNATIVE.match(rest)) is not None and a.group(0):
            fraction = 1.0 if a.group(1) == "=" else (0.01 * float(a.group(2).replace(",", ".")) if a.group(2) else 0.0)
            answer, tolerance = a.group(3), None
            n = NUMERICAL.match(answer) if kind == "numerical" else None
            if n:
                answer, tolerance = n.group(1), float(n.group(6)) if n.group(6) else 0.0
            else:
                answer = html.unescape(answer).replace("\\}", "}").replace("\\#", "#")
            alternatives.append({"fraction": fraction, "answer": answer, "tolerance": tolerance,
                                 "feedback": a.group(5) or ""})
            rest = rest[len(a.group(0)):]
        subs.append({"weight": int(m.group(1) or 1), "type": kind, "alternatives": alternatives, "rest": rest})
        text = text[:m.start()] + f"{{#{len(subs)}}}" + text[m.end():]
    return subs
