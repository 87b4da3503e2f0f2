"""One small error hierarchy, so every layer reports failures the same way and the CLI and GUI
can turn them into one line or one dialog without a traceback."""

from __future__ import annotations

from typing import Any, Self

from core.reasons import REASONS


class TruckLocError(Exception):
    """Base of every error truckloc raises on purpose; ``str(err)`` is a message for a person.

    One raised with ``of(msg_id, **figures)`` also carries its registered message id
    (core.reasons) and figures, so the window can say it in the operator's language."""

    exit_code: int = 2

    def __init__(
        self, *args: object, msg_id: str | None = None, figures: dict[str, Any] | None = None
    ) -> None:
        super().__init__(*args)
        self.msg_id = msg_id
        self.figures: dict[str, Any] = dict(figures or {})

    @classmethod
    def of(cls, msg_id: str, **figures: Any) -> Self:
        """The error with a registered message's English sentence, its id and its figures."""
        return cls(REASONS[msg_id].format(**figures), msg_id=msg_id, figures=figures)


class InputError(TruckLocError):
    """Bad input from a person or a file: bad argument, unreadable or malformed file (exit 2)."""

    exit_code = 2


class ScanError(InputError):
    """A scan file that cannot be read, or holds no usable points."""


class SiteError(InputError):
    """A site or station file with a missing key, a typo, a wrong type or an impossible value."""


class LocalizationError(TruckLocError):
    """The method ran but the truck could not be localized with confidence (exit 3)."""

    exit_code = 3


class DeviceError(TruckLocError):
    """A device (scanner, motor, arm) failed or answered wrongly (exit 4)."""

    exit_code = 4


class DeviceTimeout(DeviceError):
    """A device did not answer in time."""


class DeviceDisconnected(DeviceError):
    """The link to a device is gone (cable pulled, port vanished)."""


class ProtocolError(DeviceError):
    """A device answered, but not as its protocol says it should."""
