"""Opening the history: an embedded SQLite file (WAL, full sync) by default, or a shared
PostgreSQL named by a URL, with the same schema, settings and roles on both."""

from __future__ import annotations

import json
import os
import time
import weakref
from dataclasses import asdict, dataclass, fields
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import platformdirs
import sqlalchemy as sa
from sqlalchemy.engine import Connection, Engine
from sqlalchemy.exc import (
    ArgumentError,
    IntegrityError,
    OperationalError,
    ProgrammingError,
    SQLAlchemyError,
)

from core.errors import InputError
from records import schema
from records.migrate import migrate
from records.pins import (
    Actor,
    PermissionDeniedError,
    Role,
    check_pin_format,
    hash_pin,
    verify_pin,
)

APP_NAME = "truckloc"
DB_ENV = "TRUCKLOC_DB"


@dataclass(frozen=True)
class RecordsSettings:
    """Depot-wide settings kept in the database, changed only by a technician."""

    retention_days: int | None = 90  # scan files older than this are pruned; None keeps all
    retention_runs: int | None = None  # keep the scan files of only the newest N runs
    verification_interval_days: int = 182  # six months
    verification_limit_m: float = 0.098


def default_data_dir() -> Path:
    """The platform's per-user data directory for truckloc (history and kept scans)."""
    return Path(platformdirs.user_data_dir(APP_NAME, appauthor=False))


SIM_HISTORY = "history-sim.sqlite3"


def sim_history_url() -> str:
    """The simulated station's own history (``truckloc demo`` records there), unresolved:
    simulated trucks never mix with a real station's runs."""
    return os.environ.get(DB_ENV) or str(default_data_dir() / SIM_HISTORY)


def resolve_url(url_or_path: str | os.PathLike[str] | None = None) -> str:
    """A SQLAlchemy URL from a URL, a file path, ``$TRUCKLOC_DB`` or nothing (the default file)."""
    if url_or_path is None:
        url_or_path = os.environ.get(DB_ENV) or default_data_dir() / "history.sqlite3"
    text = os.fspath(url_or_path)
    if "://" in text:
        if text.startswith(("postgresql://", "postgres://")):
            text = "postgresql+psycopg://" + text.split("://", 1)[1]
        return text
    return f"sqlite:///{Path(text).expanduser().resolve()}"


def _sqlite_pragmas(dbapi_conn: Any, _record: Any) -> None:
    cur = dbapi_conn.cursor()
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=FULL")
    cur.execute("PRAGMA foreign_keys=ON")
    cur.execute("PRAGMA busy_timeout=10000")
    cur.close()


def _display(url: str) -> str:
    try:
        return sa.make_url(url).render_as_string(hide_password=True)
    except ArgumentError:
        return url


