"""Statements, worked steps and whole variants for a terminal: the LaTeX of the course
read as text.

Only the notation the bank uses is converted (Greek letters, fractions, roots, units,
sub- and superscripts); anything else is left as it was, which stays readable.
"""

from __future__ import annotations

import re

__all__ = ["figure_line", "latex_to_text", "markdown_to_text", "variant_text", "worked_steps"]

_SYMBOLS = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "Delta": "Δ", "epsilon": "ε", "eta": "η",
    "theta": "θ", "vartheta": "θ", "lambda": "λ", "mu": "μ", "pi": "π", "rho": "ρ", "sigma": "σ", "tau": "τ",
    "phi": "φ", "varphi": "φ", "psi": "ψ", "omega": "ω", "Omega": "Ω", "Theta": "Θ", "Phi": "Φ", "Psi": "Ψ",
    "cdot": "·", "times": "×", "circ": "°", "le": "≤", "leq": "≤", "ge": "≥", "geq": "≥", "ne": "≠",
    "approx": "≈", "infty": "∞", "pm": "±", "mp": "∓", "oplus": "⊕", "Rightarrow": "⇒", "to": "→",
    "rightarrow": "→", "lceil": "⌈", "rceil": "⌉", "lfloor": "⌊", "rfloor": "⌋", "sum": "Σ", "prod": "Π",
    "partial": "∂", "nabla": "∇", "in": "∈", "dots": "…", "ldots": "…", "cdots": "⋯", "quad": "  ", "qquad": "    ",
    "sin": "sin", "cos": "cos", "tan": "tan", "log": "log", "exp": "exp", "det": "det", "max": "max", "min": "min",
}
_SUP = str.maketrans("0123456789+-()n", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁽⁾ⁿ")
_BRACED = r"\{((?:[^{}]|\{[^{}]*\})*)\}"


def _sup(text: str) -> str:
    return text.translate(_SUP) if all(c in "0123456789+-()n" for c in text) else f"^({text})" if len(text) > 1 else f"^{text}"


def latex_to_text(tex: str) -> str:
    r"""Read LaTeX math as text.

    >>> latex_to_text(r"\Delta\theta_m = \frac{2\pi}{2^{12}} = 1.534 \times 10^{-3}\ \mathrm{rad}")
    'Δθ_m = (2π)/(2¹²) = 1.534 × 10⁻³ rad'
    >>> latex_to_text(r"\eta^* = \sqrt{J_l / J_m}")
    'η^* = √(J_l / J_m)'
    >>> latex_to_text(r"v_{k-1} + q_{12}")
    'v_(k-1) + q_12'
    >>> latex_to_text(r"\dot\alpha + \ddot q")
    'α̇ + q̈'
    >>> latex_to_text(r"J = \begin{bmatrix} -0.5 & 0 \\ 1 & 2 \end{bmatrix}")
    'J = [-0.5 0; 1 2]'
    >>> latex_to_text(r"\left\{0, \pi\right\}")
    '{0, π}'
    """
    s = tex.replace(r"{}^\circ", "°").replace(r"^\circ", "°").replace(r"^{\circ}", "°")
    s = re.sub(r"\\begin\{[bpv]?matrix\}(.*?)\\end\{[bpv]?matrix\}",
               lambda m: "[" + "; ".join(" ".join(c.strip() for c in row.split("&"))
                                         for row in m.group(1).split("\\\\")) + "]", s, flags=re.S)
    for _ in range(4):  # nested constructs, innermost first
        # "{}" ends a command just before (\mu\mathrm{m} is μm, not "mum"); removed below
        s = re.sub(r"\\(?:mathrm|text|mathit|mathbf|operatorname|texttt|boldsymbol)" + _BRACED, r"{}\1", s)
        s = re.sub(r"\\[dt]?frac" + _BRACED + _BRACED, lambda m: f"({m.group(1)})/({m.group(2)})", s)
        s = re.sub(r"\\sqrt" + _BRACED, lambda m: f"√({m.group(1)})", s)
        s = re.sub(r"\\(?:dot|ddot)" + _BRACED, lambda m: m.group(1) + ("̇" if "ddot" not in m.group(0) else "̈"), s)
    s = re.sub(r"\\(ddot|dot)\s*\\([A-Za-z]+)",
               lambda m: _SYMBOLS.get(m.group(2), m.group(2)) + ("̈" if m.group(1) == "ddot" else "̇"), s)
    s = re.sub(r"\\(ddot|dot)\s*([A-Za-z])", lambda m: m.group(2) + ("̈" if m.group(1) == "ddot" else "̇"), s)
    s = re.sub(r"\\bar\s*\{?([A-Za-z])\}?", lambda m: m.group(1) + "̄", s)
    s = s.replace(r"\|", "‖")
    s = re.sub(r"\\left|\\right|\\big|\\Big", "", s)
    s = s.replace(r"\{", "\x01").replace(r"\}", "\x02")  # set braces, kept through the grouping removal
    s = re.sub(r"\\([A-Za-z]+)", lambda m: _SYMBOLS.get(m.group(1), m.group(1)), s)
    s = re.sub(r"\^\{([^{}]*)\}", lambda m: _sup(m.group(1)), s)
    s = re.sub(r"\^([0-9])", lambda m: _sup(m.group(1)), s)
    s = re.sub(r"_\{([^{}]*)\}", lambda m: f"_{m.group(1)}" if m.group(1).isalnum() else f"_({m.group(1)})", s)
    s = s.replace(r"\ ", " ").replace(r"\,", " ").replace(r"\;", " ").replace(r"\!", "").replace("\\\\", "; ")
    s = s.replace("{}", "").replace("{", "").replace("}", "").replace("\x01", "{").replace("\x02", "}")
    return re.sub(r"\s+", " ", s).strip()


def markdown_to_text(text: str) -> str:
    """A statement for a plain terminal: math read as text, Markdown marks removed.

    >>> markdown_to_text("A joint with $\\\\eta = 80$ and **N = 12** bits.")
    'A joint with η = 80 and N = 12 bits.'
    """
    out = re.sub(r"\$\$(.+?)\$\$", lambda m: latex_to_text(m.group(1)), text, flags=re.S)
    out = re.sub(r"\$([^$]+)\$", lambda m: latex_to_text(m.group(1)), out)
    out = re.sub(r"\*\*(.+?)\*\*", r"\1", out)
    out = re.sub(r"(?<![*\w])\*(?!\s)(.+?)(?<!\s)\*(?![*\w])", r"\1", out)
    return out


def worked_steps(steps, indent: str = "") -> list[str]:
    """The worked solution, a numbered line per step: its title, the formula, the
    relation and the numbers read as text (:func:`.steps.step_lines`: a step with
    several matrices goes on over indented lines, one matrix a line), and its note in
    parentheses.

    >>> from grader.exercises import Step
    >>> worked_steps([Step("Resolution", r"\\Delta = 2\\pi / 2^{N}", "= 1.5", "per turn"), Step("Done")], "  ")
    ['  1. Resolution: Δ = 2π / 2^N = 1.5  (per turn)', '  2. Done:']
    >>> worked_steps([Step("Ratio", r"\\eta = \\frac{N}{2}", "N = 200")])
    ['1. Ratio: η = (N)/(2) ⇒ N = 200']
    """
    from .steps import step_lines

    lines = []
    for i, s in enumerate(steps, start=1):
        number = f"{indent}{i}. "
        math = [latex_to_text(line) for line in step_lines(s)]
        out = [f"{number}{markdown_to_text(s.title)}: {math[0] if math else ''}".rstrip()]
        out += [" " * (len(number) + 3) + line for line in math[1:]]
        out[-1] += f"  ({s.note})" if s.note else ""
        lines += out
    return lines


def variant_text(variant, key: bool = False) -> str:
    """A variant as plain text (``rob1 show``): each question with its statement and
    parts, and with ``key`` the expected answers and the worked solutions."""
    from grader.answers import expected_plain

    lines = [f"{variant.title}  (variant {variant.seed})"]
    for q in variant.questions:
        lines += ["", f"Question {q.number}: {q.template.title} ({q.points:g} points)", "", markdown_to_text(q.statement)]
        for f in q.figures:
            lines += ["", figure_line(q.number, f)] if f.where == "statement" else []
        for p in q.parts:
            unit = f" [{p.unit}]" if p.unit else ""
            lines += ["", f"  {p.key}) ({p.points:g}) {markdown_to_text(p.prompt)}{unit}"]
            if key:
                lines.append(f"      answer: {expected_plain(p.kind, p.expected, p.unit, p.options)}")
                for value, feedback, score in p.alternatives:
                    credit = "" if score >= 1 else f", {score:.0%} of the points"
                    lines.append(f"      also accepted: {expected_plain(p.kind, value, p.unit, p.options)} "
                                 f"({markdown_to_text(feedback).strip()}{credit})")
        if key:
            lines += ["", "  Worked solution:", *worked_steps(q.steps, "    ")]
            for f in q.figures:
                lines += ["", figure_line(q.number, f)] if f.where == "key" else []
    return "\n".join(lines)


_FIGURE_KINDS = {"planar-arm": "a drawing of the arm", "time-plot": "plots of the motion against time",
                 "path": "a drawing of the path"}


def figure_line(question: int, figure) -> str:
    """Where a figure is, for a terminal that cannot show it: the files of the sheets
    that do (the Markdown sheet's SVG, the LaTeX sheet's PDF; a PDF sheet has it inside;
    in an exam folder the file names start with the sheet's name).

    >>> from grader.bank.solve import Figure
    >>> print(figure_line(2, Figure("arm", "planar-arm", "statement", "The arm at $q_1 = 0$", {})))
      [Figure (a drawing of the arm; q2-arm.svg beside the Markdown sheet, q2-arm.pdf beside the LaTeX one, inside the PDF): The arm at q_1 = 0]
    """
    from .figures import figure_file

    where = (f"{_FIGURE_KINDS.get(figure.kind, figure.kind)}; {figure_file(question, figure.name, 'md')} beside the "
             f"Markdown sheet, {figure_file(question, figure.name, 'tex')} beside the LaTeX one, inside the PDF")
    return f"  [Figure ({where})" + (f": {markdown_to_text(figure.caption)}]" if figure.caption else "]")
