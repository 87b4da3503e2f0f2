"""A serial cable made of two real pseudo-terminals joined by a thread, so the real drivers and the
simulated devices talk over real ttys, and a test can pull the cable, plug it back, corrupt or
swallow bytes on it.

Each end is a stable path (a symlink in a private folder to the current ``/dev/pts/N``), so a
driver reconnects to the same URL after the cable comes back.
"""

from __future__ import annotations

import contextlib
import os
import select
import shutil
import tempfile
import threading
import time
import tty
import weakref
from pathlib import Path


class _Pty:
    """One pseudo-terminal: the master the bridge reads, the slave a driver opens by path."""

    def __init__(self) -> None:
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        self.name = os.ttyname(self.slave)

    def close(self) -> None:
        for fd in (self.master, self.slave):
            with contextlib.suppress(OSError):
                os.close(fd)


class PtyCable:
    """Two pty pairs bridged: bytes written at end ``a`` come out at end ``b`` and back.

    ``a`` is meant for the client (truckloc's driver), ``b`` for the device (a simulator).
    """

    def __init__(
        self, folder: str | Path | None = None, *, baud: int | None = None, bits_per_char: int = 11
    ) -> None:
        self._own_folder = folder is None
        self.folder = Path(tempfile.mkdtemp(prefix="truckloc-pty-") if folder is None else folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        if self._own_folder:
            weakref.finalize(self, shutil.rmtree, str(self.folder), True)
        self.a_path = str(self.folder / "a")
        self.b_path = str(self.folder / "b")
        self._lock = threading.Lock()
        self._corrupt = {"ab": 0, "ba": 0}
        self._swallow = {"ab": False, "ba": False}
        self._ends: tuple[_Pty, _Pty] | None = None
        self._thread: threading.Thread | None = None
        self._wake_r, self._wake_w = os.pipe()
        self.bytes_moved = 0
        # a pty moves bytes instantly; with ``baud`` set the cable takes a real line's time
        self.char_seconds = bits_per_char / baud if baud else 0.0
        self.plug()

    @property
    def plugged(self) -> bool:
        return self._ends is not None

    def plug(self) -> None:
        """Create fresh ptys behind the two paths and start moving bytes."""
        if self._ends is not None:
            return
        ends = (_Pty(), _Pty())
        for path, end in ((self.a_path, ends[0]), (self.b_path, ends[1])):
            tmp = path + ".new"
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
            os.symlink(end.name, tmp)
            os.replace(tmp, path)
        self._ends = ends
        self._thread = threading.Thread(
            target=self._run, args=(ends,), daemon=True, name="pty-cable"
        )
        self._thread.start()

    def pull(self) -> None:
        """Cut the cable: both ptys vanish, open ports see a hang-up, the paths dangle."""
        ends = self._ends
        if ends is None:
            return
        self._ends = None
        os.write(self._wake_w, b"x")
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        for path in (self.a_path, self.b_path):
            with contextlib.suppress(FileNotFoundError):
                os.unlink(path)
        for end in ends:
            end.close()

    def corrupt(self, n_bytes: int = 1, direction: str = "ba") -> None:
        """Flip a bit in each of the next ``n_bytes`` bytes going ``direction`` ("ab" or "ba")."""
        with self._lock:
            self._corrupt[direction] += n_bytes

    def swallow(self, on: bool, direction: str = "ba") -> None:
        """While on, bytes going ``direction`` are lost (a dead transmitter)."""
        with self._lock:
            self._swallow[direction] = on

    def close(self) -> None:
        self.pull()
        for fd in (self._wake_r, self._wake_w):
            with contextlib.suppress(OSError):
                os.close(fd)
        if self._own_folder:
            shutil.rmtree(self.folder, ignore_errors=True)

    def __enter__(self) -> PtyCable:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _filter(self, data: bytes, direction: str) -> bytes:
        with self._lock:
            if self._swallow[direction]:
                return b""
            n = min(self._corrupt[direction], len(data))
            if n:
                self._corrupt[direction] -= n
                buf = bytearray(data)
                for i in range(n):
                    buf[i] ^= 0x10
                data = bytes(buf)
        return data

    def _run(self, ends: tuple[_Pty, _Pty]) -> None:
        a, b = ends
        route = {a.master: (b.master, "ab"), b.master: (a.master, "ba")}
        while self._ends is ends:
            try:
                ready, _, _ = select.select([a.master, b.master, self._wake_r], [], [], 0.5)
            except (OSError, ValueError):
                return
            if self._wake_r in ready:
                os.read(self._wake_r, 64)
            for fd in ready:
                if fd not in route:
                    continue
                try:
                    data = os.read(fd, 4096)
                except OSError:
                    continue
                target, direction = route[fd]
                data = self._filter(data, direction)
                if data and self.char_seconds:
                    time.sleep(len(data) * self.char_seconds)
                if data:
                    with contextlib.suppress(OSError):
                        os.write(target, data)
                    self.bytes_moved += len(data)