class HistoryDatabase:
    """One open history: the engine, where kept scans live, and the technicians it authenticated."""

    def __init__(
        self,
        url_or_path: str | os.PathLike[str] | None = None,
        *,
        scan_dir: str | os.PathLike[str] | None = None,
        must_exist: bool = False,
    ) -> None:
        """Open (creating unless ``must_exist``) the history at a URL, a path or the default."""
        self.url = resolve_url(url_or_path)
        self.display_url = _display(self.url)
        try:
            parsed = sa.make_url(self.url)
        except ArgumentError as err:
            raise InputError(f"not a database URL or path: {url_or_path}") from err
        self.is_sqlite = parsed.get_backend_name() == "sqlite"
        if self.is_sqlite and parsed.database:
            if must_exist and not Path(parsed.database).is_file():
                raise InputError(f"no history database at {parsed.database}")
            Path(parsed.database).parent.mkdir(parents=True, exist_ok=True)
        self.scan_dir = Path(scan_dir) if scan_dir else self._default_scan_dir(parsed)
        self._issued: weakref.WeakSet[Actor] = weakref.WeakSet()
        try:
            self.engine: Engine = sa.create_engine(self.url, pool_pre_ping=not self.is_sqlite)
            if self.is_sqlite:
                sa.event.listen(self.engine, "connect", _sqlite_pragmas)
            self._create_schema()
        except (SQLAlchemyError, ModuleNotFoundError) as err:
            raise InputError(
                f"cannot open the history database {self.display_url}: {_first_line(err)}"
            ) from err

    def _create_schema(self) -> None:
        # Two lanes starting at once may race to create the tables: the loser retries once.
        for attempt in (1, 2, 3):
            try:
                schema.metadata.create_all(self.engine)
                self._check_schema_version()
                migrate(self.engine)
                return
            except (IntegrityError, ProgrammingError, OperationalError) as err:
                race = isinstance(err, IntegrityError) or "already exists" in str(err)
                if attempt == 3 or not race:
                    raise
                time.sleep(0.1 * attempt)

    def _default_scan_dir(self, parsed: sa.URL) -> Path:
        if self.is_sqlite and parsed.database:
            return Path(parsed.database).parent / "scans"
        return default_data_dir() / "scans"

    def _check_schema_version(self) -> None:
        with self.engine.begin() as conn:
            row = conn.execute(
                sa.select(schema.settings.c.value).where(schema.settings.c.key == "schema_version")
            ).first()
            if row is None:
                conn.execute(
                    sa.insert(schema.settings).values(
                        key="schema_version", value=json.dumps(schema.SCHEMA_VERSION)
                    )
                )
            elif json.loads(row.value) > schema.SCHEMA_VERSION:
                raise InputError(
                    f"the history at {self.display_url} was written by a newer truckloc "
                    f"(schema {row.value}); update truckloc"
                )

    def close(self) -> None:
        self.engine.dispose()

    def __enter__(self) -> HistoryDatabase:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def begin(self) -> Any:
        """A transaction: everything inside commits together or not at all."""
        return self.engine.begin()

    def connect(self) -> Connection:
        return self.engine.connect()

    # --- people and roles -------------------------------------------------------------

    def has_technician(self) -> bool:
        q = sa.select(sa.func.count()).select_from(schema.users)
        with self.connect() as conn:
            n = conn.execute(q.where(schema.users.c.role == Role.TECHNICIAN.value)).scalar_one()
        return n > 0

    def set_technician_pin(self, name: str, pin: str, *, by: Actor | None = None) -> None:
        """Create a technician or change a PIN; the first technician needs no one, later ones do."""
        name = name.strip()
        if not name:
            raise InputError("a technician needs a name")
        check_pin_format(pin)
        if self.has_technician():
            self.require_technician(by, "add a technician or change a PIN")
        who = by.name if by is not None else name
        now = datetime.now(UTC)
        with self.begin() as conn:
            conn.execute(sa.delete(schema.users).where(schema.users.c.name == name))
            conn.execute(
                sa.insert(schema.users).values(
                    name=name, role=Role.TECHNICIAN.value, pin_hash=hash_pin(pin), created_at=now
                )
            )
            _audit_pin(conn, now, who, name, "(changed)")

    def adopt_technician(self, name: str, pin_hash: str) -> None:
        """Create the first technician from a PIN hash made elsewhere (the window's old PIN,
        migrated once); refused once a technician exists or when the hash is not scrypt's."""
        name = name.strip()
        parts = pin_hash.split("$")
        if not name or len(parts) != 6 or parts[0] != "scrypt":
            raise InputError("a migrated technician needs a name and a scrypt PIN hash")
        if self.has_technician():
            raise PermissionDeniedError("the history has technicians: a PIN is not migrated")
        now = datetime.now(UTC)
        with self.begin() as conn:
            conn.execute(
                sa.insert(schema.users).values(
                    name=name, role=Role.TECHNICIAN.value, pin_hash=pin_hash, created_at=now
                )
            )
            _audit_pin(conn, now, name, name, "(migrated from the window's PIN)")

    def authenticate(self, name: str, pin: str) -> Actor:
        """Check a technician's PIN and return the actor that may calibrate and manage history."""
        with self.connect() as conn:
            row = conn.execute(
                sa.select(schema.users).where(schema.users.c.name == name.strip())
            ).first()
        if row is None or row.role != Role.TECHNICIAN.value or not verify_pin(pin, row.pin_hash):
            raise PermissionDeniedError("wrong technician name or PIN")
        actor = Actor(name=row.name, role=Role.TECHNICIAN)
        self._issued.add(actor)
        return actor

    def is_technician(self, actor: Actor | None) -> bool:
        return actor is not None and actor.role is Role.TECHNICIAN and actor in self._issued

    def require_technician(self, actor: Actor | None, what: str) -> Actor:
        """Raise PermissionDeniedError unless ``actor`` is a technician this database signed in."""
        if not self.is_technician(actor):
            raise PermissionDeniedError(f"only a technician signed in with a PIN may {what}")
        assert actor is not None
        return actor

    # --- settings ---------------------------------------------------------------------

    def settings(self) -> RecordsSettings:
        with self.connect() as conn:
            rows = conn.execute(sa.select(schema.settings)).all()
        stored = {r.key: json.loads(r.value) for r in rows}
        known = {f.name for f in fields(RecordsSettings)}
        return RecordsSettings(**{k: v for k, v in stored.items() if k in known})

    def update_settings(self, actor: Actor | None, **changes: Any) -> RecordsSettings:
        """Change depot settings (technician only); each change is written to the audit trail."""
        self.require_technician(actor, "change the records settings")
        assert actor is not None
        current = asdict(self.settings())
        unknown = set(changes) - set(current)
        if unknown:
            raise InputError(f"unknown records setting: {', '.join(sorted(unknown))}")
        new = RecordsSettings(**{**current, **changes})
        _validate_settings(new)
        now = datetime.now(UTC)
        with self.begin() as conn:
            for key, value in changes.items():
                if current[key] == value:
                    continue
                conn.execute(sa.delete(schema.settings).where(schema.settings.c.key == key))
                conn.execute(sa.insert(schema.settings).values(key=key, value=json.dumps(value)))
                conn.execute(
                    sa.insert(schema.audit).values(
                        at=now,
                        who=actor.name,
                        role=actor.role.value,
                        action="setting",
                        target="records",
                        key=key,
                        old_value=json.dumps(current[key]),
                        new_value=json.dumps(value),
                    )
                )
        return new


def _validate_settings(s: RecordsSettings) -> None:
    for name in ("retention_days", "retention_runs"):
        value = getattr(s, name)
        if value is not None and (not isinstance(value, int) or value < 1):
            raise InputError(f"{name} must be a whole number of at least 1, or none")
    if not isinstance(s.verification_interval_days, int) or s.verification_interval_days < 1:
        raise InputError("verification_interval_days must be a whole number of at least 1")
    if not 0 < float(s.verification_limit_m) < 10:
        raise InputError("verification_limit_m must be a length in metres above 0")


def _first_line(err: BaseException) -> str:
    text = str(getattr(err, "orig", None) or err).strip()
    return text.splitlines()[0] if text else type(err).__name__


def _audit_pin(conn: Connection, at: datetime, who: str, name: str, what: str) -> None:
    """A technician's PIN set or changed, in the audit trail (never the PIN itself)."""
    conn.execute(
        sa.insert(schema.audit).values(
            at=at,
            who=who,
            role=Role.TECHNICIAN.value,
            action="pin",
            target=name,
            key="pin",
            old_value=None,
            new_value=json.dumps(what),
        )
    )
