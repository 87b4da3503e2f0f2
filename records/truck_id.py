"""The truck's registration or the depot's ticket number, as the operator (or a barcode reader)
types it: checked once here so the window, the command line and the history agree on it."""

from __future__ import annotations

import re
import unicodedata

from core.errors import InputError

TRUCK_ID_MAX = 32
# letters and digits of any script (a Chinese plate starts with its province's character),
# and the separators plates and tickets use
_ALLOWED = re.compile(r"^[\w\- ./·]+$")
ALLOWED_TEXT = "letters, digits, spaces and - _ . / ·"


def disallowed_characters(text: str) -> str:
    """The characters of ``text`` a truck id may not hold, each once, in order."""
    return "".join(dict.fromkeys(c for c in text if not _ALLOWED.match(c) and not c.isspace()))


def normalize_truck_id(text: str | None) -> str | None:
    """The id as stored: NFKC-normalized (full-width letters and digits made plain), trimmed,
    inner spaces single, letters upper-case; None when empty.

    Raises InputError (one line) for characters outside ``ALLOWED_TEXT`` or more than
    ``TRUCK_ID_MAX`` characters.
    """
    if text is None:
        return None
    # NFKC: a full-width ＡＢ１２３ typed on a Chinese keyboard is the same truck as AB123
    value = " ".join(unicodedata.normalize("NFKC", str(text)).split()).upper()
    if not value:
        return None
    if len(value) > TRUCK_ID_MAX:
        raise InputError(
            f"the truck id {value[:TRUCK_ID_MAX]}... is {len(value)} characters long; "
            f"at most {TRUCK_ID_MAX} are allowed"
        )
    if not _ALLOWED.match(value):
        bad = disallowed_characters(value)
        raise InputError(f"the truck id {value!r} holds {bad!r}: only {ALLOWED_TEXT} are allowed")
    return value
