"""App preferences (language, window layout, last files), kept apart from the site file in
QSettings; and the window's old technician PIN, read once to migrate it to the records."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QSettings

# the scrypt parameters the window's old PIN was hashed with (n, r, p; 32-byte digest)
LEGACY_SCRYPT = "16384$8$1"
ORGANIZATION = "truckloc"
APPLICATION = "truckloc-gui"


def settings() -> QSettings:
    return QSettings(
        QSettings.Format.IniFormat, QSettings.Scope.UserScope, ORGANIZATION, APPLICATION
    )


def legacy_pin_hash() -> str | None:
    """The window's own technician PIN from before technician accounts (salted scrypt), as a
    records PIN hash; None when none was ever set or it was migrated already."""
    s = settings()
    if s.value("technician/pin_migrated", False, type=bool):
        return None
    stored = str(s.value("technician/pin_hash", "") or "")
    salt_hex, _, digest_hex = stored.partition("$")
    if not salt_hex or not digest_hex:
        return None
    return f"scrypt${LEGACY_SCRYPT}${salt_hex}${digest_hex}"


def legacy_pin_pending() -> bool:
    """True until the window's old PIN has been dealt with once (migrated, or retired)."""
    return not settings().value("technician/pin_migrated", False, type=bool)


def retire_legacy_pin() -> None:
    """The old PIN is migrated (or there was none): it never opens anything again."""
    s = settings()
    s.remove("technician/pin_hash")
    s.setValue("technician/pin_migrated", True)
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
