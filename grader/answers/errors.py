"""The one exception the answer engine raises for anything a student typed."""

from __future__ import annotations


class AnswerError(ValueError):
    """A student's answer could not be read or evaluated.

    ``message`` is written for the student ("Your answer ..."); ``column`` is the
    1-based position in their text where the problem is, when there is one.
    """

    def __init__(self, message: str, column: int | None = None, text: str | None = None):
        super().__init__(message)
        self.message = message
        self.column = column
        self.text = text

    def __str__(self) -> str:
        return self.message if self.column is None else f"{self.message} (at column {self.column})"

    def pointer(self) -> str:
        """The student's text with a caret under the offending column, for terminals.

        >>> print(AnswerError("unexpected ')'", column=5, text="2*(3))").pointer())
        2*(3))
            ^
        """
        if self.column is None or self.text is None or len(self.text) > 200:
            return ""
        return f"{self.text}\n{' ' * (self.column - 1)}^"
