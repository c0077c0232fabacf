"""The error of a scenario that cannot be used."""
from __future__ import annotations

from typing import Sequence


class ScenarioError(ValueError):
    """A scenario that cannot be used; ``errors`` holds (field, problem) pairs and the message
    reads one ``FILE: FIELD: PROBLEM`` line per pair."""

    def __init__(self, file: str, errors: Sequence[tuple[str, str]]):
        self.file = file
        self.errors = list(errors)
        super().__init__("\n".join(f"{file}: {name}: {problem}" if name else f"{file}: {problem}"
                                   for name, problem in self.errors))
