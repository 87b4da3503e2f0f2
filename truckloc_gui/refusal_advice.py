"""What the operator is told to do after a refusal, picked by the refusal's id: re-parking cures
a truck the method could not find well, not its load (grain not seen or too shallow, an empty
compartment, someone on it) nor a site without a floor height."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication

# error id -> which advice; every other refusal is the truck's place or the scan's: re-park
LOAD = "load"
ADVICE_BY_ID: dict[str, str] = {
    "sampling.no_surface": LOAD,
    "sampling.unseen_around": LOAD,
    "sampling.shallow": LOAD,
    "sampling.blocked": "blocked",
    "sampling.island": "blocked",
    "sampling.empty": "empty",
    "sampling.person": "person",
    "sampling.no_floor": "site",
}


def refused_message(error_id: str | None, reason: str) -> str:
    """The status line for a refused truck: the reason, then what to do next."""
    kind = ADVICE_BY_ID.get(error_id or "")
    if kind == LOAD:
        text = QCoreApplication.translate(
            "RefusalAdvice",
            "Refused: %s The load, not the parking, is the cause: sample this truck by hand.",
        )
    elif kind == "blocked":
        text = QCoreApplication.translate(
            "RefusalAdvice",
            "Refused: %s Clear what lies on the load (tarp, bows, ladder) or sample by hand.",
        )
    elif kind == "empty":
        text = QCoreApplication.translate(
            "RefusalAdvice", "Refused: %s Nothing to sample: let the truck go, or sample by hand."
        )
    elif kind == "person":
        text = QCoreApplication.translate(
            "RefusalAdvice", "Refused: %s Make sure no one is on the load, then scan again."
        )
    elif kind == "site":
        text = QCoreApplication.translate(
            "RefusalAdvice", "Refused: %s A technician must set the floor height in the site file."
        )
    else:
        text = QCoreApplication.translate(
            "MainWindow", "Refused: %s Ask the driver to re-park, then scan again."
        )
    return text % reason
