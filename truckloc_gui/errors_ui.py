"""One place that turns every error (GUI thread, workers, other threads) into a message that
says what happened and what to do next; the traceback goes to a log file, never to the user."""

from __future__ import annotations

import logging
import sys
import threading
import traceback
from collections.abc import Callable
from pathlib import Path
from types import TracebackType

from PySide6.QtCore import QCoreApplication, QObject, Qt, Signal, Slot
from PySide6.QtWidgets import QMessageBox, QWidget

from core.errors import (
    DeviceDisconnected,
    DeviceError,
    DeviceTimeout,
    InputError,
    ProtocolError,
    TruckLocError,
)
from core.reasons import M_ROI_EMPTY
from hardware.arm.depth_block import M_REQUIRED as M_DEPTH_REQUIRED
from hardware.arm.messages import M_LOST_DURING
from hardware.modbus_line import M_PORT_MISSING, machine_ports
from truckloc_gui.i18n import error_text

log = logging.getLogger("truckloc_gui")


class TypedValueError(InputError):
    """A value a person typed into a field (not a file): ``say`` says what is wrong and
    ``advice`` what to type instead, each in the language of the moment it is shown."""

    def __init__(self, say: Callable[[], str], advice: Callable[[], str], title: str) -> None:
        super().__init__(say())
        self.say, self.advice, self.title = say, advice, title


def user_message(err: BaseException, device: str | None = None) -> tuple[str, str]:
    """(title, message) for a person: what happened, then what to do next."""
    what = error_text(err)
    dev = device or QCoreApplication.translate("Errors", "The device")
    if isinstance(err, DeviceDisconnected) and err.msg_id == M_LOST_DURING:
        figures = err.figures or {}
        return QCoreApplication.translate(
            "Errors", "Arm link lost during sampling"
        ), QCoreApplication.translate(
            "Errors",
            "Check the machine first: it may still be running the plan (%d of %d points were "
            "sampled when the link was lost). Then check the arm's cable and power and press "
            "Connect.\n\nDetails: %s: %s",
        ) % (int(figures.get("done", 0)), int(figures.get("count", 0)), dev, what)
    if isinstance(err, DeviceDisconnected) and err.msg_id == M_PORT_MISSING:
        return QCoreApplication.translate("Errors", "Serial port not found"), (
            QCoreApplication.translate(
                "Errors",
                "%s: the serial port %s does not exist on this computer.\n\nPorts on this "
                "computer: %s.\n\n%s",
            )
            % (dev, (err.figures or {}).get("port", "?"), _ports_here(), where_ports_are_set())
        )
    if isinstance(err, DeviceError) and err.msg_id == M_DEPTH_REQUIRED:
        return QCoreApplication.translate(
            "Errors", "Arm controller does not match the station"
        ), QCoreApplication.translate(
            "Errors",
            "Nothing was sent to the arm. This is a setting that does not match, not a fault of "
            "the arm: the station file requires depth limits for every point ([arm] depth_block "
            '= "required"), and the arm controller\'s program has no registers for them. A '
            "technician either loads the controller program with depth limits, or sets "
            'depth_block = "auto" in the station file (the probe\'s depth is then left to the '
            "controller).\n\nDetails: %s: %s",
        ) % (dev, what)
    if isinstance(err, DeviceDisconnected):
        return QCoreApplication.translate(
            "Errors", "Device disconnected"
        ), QCoreApplication.translate(
            "Errors", "%s: %s\n\nCheck its cable and power, then press Connect and try again."
        ) % (dev, what)
    if isinstance(err, DeviceTimeout):
        return QCoreApplication.translate(
            "Errors", "Device not answering"
        ), QCoreApplication.translate(
            "Errors",
            "%s: %s\n\nCheck that it is switched on and that the port settings in the station "
            "file are right, then try again.",
        ) % (dev, what)
    if isinstance(err, ProtocolError):
        return QCoreApplication.translate(
            "Errors", "Device answered wrongly"
        ), QCoreApplication.translate(
            "Errors",
            "%s: %s\n\nCheck the port, baud rate and unit id in the station file; if it "
            "persists, call the maintenance technician.",
        ) % (dev, what)
    if isinstance(err, DeviceError):
        return QCoreApplication.translate("Errors", "Device fault"), QCoreApplication.translate(
            "Errors", "%s: %s\n\nClear the fault on the device, then press Connect and try again."
        ) % (dev, what)
    if isinstance(err, InputError) and err.msg_id == M_ROI_EMPTY:
        details = QCoreApplication.translate("Errors", "Details: %s") % what
        return roi_misses_scan_title(), f"{roi_misses_scan()}\n\n{details}"
    if isinstance(err, TypedValueError):
        return QCoreApplication.translate("Errors", err.title), f"{err.say()}\n\n{err.advice()}"
    if isinstance(err, InputError):
        return QCoreApplication.translate(
            "Errors", "Cannot use this input"
        ), QCoreApplication.translate(
            "Errors", "%s\n\nCorrect the file or value and try again."
        ) % what
    if isinstance(err, TruckLocError):
        return QCoreApplication.translate("Errors", "Cannot continue"), what
    if isinstance(err, MemoryError):
        return QCoreApplication.translate("Errors", "Out of memory"), QCoreApplication.translate(
            "Errors", "Not enough memory; open a scan with fewer points."
        )
    if isinstance(err, OSError):
        where = f" ({err.filename})" if getattr(err, "filename", None) else ""
        return QCoreApplication.translate(
            "Errors", "File or device error"
        ), f"{err.strerror or err}{where}"
    return QCoreApplication.translate("Errors", "Unexpected error"), QCoreApplication.translate(
        "Errors",
        "Something went wrong inside truckloc (%s: %s). The details are in the log file %s. "
        "Press Next truck to start over; if it happens again, call the maintenance technician.",
    ) % (type(err).__name__, what, log_path())


