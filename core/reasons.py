"""Refusal reasons as a message id with its figures, so the window can show them in the
operator's language while the CLI and the result JSON keep the English sentence."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

# id -> English template with {named} figures; every refusal the method can give is listed here,
# so a translation catalogue can be built from this table alone
REASONS: dict[str, str] = {}


def register(reason_id: str, template: str) -> str:
    """Name one refusal sentence; an id is registered once, with one template."""
    known = REASONS.get(reason_id)
    if known is not None and known != template:
        raise ValueError(f"reason id {reason_id!r} is already registered with another template")
    REASONS[reason_id] = template
    return reason_id


@dataclass(frozen=True)
class Reason:
    """One refusal: its id, the figures its sentence quotes, and the English sentence."""

    id: str
    figures: dict[str, Any] = field(default_factory=dict)

    @property
    def text(self) -> str:
        return REASONS[self.id].format(**self.figures)

    def __str__(self) -> str:
        return self.text
