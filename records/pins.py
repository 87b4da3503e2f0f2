"""Technician PINs kept only as salted scrypt hashes, and the roles that decide who may change
the calibration and the history."""

from __future__ import annotations

import enum
import hashlib
import hmac
import secrets
from dataclasses import dataclass

from core.errors import InputError

SCRYPT_N = 2**14
SCRYPT_R = 8
SCRYPT_P = 1
SALT_BYTES = 16
HASH_BYTES = 32
MIN_PIN_DIGITS = 4


class Role(enum.Enum):
    """Operators run trucks; technicians calibrate, verify and manage the history."""

    OPERATOR = "operator"
    TECHNICIAN = "technician"


class PermissionDeniedError(InputError):
    """An action the current role may not perform (exit 2, one line)."""


@dataclass(frozen=True, eq=False)
class Actor:
    """Who is acting. Technician actors come only from ``HistoryDatabase.authenticate``.

    ``eq=False`` makes identity the equality, so a database can tell the actors it issued from
    look-alikes built by hand.
    """

    name: str
    role: Role

    @classmethod
    def operator(cls, name: str) -> Actor:
        return cls(name=_clean_name(name), role=Role.OPERATOR)


def _clean_name(name: str) -> str:
    name = name.strip()
    if not name:
        raise InputError("a name is needed (operator or technician)")
    return name


def check_pin_format(pin: str) -> None:
    """Reject PINs that are too short or not digits, with a message the technician understands."""
    if not pin.isdigit() or len(pin) < MIN_PIN_DIGITS:
        raise InputError(f"a PIN must be at least {MIN_PIN_DIGITS} digits")


def hash_pin(pin: str, *, salt: bytes | None = None) -> str:
    """Return ``scrypt$n$r$p$salt$hash`` for a PIN; a fresh random salt unless one is given."""
    check_pin_format(pin)
    salt = secrets.token_bytes(SALT_BYTES) if salt is None else salt
    digest = hashlib.scrypt(
        pin.encode(), salt=salt, n=SCRYPT_N, r=SCRYPT_R, p=SCRYPT_P, dklen=HASH_BYTES
    )
    return f"scrypt${SCRYPT_N}${SCRYPT_R}${SCRYPT_P}${salt.hex()}${digest.hex()}"


def verify_pin(pin: str, stored: str) -> bool:
    """True when ``pin`` matches a hash made by :func:`hash_pin` (constant-time compare)."""
    try:
        scheme, n, r, p, salt_hex, hash_hex = stored.split("$")
        if scheme != "scrypt":
            return False
        expected = bytes.fromhex(hash_hex)
        digest = hashlib.scrypt(
            pin.encode(),
            salt=bytes.fromhex(salt_hex),
            n=int(n),
            r=int(r),
            p=int(p),
            dklen=len(expected),
        )
    except (ValueError, TypeError):
        return False
    return hmac.compare_digest(digest, expected)
