"""Files written whole or not at all, and reads that check a header against the file's size."""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import Any

from core.errors import InputError, ScanError
from core.reasons import M_SCAN_TRUNCATED
from core.scan_messages import M_NOT_REGULAR


def check_records_fit(path: Path, offset: int, count: int, itemsize: int, kind: str) -> None:
    """Refuse a header that promises more records than the file holds, before allocating them."""
    available = max(path.stat().st_size - offset, 0) // max(itemsize, 1)
    if count > available:
        raise ScanError.of(M_SCAN_TRUNCATED, kind=kind, count=count, available=available)


def _new_file_mode(path: Path) -> int:
    """The mode the replaced file had, else the umask's default for a new file."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def atomic_write(path: Path, write: Any, *, mode: str = "wb") -> None:
    """Write via a temp file in the same folder and os.replace, so readers never see half a file.

    A symlinked target is written through (the link stays), and the file keeps its permissions.
    """
    path = Path(os.path.realpath(path))
    if path.exists() and not path.is_file():
        raise InputError.of(M_NOT_REGULAR, path=str(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    try:
        os.fchmod(fd, _new_file_mode(path))
        with os.fdopen(fd, mode) as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
