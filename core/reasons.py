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


# Bad-input messages the window says in the operator's language (InputError.of); the CLI keeps
# the English sentence, word for word as before they had ids.
M_ROI_EMPTY = register(
    "roi_empty",
    "the ROI holds no scan points higher than min_height = {min_height} m above the ground: "
    "check [roi] corners and [ground] against this scan",
)
M_SCAN_NOT_FOUND = register("scan_not_found", "{path}: scan file not found")
M_SCAN_IN_FILE = register("scan_in_file", "{path}: {detail}")  # detail: the reader's own error
M_SCAN_TRUNCATED = register(
    "scan_truncated", "truncated {kind}: header says {count} points, file holds {available}"
)
M_NOT_PCD_EMPTY = register("scan_not_pcd_empty", "{path} is not a PCD file (it is empty)")
M_NOT_PCD = register("scan_not_pcd", "{path} is not a PCD file (it starts with {first!r})")
M_SITE_AT_LINE = register("site_error_at_line", "{path}, line {line}: {where}: {detail}")
M_SITE_AT = register("site_error_at", "{path}: {where}: {detail}")  # detail: a Reason below
M_UNKNOWN_KEY_CLOSE = register("site_unknown_key_close", "unknown key; did you mean {close!r}?")
M_UNKNOWN_KEY = register("site_unknown_key", "unknown key (known: {known})")
M_NOT_A_NUMBER = register("site_not_a_number", "must be a number, got {kind} {value!r}")
M_NOT_POSITIVE = register("site_not_positive", "must be greater than 0, got {value}")
M_NOT_A_CHOICE = register("site_not_a_choice", "must be one of {choices}, got {value!r}")
