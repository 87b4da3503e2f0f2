"""App preferences (language, technician PIN, window layout, last files), kept apart from the
site file: QSettings, with the PIN stored only as a salted scrypt hash."""

from __future__ import annotations

import hashlib
import hmac
import os
from pathlib import Path

from PySide6.QtCore import QSettings

DEFAULT_PIN = "1234"
ORGANIZATION = "truckloc"
APPLICATION = "truckloc-gui"


def settings() -> QSettings:
    return QSettings(
        QSettings.Format.IniFormat, QSettings.Scope.UserScope, ORGANIZATION, APPLICATION
    )


def hash_pin(pin: str, salt: bytes | None = None) -> str:
    """``salt$hash`` in hex; scrypt so a copied settings file does not give the PIN away."""
    salt = salt if salt is not None else os.urandom(16)
    digest = hashlib.scrypt(pin.encode(), salt=salt, n=2**14, r=8, p=1, dklen=32)
    return f"{salt.hex()}${digest.hex()}"


def check_pin(pin: str, stored: str | None) -> bool:
    """True when ``pin`` matches ``stored`` (or the default PIN when none was ever set)."""
    if not stored:
        return hmac.compare_digest(pin, DEFAULT_PIN)
    try:
        salt_hex, _ = stored.split("$", 1)
        expected = hash_pin(pin, bytes.fromhex(salt_hex))
    except ValueError:
        return False
    return hmac.compare_digest(expected, stored)


def verify_pin(pin: str) -> bool:
    return check_pin(pin, str(settings().value("technician/pin_hash", "") or ""))


def set_pin(pin: str) -> None:
    s = settings()
    s.setValue("technician/pin_hash", hash_pin(pin))
    s.sync()


def language() -> str:
    return str(settings().value("ui/language", "") or "")


def set_language(code: str) -> None:
    s = settings()
    s.setValue("ui/language", code)
    s.sync()


def last_site() -> Path | None:
    value = str(settings().value("files/site", "") or "")
    return Path(value) if value else None


def set_last_site(path: Path) -> None:
    s = settings()
    s.setValue("files/site", str(Path(path).resolve()))
    s.sync()
