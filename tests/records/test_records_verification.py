"""The six-monthly verification against a tape-measured truck: pass, fail, due dates, roles."""

from __future__ import annotations

from datetime import timedelta

import pytest
from recordsdata import T0

from core.errors import InputError
from records import (
    Actor,
    PermissionDeniedError,
    last_passing,
    list_audit,
    list_verifications,
    needs_verification,
    record_verification,
)
from records.database import HistoryDatabase


def _verify(db: HistoryDatabase, actor: Actor, ml: float, mw: float, **kw: object):
    return record_verification(
        db,
        actor,
        reference="TR-1234",
        tape_length=12.96,
        tape_width=2.55,
        measured_length=ml,
        measured_width=mw,
        **kw,
    )  # type: ignore[arg-type]


def test_pass_within_limit_and_fail_beyond(db: HistoryDatabase, technician: Actor) -> None:
    ok = _verify(db, technician, 12.90, 2.60, at=T0)
    assert ok.passed and ok.limit == pytest.approx(0.098)
    assert ok.deviation == pytest.approx(0.06)
    assert ok.length_deviation == pytest.approx(-0.06) and ok.width_deviation == pytest.approx(0.05)
    bad = _verify(db, technician, 13.10, 2.55, at=T0 + timedelta(days=1))
    assert not bad.passed and bad.deviation == pytest.approx(0.14)
    edge = _verify(db, technician, 12.96 + 0.0979, 2.55, at=T0 + timedelta(days=2))
    assert edge.passed
    tight = _verify(db, technician, 12.90, 2.55, limit=0.05, at=T0 + timedelta(days=3))
    assert not tight.passed and tight.limit == 0.05
    history = list_verifications(db)
    assert [v.passed for v in history] == [False, True, False, True]
    assert history[0].technician == "Tech One" and history[0].reference == "TR-1234"
    last = last_passing(db)
    assert last is not None and last.id == edge.id


def test_needs_verification_after_the_interval(db: HistoryDatabase, technician: Actor) -> None:
    assert needs_verification(db, T0)  # never verified
    _verify(db, technician, 12.95, 2.55, at=T0)
    assert not needs_verification(db, T0 + timedelta(days=181))
    assert needs_verification(db, T0 + timedelta(days=183))
    _verify(db, technician, 14.0, 2.55, at=T0 + timedelta(days=182))
    assert needs_verification(db, T0 + timedelta(days=183))
    db.update_settings(technician, verification_interval_days=365)
    assert not needs_verification(db, T0 + timedelta(days=300))
    assert any(e.key == "verification_interval_days" and e.new == 365 for e in list_audit(db))


def test_limit_setting_and_bad_input(db: HistoryDatabase, technician: Actor) -> None:
    db.update_settings(technician, verification_limit_m=0.05)
    assert not _verify(db, technician, 12.90, 2.55).passed
    with pytest.raises(InputError, match="measured width"):
        _verify(db, technician, 12.9, -2.5)
    with pytest.raises(InputError, match="reference truck"):
        record_verification(
            db,
            technician,
            reference=" ",
            tape_length=1,
            tape_width=1,
            measured_length=1,
            measured_width=1,
        )
    with pytest.raises(InputError, match="unknown records setting"):
        db.update_settings(technician, colour="red")
    with pytest.raises(InputError, match="verification_limit_m"):
        db.update_settings(technician, verification_limit_m=0)


def test_operators_cannot_verify_or_change_settings(db: HistoryDatabase, technician: Actor) -> None:
    op = Actor.operator("Olga")
    with pytest.raises(PermissionDeniedError, match="technician"):
        _verify(db, op, 12.9, 2.55)
    forged = Actor(name="Tech One", role=technician.role)  # built by hand, not signed in
    with pytest.raises(PermissionDeniedError):
        _verify(db, forged, 12.9, 2.55)
    with pytest.raises(PermissionDeniedError):
        db.update_settings(op, retention_days=1)
    assert list_verifications(db) == []
