"""Saving calibration files the safe way: the previous version is kept as ``<name>.bak`` and the
new one is written atomically (by the core/hardware savers), so a crash never loses both."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from core.fileio import atomic_write


def backup_path(path: Path) -> Path:
    return path.with_name(path.name + ".bak")


def save_with_backup(path: str | Path, save: Callable[[Path], None]) -> Path | None:
    """Copy an existing ``path`` to ``path.bak`` (atomically), then ``save(path)``.

    Returns the backup's path, or None when there was nothing to back up.
    """
    path = Path(path)
    backup = None
    if path.exists():
        data = path.read_bytes()
        backup = backup_path(path)
        atomic_write(backup, lambda fh: fh.write(data))
    save(path)
    return backup
