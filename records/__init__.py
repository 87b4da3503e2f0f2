"""Records: the run history, the six-monthly verification, the calibration audit trail and the
per-run report. No Qt here: the records' views are in ``truckloc_gui.widgets`` and
``truckloc_gui.records_view``."""

from records.audit import (
    AuditEntry,
    SiteChange,
    diff_sites,
    list_audit,
    record_site_changes,
    save_site_audited,
)
from records.database import HistoryDatabase, RecordsSettings, resolve_url
from records.export import export_csv
from records.history import (
    count_runs,
    delete_runs,
    get_run,
    list_runs,
    record_run,
    site_hash,
)
from records.pins import Actor, PermissionDeniedError, Role, hash_pin, verify_pin
from records.runs import (
    ArmPointReport,
    RunFilter,
    RunRecord,
    RunSummary,
    arm_points_from_plan,
)
from records.scans import load_run_scan, prune_scans
from records.verification import (
    Verification,
    last_passing,
    list_verifications,
    needs_verification,
    record_verification,
)

__all__ = [
    "Actor",
    "ArmPointReport",
    "AuditEntry",
    "HistoryDatabase",
    "PermissionDeniedError",
    "RecordsSettings",
    "Role",
    "RunFilter",
    "RunRecord",
    "RunSummary",
    "SiteChange",
    "Verification",
    "arm_points_from_plan",
    "count_runs",
    "delete_runs",
    "diff_sites",
    "export_csv",
    "get_run",
    "hash_pin",
    "last_passing",
    "list_audit",
    "list_runs",
    "list_verifications",
    "load_run_scan",
    "needs_verification",
    "prune_scans",
    "record_run",
    "record_site_changes",
    "record_verification",
    "resolve_url",
    "save_site_audited",
    "site_hash",
    "verify_pin",
]
