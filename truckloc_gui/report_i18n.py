"""The PDF report in the reader's language: the texts of records.report_text are in the one
catalogue (resources/i18n/truckloc_<lang>.qm, context "Report", added by i18n_build); this gives
records.report (which knows no Qt) a translate function that needs no QApplication, so the
command line uses it too, and says the method's refusal reason from its id and figures."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QTranslator

from truckloc_gui.i18n import FIGURE_CONTEXT, I18N_DIR, LANGUAGES, REASON_CONTEXT

CONTEXT = "Report"


def window_language() -> str:
    """The language the running window shows (its installed catalogue's)."""
    from truckloc_gui.i18n import current_language

    return current_language()


def report_translator(code: str) -> Callable[[str], str]:
    """A translate function for records.report in ``code`` (identity for English), whose
    ``reason(msg_id, figures, english)`` says a registered refusal reason in ``code``; raises
    FileNotFoundError when the language's catalogue is not shipped."""
    if code == "en":
        return _english
    if code not in LANGUAGES:
        raise ValueError(f"no report language {code!r}; use one of {', '.join(LANGUAGES)}")
    translator = QTranslator()
    qm = I18N_DIR / f"truckloc_{code}.qm"
    if not translator.load(str(qm)):
        raise FileNotFoundError(f"the translation {qm} is missing")

    def translate(text: str) -> str:
        return translator.translate(CONTEXT, text) or text

    def reason(msg_id: str | None, figures: dict[str, Any], english: str) -> str:
        import core.locate  # noqa: F401  (its modules register the reasons)
        from core.reasons import REASONS

        template = REASONS.get(msg_id or "")
        said = translator.translate(REASON_CONTEXT, template) if template else ""
        if not said:
            return english
        words = {
            k: (translator.translate(FIGURE_CONTEXT, v) or v) if isinstance(v, str) else v
            for k, v in figures.items()
        }
        try:
            return said.format(**words)
        except (KeyError, IndexError, ValueError):
            return english

    translate.reason = reason  # type: ignore[attr-defined]
    translate.translator = translator  # type: ignore[attr-defined]  (keep it alive)
    return translate


def _english(text: str) -> str:
    return text
