"""The history's tables, written once in SQLAlchemy Core so SQLite and PostgreSQL hold the same
records without hand-written SQL per backend."""

from __future__ import annotations

from datetime import UTC, datetime

from sqlalchemy import (
    BigInteger,
    Boolean,
    Column,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    TypeDecorator,
)

# Bumped only for a change older truckloc cannot live with; a column added later (an
# "addition", records/migrate.py) leaves it as it is, so older lanes on a shared history go on.
SCHEMA_VERSION = 1


class UTCDateTime(TypeDecorator[datetime]):
    """Timestamps stored as naive UTC and read back as aware UTC, the same on every backend."""

    impl = DateTime
    cache_ok = True

    def process_bind_param(self, value: datetime | None, dialect: object) -> datetime | None:
        if value is None:
            return None
        if value.tzinfo is None:
            raise ValueError("timestamps given to the history must carry a time zone")
        return value.astimezone(UTC).replace(tzinfo=None)

    def process_result_value(self, value: datetime | None, dialect: object) -> datetime | None:
        if value is None:
            return None
        return value.replace(tzinfo=UTC)


metadata = MetaData()

site_versions = Table(
    "site_versions",
    metadata,
    Column("hash", String(64), primary_key=True),
    Column("text", Text, nullable=False),
    Column("first_seen", UTCDateTime, nullable=False),
)

runs = Table(
    "runs",
    metadata,
    Column("id", Integer, primary_key=True, autoincrement=True),
    Column("started_at", UTCDateTime, nullable=False),
    Column("recorded_at", UTCDateTime, nullable=False),
    Column("station", String(200), nullable=False),
    Column("site_hash", String(64), ForeignKey("site_versions.hash"), nullable=False),
    Column("site_path", Text),
    Column("scan_path", Text),
    Column("scan_pruned", Boolean, nullable=False, default=False),
    Column("ok", Boolean, nullable=False),
    Column("error", Text),
    Column("length", Float),
    Column("width", Float),
    Column("corners", Text),  # JSON (4,3) scanner frame
    Column("corners_site", Text),  # JSON (4,2)
    Column("sampling_points", Text),  # JSON (K,3) scanner frame
    Column("sampling_points_arm", Text),  # JSON (K,3) or null
    Column("seed", String(64)),  # decimal; seeds may exceed 64 bits
    Column("result_json", Text, nullable=False),
    Column("overlay_json", Text),
    Column("levelling_json", Text),  # {"rotation": 3x3, "translation": 3}: p_site = R p + t
    Column("decision", String(16), nullable=False),  # sent | refused | aborted (old: failed)
    Column("operator", String(200), nullable=False),
    Column("truck_id", String(64)),  # registration or ticket number (records.truck_id), or null
    Column("plan_id", Integer),
    Column("arm_state", Integer),  # final contract STATE, when sent
    Column("arm_points_expected", Integer, nullable=False),
    Index("ix_runs_started_at", "started_at"),
    Index("ix_runs_length", "length"),
    Index("ix_runs_width", "width"),
    Index("ix_runs_decision", "decision"),
    Index("ix_runs_truck_id", "truck_id"),
)

arm_points = Table(
    "arm_points",
    metadata,
    Column("run_id", Integer, ForeignKey("runs.id", ondelete="CASCADE"), primary_key=True),
    Column("k", Integer, primary_key=True),
    Column("x", Float, nullable=False),
    Column("y", Float, nullable=False),
    Column("z", Float, nullable=False),
    Column("status", String(16), nullable=False),  # sampled | not_sampled | fault | aborted
    Column("reported_at", UTCDateTime),
    Column("fault", Integer, nullable=False, default=0),
)

verifications = Table(
    "verifications",
    metadata,
    Column("id", Integer, primary_key=True, autoincrement=True),
    Column("at", UTCDateTime, nullable=False),
    Column("technician", String(200), nullable=False),
    Column("reference", String(200), nullable=False),
    Column("tape_length", Float, nullable=False),
    Column("tape_width", Float, nullable=False),
    Column("measured_length", Float, nullable=False),
    Column("measured_width", Float, nullable=False),
    Column("deviation", Float, nullable=False),  # the larger of the two absolute deviations, m
    Column("limit", Float, nullable=False),
    Column("passed", Boolean, nullable=False),
    Column("run_id", Integer, ForeignKey("runs.id")),
    Column("scan_path", Text),
    Index("ix_verifications_at", "at"),
)

audit = Table(
    "audit",
    metadata,
    Column(
        "id", BigInteger().with_variant(Integer, "sqlite"), primary_key=True, autoincrement=True
    ),
    Column("at", UTCDateTime, nullable=False),
    Column("who", String(200), nullable=False),
    Column("role", String(16), nullable=False),
    Column("action", String(32), nullable=False),  # site-change | setting | pin
    Column("target", Text),  # site file path, setting name, user name
    Column("key", Text, nullable=False),  # e.g. "roi.corners"
    Column("old_value", Text),  # JSON
    Column("new_value", Text),  # JSON
    Index("ix_audit_at", "at"),
)

users = Table(
    "users",
    metadata,
    Column("name", String(200), primary_key=True),
    Column("role", String(16), nullable=False),
    Column("pin_hash", String(400), nullable=False),  # scrypt$n$r$p$salt_hex$hash_hex
    Column("created_at", UTCDateTime, nullable=False),
)

settings = Table(
    "settings",
    metadata,
    Column("key", String(100), primary_key=True),
    Column("value", Text, nullable=False),  # JSON
)
