"""The next step the window advises after a refusal, by its id: the driver re-parks only when
the truck was not found well, never when the load is the cause; said in Chinese too."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

import core.locate  # noqa: F401  (registers the method's reasons)
import core.sampling_plan as plan
from truckloc_gui.i18n import install_translators
from truckloc_gui.i18n_zh import ZH_CN
from truckloc_gui.refusal_advice import ADVICE_BY_ID, refused_message

REPARK = "Refused: %s Ask the driver to re-park, then scan again."
BY_LOAD = (plan.NO_SURFACE, plan.SHALLOW, plan.EMPTY, plan.BLOCKED, plan.PERSON, plan.NO_FLOOR)


@pytest.fixture
def english_after(qapp) -> Iterator[None]:  # type: ignore[no-untyped-def]
    yield
    install_translators(qapp, "en")


def test_a_refusal_caused_by_the_load_does_not_ask_to_re_park(qapp) -> None:  # type: ignore[no-untyped-def]
    for reason_id in BY_LOAD:
        assert reason_id in ADVICE_BY_ID
        text = refused_message(reason_id, "why.")
        assert text.startswith("Refused: why. ") and "re-park" not in text, reason_id
    assert "by hand" in refused_message(plan.SHALLOW, "x")
    assert "let the truck go" in refused_message(plan.EMPTY, "x")
    assert refused_message("corner_angle", "why.") == REPARK % "why."
    assert refused_message(None, "why.") == REPARK % "why."


def test_the_advice_is_said_in_chinese(qapp, english_after) -> None:  # type: ignore[no-untyped-def]
    install_translators(qapp, "zh_CN")
    load = refused_message(plan.NO_SURFACE, "原因。")
    assert (
        load
        == ZH_CN["Refused: %s The load, not the parking, is the cause: sample this truck by hand."]
        % "原因。"
    )
    assert ZH_CN[REPARK] % "原因。" == refused_message("corner_angle", "原因。")
    assert "重新停车" not in load
