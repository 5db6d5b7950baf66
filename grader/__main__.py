"""``python -m grader`` runs the same app as the ``rob1`` command."""

from grader.cli import main

main()
