"""The calibration audit trail, the PIN hash and the operator/technician split."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import sqlalchemy as sa

from core.errors import InputError
from core.site import GroundConfig, RoiConfig, Site, load_site, save_site
from records import (
    Actor,
    PermissionDeniedError,
    diff_sites,
    hash_pin,
    list_audit,
    record_site_changes,
    save_site_audited,
    schema,
    verify_pin,
)
from records.database import HistoryDatabase


def _site() -> Site:
    patch = np.array([[0.0, 0.0, -2.0], [5.0, 0.0, -2.0], [0.0, 5.0, -2.0]])
    corners = np.array([[1.0, 1.0, -2.0], [4.0, 1.0, -2.0], [4.0, 15.0, -2.0], [1.0, 15.0, -2.0]])
    return Site(ground=GroundConfig(patch=patch), roi=RoiConfig(corners=corners))


def test_diff_names_every_changed_value() -> None:
    old = _site()
    new = copy.deepcopy(old)
    assert diff_sites(old, new) == []
    new.roi.corners[2, 1] = 15.5
    new.ground.normal = np.array([0.0, 0.01, 1.0])
    new.layout.side = "right"
    new.sampling.count = 7
    new.method.ransac_iterations = 300
    new.arm.transform = np.eye(4)
    changes = {c.key: c for c in diff_sites(old, new)}
    assert set(changes) == {
        "roi.corners",
        "ground.normal",
        "layout.side",
        "sampling.count",
        "method.ransac_iterations",
        "arm.transform",
    }
    assert changes["roi.corners"].old[2][1] == 15.0 and changes["roi.corners"].new[2][1] == 15.5
    assert changes["ground.normal"].old is None and changes["ground.normal"].new[1] == 0.01
    assert (changes["layout.side"].old, changes["layout.side"].new) == (None, "right")
    assert changes["arm.transform"].new == np.eye(4).tolist()


def test_site_changes_recorded_with_who_and_values(db: HistoryDatabase, technician: Actor) -> None:
    old, new = _site(), _site()
    new.roi.min_height = 0.4
    new.sampling.margin = 0.25
    changes = record_site_changes(db, technician, old, new, target="/srv/site.toml")
    assert len(changes) == 2
    trail = [e for e in list_audit(db) if e.action == "site-change"]
    assert {(e.key, e.old, e.new) for e in trail} == {
        ("roi.min_height", 0.3, 0.4),
        ("sampling.margin", 0.2, 0.25),
    }
    assert all(e.who == "Tech One" and e.role == "technician" for e in trail)
    assert all(e.target == "/srv/site.toml" for e in trail)


def test_save_site_audited_writes_file_and_trail(
    db: HistoryDatabase, technician: Actor, tmp_path: Path
) -> None:
    path = tmp_path / "site.toml"
    save_site_audited(db, technician, _site(), path)
    assert list_audit(db)[0].key == "(new site file)"
    changed = load_site(path)
    changed.layout.rear = "far"
    keys = [c.key for c in save_site_audited(db, technician, changed, path)]
    assert keys == ["layout.rear"] and load_site(path).layout.rear == "far"
    with pytest.raises(PermissionDeniedError):
        save_site_audited(db, Actor.operator("Olga"), _site(), path)
    assert load_site(path).layout.rear == "far"


def test_operator_cannot_alter_calibration(db: HistoryDatabase, tmp_path: Path) -> None:
    db.set_technician_pin("Tech One", "4821")
    with pytest.raises(PermissionDeniedError, match="technician"):
        record_site_changes(db, Actor.operator("Olga"), _site(), _site())
    with pytest.raises(PermissionDeniedError):
        db.set_technician_pin("Olga", "1111", by=Actor.operator("Olga"))
    path = tmp_path / "site.toml"
    save_site(_site(), path)
    with pytest.raises(PermissionDeniedError):
        save_site_audited(db, None, _site(), path)


def test_pin_is_stored_only_as_salted_scrypt(db: HistoryDatabase) -> None:
    db.set_technician_pin("Tech One", "4821")
    with db.connect() as conn:
        stored = conn.execute(sa.select(schema.users.c.pin_hash)).scalar_one()
    assert "4821" not in stored and stored.startswith("scrypt$")
    assert verify_pin("4821", stored) and not verify_pin("4822", stored)
    assert hash_pin("4821") != hash_pin("4821")  # a fresh salt each time
    assert not verify_pin("4821", "garbage")
    with pytest.raises(PermissionDeniedError, match="wrong technician name or PIN"):
        db.authenticate("Tech One", "0000")
    with pytest.raises(PermissionDeniedError):
        db.authenticate("Nobody", "4821")
    tech = db.authenticate("Tech One", "4821")
    db.set_technician_pin("Tech Two", "9911", by=tech)
    assert db.is_technician(db.authenticate("Tech Two", "9911"))
    db.set_technician_pin("Tech One", "5555", by=tech)
    with pytest.raises(PermissionDeniedError):
        db.authenticate("Tech One", "4821")
    pin_entries = [e for e in list_audit(db) if e.action == "pin"]
    assert len(pin_entries) == 3 and all("4821" not in str(e.new) for e in pin_entries)


def test_a_pin_hash_made_elsewhere_becomes_the_first_technician(sqlite_db) -> None:  # type: ignore[no-untyped-def]
    db = sqlite_db
    with pytest.raises(InputError, match="scrypt"):
        db.adopt_technician("technician", "salt$digest")
    db.adopt_technician("technician", hash_pin("4711"))
    assert db.authenticate("technician", "4711").name == "technician"
    with pytest.raises(PermissionDeniedError):
        db.adopt_technician("other", hash_pin("1111"))
    pins = [e for e in list_audit(db) if e.action == "pin"]
    assert [(e.who, e.new) for e in pins] == [("technician", "(migrated from the window's PIN)")]


def test_a_count_table_change_is_recorded_as_plain_rows(
    db: HistoryDatabase, technician: Actor
) -> None:
    from core.sampling_config import CountStep

    old, new = _site(), _site()
    new.sampling.count_by_length = [CountStep(up_to=8.0, count=3), CountStep(up_to=12.0, count=5)]
    record_site_changes(db, technician, old, new)  # the window's Apply of a count table
    trail = [e for e in list_audit(db) if e.action == "site-change"]
    assert [(e.key, e.new) for e in trail] == [
        ("sampling.count_by_length", [{"up_to": 8.0, "count": 3}, {"up_to": 12.0, "count": 5}])
    ]
