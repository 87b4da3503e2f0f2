"""The audit trail of the site calibration: who changed what, when, from which value to which,
and the check that only a signed-in technician can change it at all."""

from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import sqlalchemy as sa

from records import schema
from records.database import HistoryDatabase
from records.pins import Actor
from records.runs import json_ready


@dataclass(frozen=True)
class SiteChange:
    """One changed value, named by its dotted site-file key (e.g. ``roi.corners``)."""

    key: str
    old: Any  # JSON-ready (lists for arrays), None when absent
    new: Any


@dataclass(frozen=True)
class AuditEntry:
    """One line of the audit trail."""

    id: int
    at: datetime
    who: str
    role: str
    action: str
    target: str | None
    key: str
    old: Any
    new: Any


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if a is None or b is None:
            return False
        a_arr, b_arr = np.asarray(a), np.asarray(b)
        return a_arr.shape == b_arr.shape and bool(np.array_equal(a_arr, b_arr))
    return bool(a == b)


def _walk(prefix: str, old: Any, new: Any, out: list[SiteChange]) -> None:
    if dataclasses.is_dataclass(old) and type(old) is type(new):
        for f in dataclasses.fields(old):
            _walk(
                f"{prefix}.{f.name}" if prefix else f.name,
                getattr(old, f.name),
                getattr(new, f.name),
                out,
            )
    elif isinstance(old, dict) and isinstance(new, dict):
        for k in sorted(set(old) | set(new), key=str):
            _walk(f"{prefix}.{k}", old.get(k), new.get(k), out)
    elif not _same(old, new):
        out.append(SiteChange(key=prefix, old=json_ready(old), new=json_ready(new)))


def diff_sites(old: Any, new: Any) -> list[SiteChange]:
    """Every value that differs between two ``core.site.Site`` objects, by dotted key."""
    out: list[SiteChange] = []
    _walk("", old, new, out)
    return out


def record_site_changes(
    db: HistoryDatabase,
    actor: Actor | None,
    old: Any,
    new: Any,
    *,
    target: str | os.PathLike[str] | None = None,
    at: datetime | None = None,
) -> list[SiteChange]:
    """Write the differences between two sites to the audit trail (technician only)."""
    tech = db.require_technician(actor, "change the site calibration")
    changes = diff_sites(old, new)
    if changes:
        when = at or datetime.now(UTC)
        with db.begin() as conn:
            conn.execute(
                sa.insert(schema.audit),
                [
                    {
                        "at": when,
                        "who": tech.name,
                        "role": tech.role.value,
                        "action": "site-change",
                        "target": os.fspath(target) if target else None,
                        "key": c.key,
                        "old_value": json.dumps(c.old),
                        "new_value": json.dumps(c.new),
                    }
                    for c in changes
                ],
            )
    return changes


def save_site_audited(
    db: HistoryDatabase, actor: Actor | None, site: Any, path: str | os.PathLike[str]
) -> list[SiteChange]:
    """Save a site file the only way the GUI should: technician checked, changes audited first.

    The audit rows are written before the file, so a crash in between leaves a trail entry for a
    change that did not land rather than a change with no trail.
    """
    from core.site import load_site, save_site

    db.require_technician(actor, "change the site calibration")
    path = Path(path)
    old = load_site(path) if path.exists() else None
    if old is None:
        changes = [SiteChange(key="(new site file)", old=None, new=str(path))]
        tech = db.require_technician(actor, "change the site calibration")
        with db.begin() as conn:
            conn.execute(
                sa.insert(schema.audit).values(
                    at=datetime.now(UTC),
                    who=tech.name,
                    role=tech.role.value,
                    action="site-change",
                    target=str(path),
                    key=changes[0].key,
                    old_value=None,
                    new_value=json.dumps(changes[0].new),
                )
            )
    else:
        changes = record_site_changes(db, actor, old, site, target=path)
    save_site(site, path)
    return changes


def list_audit(
    db: HistoryDatabase, *, since: datetime | None = None, limit: int | None = None
) -> list[AuditEntry]:
    """The audit trail, newest first."""
    a = schema.audit
    q = sa.select(a).order_by(a.c.at.desc(), a.c.id.desc())
    if since is not None:
        q = q.where(a.c.at >= since)
    if limit is not None:
        q = q.limit(limit)
    with db.connect() as conn:
        rows = conn.execute(q).all()
    return [
        AuditEntry(
            id=r.id,
            at=r.at,
            who=r.who,
            role=r.role,
            action=r.action,
            target=r.target,
            key=r.key,
            old=None if r.old_value is None else json.loads(r.old_value),
            new=None if r.new_value is None else json.loads(r.new_value),
        )
        for r in rows
    ]
