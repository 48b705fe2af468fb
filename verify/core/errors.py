"""Input errors that name the file, the claim or scheme, and the field."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Where:
    """Where in a scheme file a value came from."""
    file: str
    claim: str | None = None
    scheme: str | None = None
    field: str | None = None

    def at(self, field: str) -> "Where":
        joined = field if not self.field else (
            f"{self.field}{field}" if field.startswith("[") else f"{self.field}.{field}")
        return Where(self.file, self.claim, self.scheme, joined)

    def __str__(self):
        parts = [self.file]
        if self.claim is not None:
            parts.append(f"claim {self.claim}")
        if self.scheme is not None:
            parts.append(f"scheme {self.scheme}")
        if self.field is not None:
            parts.append(f"field '{self.field}'")
        return ": ".join(parts)


class InputError(Exception):
    """Bad input: one line naming where it is and what is wrong (exit status 2)."""

    def __init__(self, where: Where | str, message: str):
        super().__init__(f"{where}: {message}")
        self.where = where
        self.message = message
