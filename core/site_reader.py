"""Reading a site file's values: where each key sits in the text, and checks of numbers,
whole numbers, choices and unknown keys that name the key and its line (shared by the site's
tables and the sampling table)."""

from __future__ import annotations

import math
import re
from typing import Any

from core.errors import SiteError
from core.reasons import (
    M_NOT_A_CHOICE,
    M_NOT_A_NUMBER,
    M_NOT_POSITIVE,
    M_SITE_AT,
    M_SITE_AT_LINE,
    M_UNKNOWN_KEY,
    M_UNKNOWN_KEY_CLOSE,
    Reason,
)
from core.site_messages import M_AT_LEAST, M_NOT_FINITE, M_NOT_WHOLE

HEADER = re.compile(r"^\[\[?\s*([A-Za-z_\"'][^\]]*)\]\]?\s*(#.*)?$")


class SiteReader:
    """Validates one parsed TOML document and knows where each key sits in the text."""

    def __init__(self, text: str, path: str) -> None:
        self.lines = text.splitlines()
        self.path = path

    def line_of(self, table: str | None, key: str | None) -> int | None:
        current: str | None = None
        for number, raw in enumerate(self.lines, start=1):
            line = raw.strip()
            header = HEADER.match(line)
            if header:
                current = header.group(1).strip().strip("\"'")
                if (key is None and current == table) or (table is None and current == key):
                    return number
                continue
            if key is not None and current == table:
                name = line.split("=", 1)[0].strip().strip("\"'")
                if "=" in line and name == key:
                    return number
        return None

    def fail(self, table: str | None, key: str | None, message: str | Reason) -> SiteError:
        """The error naming the file, line and key; a registered ``Reason`` as the message
        gives it a message id, so the window can say it in the operator's language."""
        where = f"{table}.{key}" if table and key else (key or f"[{table}]")
        return site_error(self.path, self.line_of(table, key), where, message)


def site_error(path: str, line: int | None, where: str, message: str | Reason) -> SiteError:
    """``path, line N: where: message`` as one SiteError; a ``Reason`` gives it its id."""
    if not isinstance(message, Reason):
        at = f", line {line}" if line else ""
        return SiteError(f"{path}{at}: {where}: {message}")
    if line:
        return SiteError.of(M_SITE_AT_LINE, path=path, line=line, where=where, detail=message)
    return SiteError.of(M_SITE_AT, path=path, where=where, detail=message)


def number(r: SiteReader, table: str, key: str, value: Any, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        kind = type(value).__name__
        raise r.fail(table, key, Reason(M_NOT_A_NUMBER, {"kind": kind, "value": value}))
    if not math.isfinite(float(value)):
        raise r.fail(table, key, Reason(M_NOT_FINITE))
    if positive and value <= 0:
        raise r.fail(table, key, Reason(M_NOT_POSITIVE, {"value": value}))
    return float(value)


def integer(r: SiteReader, table: str, key: str, value: Any, *, minimum: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        kind = type(value).__name__
        raise r.fail(table, key, Reason(M_NOT_WHOLE, {"kind": kind, "value": value}))
    if minimum is not None and value < minimum:
        raise r.fail(table, key, Reason(M_AT_LEAST, {"minimum": minimum, "value": value}))
    return int(value)


def check_keys(r: SiteReader, table: str | None, data: dict[str, Any], allowed: list[str]) -> None:
    for key in data:
        if key not in allowed:
            import difflib  # only for a misspelt key: not a cost of every start

            close = difflib.get_close_matches(key, allowed, n=1)
            hint = (
                Reason(M_UNKNOWN_KEY_CLOSE, {"close": close[0]})
                if close
                else Reason(M_UNKNOWN_KEY, {"known": ", ".join(allowed)})
            )
            raise r.fail(table, key, hint)


def choice(r: SiteReader, table: str, key: str, value: Any, choices: tuple[str, ...]) -> str:
    if not isinstance(value, str) or value not in choices:
        said = ", ".join(repr(c) for c in choices)
        raise r.fail(table, key, Reason(M_NOT_A_CHOICE, {"choices": said, "value": value}))
    return value
