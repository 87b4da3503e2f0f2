"""Every registered message (refusal reasons, device messages, site and scan file errors) has a
Chinese sentence that takes the same figures, and the compiled catalogue the window loads holds
it: a message added without its Chinese, or with the build step forgotten, fails here."""

from __future__ import annotations

import re
import string

import pytest
from PySide6.QtCore import QTranslator

from truckloc_gui.i18n import FIGURE_CONTEXT, I18N_DIR, REASON_CONTEXT
from truckloc_gui.i18n_build import registered_messages
from truckloc_gui.i18n_zh import ZH_CN_FIGURES, ZH_CN_REASONS

MESSAGES = registered_messages()  # imports every core and hardware module that registers one


def _figures(template: str) -> set[tuple[str, str, str | None]]:
    """The template's figures as (name, format spec, conversion)."""
    return {
        (name, spec or "", conv)
        for _text, name, spec, conv in string.Formatter().parse(template)
        if name is not None
    }


@pytest.fixture(scope="module")
def catalogue() -> QTranslator:
    tr = QTranslator()
    assert tr.load(str(I18N_DIR / "truckloc_zh_CN.qm")), "no compiled Chinese catalogue"
    return tr


def test_the_walk_finds_the_site_and_scan_file_messages() -> None:
    for msg_id in ("site_not_whole", "site_at_least", "site_missing_key_at_line", "roi_area"):
        assert msg_id in MESSAGES
    assert len(MESSAGES) > 100


@pytest.mark.parametrize("msg_id", sorted(MESSAGES))
def test_every_message_has_chinese_with_its_figures(msg_id: str, catalogue: QTranslator) -> None:
    english = MESSAGES[msg_id]
    chinese = ZH_CN_REASONS.get(english)
    assert chinese, f"{msg_id}: no Chinese for {english!r}"
    assert _figures(chinese) == _figures(english), f"{msg_id}: figures differ"
    if re.search(r"[A-Za-z]", re.sub(r"\{[^}]*\}", "", english)):  # words, not figures only
        assert re.search(r"[\u4e00-\u9fff]", chinese), f"{msg_id}: no Chinese word"
    assert catalogue.translate(REASON_CONTEXT, english) == chinese, (
        f"{msg_id}: the .qm lacks it; run python -m truckloc_gui.i18n_build"
    )


def test_every_figure_word_is_in_the_catalogue(catalogue: QTranslator) -> None:
    for word, chinese in ZH_CN_FIGURES.items():
        assert catalogue.translate(FIGURE_CONTEXT, word) == chinese, word
