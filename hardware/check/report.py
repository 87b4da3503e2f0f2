"""The station check's report: each step PASS, FAIL or SKIP with its figure and what to do next,
saved as JSON and text (and printable as a PDF) for the depot's commissioning file."""

from __future__ import annotations

import json
import os
import socket
import tempfile
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

PASS, FAIL, SKIP = "PASS", "FAIL", "SKIP"


@dataclass
class CheckStep:
    """One step: which device, what was checked, the outcome, the figure, what to do next."""

    device: str  # "lidar" | "drive" | "scan" | "arm"
    name: str
    outcome: str  # PASS | FAIL | SKIP
    figure: str = ""  # what was measured, for a person
    advice: str = ""  # what to do next (on FAIL or SKIP)
    values: dict[str, Any] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return self.outcome == PASS

    def line(self) -> str:
        text = f"{self.outcome:4}  {self.device:5}  {self.name}: {self.figure}"
        return text + (f"\n      -> {self.advice}" if self.advice else "")


def passed(device: str, name: str, figure: str, **values: Any) -> CheckStep:
    return CheckStep(device, name, PASS, figure, "", values)


def failed(device: str, name: str, figure: str, advice: str, **values: Any) -> CheckStep:
    return CheckStep(device, name, FAIL, figure, advice, values)


def skipped(device: str, name: str, why: str) -> CheckStep:
    return CheckStep(device, name, SKIP, why, "")


@dataclass
class CheckReport:
    """All steps of one station check."""

    station: str
    started: str = field(default_factory=lambda: datetime.now(UTC).isoformat(timespec="seconds"))
    computer: str = field(default_factory=socket.gethostname)
    steps: list[CheckStep] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(s.outcome != FAIL for s in self.steps)

    def failures(self) -> list[CheckStep]:
        return [s for s in self.steps if s.outcome == FAIL]

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": "truckloc-station-check",
            "version": 1,
            "station": self.station,
            "started": self.started,
            "computer": self.computer,
            "ok": self.ok,
            "steps": [asdict(s) for s in self.steps],
        }

    def to_text(self) -> str:
        head = [
            f"truckloc station check: {self.station}",
            f"started {self.started} on {self.computer}",
            "",
        ]
        tail = [
            "",
            "ALL STEPS PASSED"
            if self.ok
            else f"{len(self.failures())} STEP(S) FAILED: "
            + ", ".join(f"{s.device} {s.name}" for s in self.failures()),
        ]
        return "\n".join(head + [s.line() for s in self.steps] + tail) + "\n"

    def save(self, folder: str | Path, stem: str = "station-check") -> tuple[Path, Path]:
        """Write ``stem.json`` and ``stem.txt`` into ``folder`` (each atomically)."""
        d = Path(folder)
        d.mkdir(parents=True, exist_ok=True)
        js, txt = d / f"{stem}.json", d / f"{stem}.txt"
        _atomic_write(js, json.dumps(self.to_dict(), indent=2, default=_plain) + "\n")
        _atomic_write(txt, self.to_text())
        return js, txt


def _plain(v: Any) -> Any:
    try:
        return float(v)
    except (TypeError, ValueError):
        return str(v)


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_pdf(report: CheckReport, path: str | Path) -> Path:
    """The report as a printable A4 PDF (matplotlib's PdfPages, text pages), atomically."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.backends.backend_pdf import PdfPages
    from matplotlib.figure import Figure

    out = Path(path)
    lines = report.to_text().splitlines()
    per_page = 58
    tmp = out.with_name(f".{out.name}.part")
    try:
        with PdfPages(tmp) as pdf:
            for start in range(0, max(1, len(lines)), per_page):
                fig = Figure(figsize=(8.27, 11.69))
                for k, text in enumerate(lines[start : start + per_page]):
                    color = "#b00020" if text.startswith("FAIL") else "black"
                    fig.text(
                        0.06, 0.95 - k * 0.0155, text, family="monospace", size=7.5, color=color
                    )
                pdf.savefig(fig)
        os.replace(tmp, out)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return out
