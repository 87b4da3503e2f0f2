"""One small error hierarchy, so every layer reports failures the same way and the CLI and GUI
can turn them into one line or one dialog without a traceback."""

from __future__ import annotations


class TruckLocError(Exception):
    """Base of every error truckloc raises on purpose; ``str(err)`` is a message for a person."""

    exit_code: int = 2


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