def roi_misses_scan_title() -> str:
    return QCoreApplication.translate("Errors", "The parking rectangle does not cover this scan")


def roi_misses_scan() -> str:
    """An empty ROI in operator terms: the truck is not where the site file's rectangle is."""
    return QCoreApplication.translate(
        "Errors",
        "The parking rectangle does not cover this scan: no part of a truck stands inside it. "
        "Either the truck is parked outside it, or the rectangle was set for another place. "
        "A technician sets the rectangle in Technician mode → ROI; then press Locate again.",
    )


def where_ports_are_set() -> str:
    """Where in the window a technician sets a device's serial port."""
    return QCoreApplication.translate(
        "Errors",
        "A technician sets it in Technician mode → Settings → Serial ports (station file), "
        "then presses Apply ports and reconnect.",
    )


def _ports_here() -> str:
    ports = machine_ports()
    return ", ".join(ports) if ports else QCoreApplication.translate("Errors", "none found")


def log_path() -> Path:
    from platformdirs import user_log_dir

    return Path(user_log_dir("truckloc", appauthor=False)) / "truckloc-gui.log"


def setup_logging() -> None:
    path = log_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handler: logging.Handler = logging.FileHandler(path, encoding="utf-8")
    except OSError:
        handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    if not log.handlers:
        log.addHandler(handler)
    log.setLevel(logging.INFO)


class ErrorReporter(QObject):
    """Lives on the GUI thread; ``report`` may be called from any thread."""

    _post = Signal(object, object)  # exception, device name
    shown = Signal(str, str)  # title, message (tests and the status bar listen)

    def __init__(self, parent: QWidget | None = None, *, dialogs: bool = True) -> None:
        super().__init__(parent)
        self._parent = parent
        self.dialogs = dialogs
        self.history: list[tuple[str, str]] = []
        self.boxes: list[tuple[QMessageBox, BaseException, str | None]] = []  # still open
        self._post.connect(self._show)
        self._old_hooks: tuple[object, object] | None = None

    def report(self, err: BaseException, device: str | None = None) -> None:
        if not isinstance(err, TruckLocError):
            log.error("unexpected error\n%s", "".join(traceback.format_exception(err)).rstrip())
        self._post.emit(err, device)

    @Slot(object, object)
    def _show(self, err: BaseException, device: object) -> None:
        title, message = user_message(err, device if isinstance(device, str) else None)
        self.history.append((title, message))
        self.shown.emit(title, message)
        if self.dialogs:
            box = QMessageBox(QMessageBox.Icon.Warning, title, message, parent=self._parent)
            box.setModal(False)
            box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
            entry = (box, err, device if isinstance(device, str) else None)
            self.boxes.append(entry)
            box.finished.connect(lambda _code, e=entry: self._closed(e))
            box.show()

    def _closed(self, entry: tuple[QMessageBox, BaseException, str | None]) -> None:
        if entry in self.boxes:
            self.boxes.remove(entry)

    def retranslate(self, device_name: Callable[[str], str] = lambda d: d) -> None:
        """Every message still open said again, from its error, in the language just
        installed (``device_name`` says a device's name in it)."""
        for box, err, device in self.boxes:
            title, message = user_message(err, None if device is None else device_name(device))
            box.setWindowTitle(title)
            box.setText(message)

    def install(self) -> None:
        """Route uncaught exceptions of the GUI thread and of other threads here."""
        self._old_hooks = (sys.excepthook, threading.excepthook)
        sys.excepthook = self._excepthook
        threading.excepthook = self._thread_hook

    def uninstall(self) -> None:
        if self._old_hooks is not None:
            sys.excepthook, threading.excepthook = self._old_hooks  # type: ignore[assignment]
            self._old_hooks = None

    def _excepthook(
        self, et: type[BaseException], ev: BaseException, tb: TracebackType | None
    ) -> None:
        if issubclass(et, KeyboardInterrupt):
            QCoreApplication.quit()
            return
        self.report(ev.with_traceback(tb))

    def _thread_hook(self, args: threading.ExceptHookArgs) -> None:
        if args.exc_value is not None:
            self.report(args.exc_value)
