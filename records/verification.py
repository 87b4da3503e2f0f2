"""The six-monthly check against a tape-measured reference truck: deviation against the limit,
pass or fail, and whether the station is due for another check."""

from __future__ import annotations

import os
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from pathlib import Path

import sqlalchemy as sa

from core.errors import InputError, LocalizationError
from records import schema
from records.database import HistoryDatabase
from records.pins import Actor


@dataclass(frozen=True)
class Verification:
    """One recorded verification."""

    id: int
    at: datetime
    technician: str
    reference: str
    tape_length: float
    tape_width: float
    measured_length: float
    measured_width: float
    deviation: float  # max(|dL|, |dW|), metres
    limit: float
    passed: bool
    run_id: int | None
    scan_path: str | None

    @property
    def length_deviation(self) -> float:
        return self.measured_length - self.tape_length

    @property
    def width_deviation(self) -> float:
        return self.measured_width - self.tape_width


def _positive(name: str, value: float) -> float:
    v = float(value)
    if not 0 < v < 100:
        raise InputError(f"{name} must be a length in metres above 0, not {value}")
    return v


def record_verification(
    db: HistoryDatabase,
    actor: Actor | None,
    *,
    reference: str,
    tape_length: float,
    tape_width: float,
    measured_length: float,
    measured_width: float,
    limit: float | None = None,
    run_id: int | None = None,
    scan_path: str | os.PathLike[str] | None = None,
    at: datetime | None = None,
) -> Verification:
    """Record a verification (technician only); it passes when both deviations are within limit."""
    tech = db.require_technician(actor, "record a verification")
    if not reference.strip():
        raise InputError("name the reference truck (plate or fleet number)")
    tl, tw = _positive("tape length", tape_length), _positive("tape width", tape_width)
    ml, mw = (
        _positive("measured length", measured_length),
        _positive("measured width", measured_width),
    )
    lim = float(limit) if limit is not None else db.settings().verification_limit_m
    if not lim > 0:
        raise InputError("the verification limit must be above 0")
    deviation = max(abs(ml - tl), abs(mw - tw))
    row = {
        "at": at or datetime.now(UTC),
        "technician": tech.name,
        "reference": reference.strip(),
        "tape_length": tl,
        "tape_width": tw,
        "measured_length": ml,
        "measured_width": mw,
        "deviation": deviation,
        "limit": lim,
        "passed": bool(deviation <= lim),
        "run_id": run_id,
        "scan_path": os.fspath(scan_path) if scan_path else None,
    }
    with db.begin() as conn:
        new_id = int(
            conn.execute(sa.insert(schema.verifications).values(**row)).inserted_primary_key[0]
        )
    return Verification(id=new_id, **row)


def list_verifications(db: HistoryDatabase, *, limit: int | None = None) -> list[Verification]:
    """Verifications, newest first."""
    v = schema.verifications
    q = sa.select(v).order_by(v.c.at.desc(), v.c.id.desc())
    if limit is not None:
        q = q.limit(limit)
    with db.connect() as conn:
        return [Verification(**r._asdict()) for r in conn.execute(q).all()]


def last_passing(db: HistoryDatabase) -> Verification | None:
    v = schema.verifications
    q = sa.select(v).where(v.c.passed.is_(True)).order_by(v.c.at.desc(), v.c.id.desc()).limit(1)
    with db.connect() as conn:
        row = conn.execute(q).first()
    return None if row is None else Verification(**row._asdict())


def verification_due(db: HistoryDatabase, now: datetime | None = None) -> datetime | None:
    """When the next verification is due; None when the station was never verified."""
    last = last_passing(db)
    if last is None:
        return None
    return last.at + timedelta(days=db.settings().verification_interval_days)


def needs_verification(db: HistoryDatabase, now: datetime | None = None) -> bool:
    """True when no passing verification is younger than the interval (the GUI warns then)."""
    now = now or datetime.now(UTC)
    due = verification_due(db, now)
    return due is None or now >= due


def measure_scan(
    scan_path: str | os.PathLike[str],
    site_path: str | os.PathLike[str],
) -> tuple[float, float]:
    """Length and width the method measures on a recorded scan of the reference truck."""
    from core.formats import load_cloud
    from core.locate import locate
    from core.site import load_site

    result = locate(load_cloud(Path(scan_path)), load_site(Path(site_path)))
    if not result.ok or result.length is None or result.width is None:
        raise LocalizationError(f"the reference truck was not localized: {result.error}")
    return float(result.length), float(result.width)
