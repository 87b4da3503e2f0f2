"""The live language switch's lookup: a text shown in one language found in the catalogue and
said in another, figures in formatted texts carried over (and translated when they are words
of the catalogue themselves), anything unknown left as it is."""

from __future__ import annotations

from truckloc_gui.i18n_zh import ZH_CN
from truckloc_gui.retranslate import catalogue, say_again


def test_plain_texts_go_both_ways() -> None:
    assert say_again("Scan", "en", "zh_CN") == ZH_CN["Scan"]
    assert say_again(ZH_CN["Scan"], "zh_CN", "en") == "Scan"
    assert say_again("Scan", "en", "en") == "Scan"


def test_formatted_texts_keep_their_figures() -> None:
    shown = "Scan complete: 1,234,567 points. Press Locate."
    zh = say_again(shown, "en", "zh_CN")
    assert zh == ZH_CN["Scan complete: %s points. Press Locate."].replace("%s", "1,234,567")
    assert say_again(zh, "zh_CN", "en") == shown


def test_a_figure_that_is_a_word_is_said_too() -> None:
    zh = say_again("Run 7: PASS, sent", "en", "zh_CN", ("RecordsUi", "PastRuns"))
    assert "7" in zh and ZH_CN["sent"] in zh and "sent" not in zh


def test_unknown_texts_stay() -> None:
    for text in ("12.93 m", "/dev/ttyUSB0", "", "c1"):
        assert say_again(text, "en", "zh_CN") == text


def test_no_bare_placeholder_pattern() -> None:
    """A template of figures alone ("%s") would match, and swallow, every text."""
    for found in catalogue().patterns.values():
        for pattern, _entry in found:
            assert pattern.pattern not in (r"(.+?)\Z", r"(.+?)\ (.+?)\Z")
