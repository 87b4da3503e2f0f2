"""The arm link's failures an operator meets, as registered messages (core.reasons), so the
window says them in the operator's language while the CLI keeps the English; ``{err}`` is the
line's own error, said in turn."""

from __future__ import annotations

from core.reasons import register

STATUS = "state {state}, fault {fault}, done {done}, ack plan {ack}, plan {plan} ({count} points)"
_LOST_BEFORE = "lost the arm link before the plan was started, for {lost:.1f} s ({err}); "

M_PROTOCOL = register("arm_protocol", "arm controller speaks protocol {got}, truckloc needs {need}")
M_NOT_READY = register(
    "arm_not_ready", "arm controller is not ready (" + STATUS + "); nothing was sent"
)
M_NOT_READY_WRITTEN = register(
    "arm_not_ready_written", "arm controller is not ready (" + STATUS + "); it was not started"
)
M_LOST_BEFORE_NOTHING = register("arm_lost_before_start", _LOST_BEFORE + "nothing was written")
M_LOST_BEFORE_WRITTEN = register(
    "arm_lost_before_start_written",
    _LOST_BEFORE + "the plan's points may have been written in part, but it was not started",
)
M_VERIFY = register(
    "arm_verify_failed",
    "arm controller does not hold the plan as written after {attempts} attempts; "
    "plan {plan} was not started",
)
M_REFUSED = register(
    "arm_refused_plan",
    "arm controller refused plan {plan} (state {state}, fault {fault}); it was not started",
)
M_LOST_PLAN = register(
    "arm_lost_plan",
    "arm controller lost plan {plan} before starting it (restarted?); it was not started, "
    "send it again",
)
M_NOT_TAKEN = register(
    "arm_plan_not_taken", "arm controller did not take plan {plan}; it was not started"
)
M_NO_ANSWER_AFTER_START = register(
    "arm_no_answer_after_start",
    "no answer from the arm controller after the start of plan {plan} for {wait:g} s: it may "
    "have started; check the machine before sending again",
)
M_COMMAND_NOT_CLEARED = register(
    "arm_command_not_cleared",
    "arm controller took plan {plan} but did not clear COMMAND within {wait:g} s; "
    "check the machine",
)
M_START_WITHDRAWN = register(
    "arm_start_withdrawn",
    "arm controller did not take plan {plan} within {wait:g} s; the start request was "
    "withdrawn (abort sent)",
)
M_START_NOT_WITHDRAWN = register(
    "arm_start_not_withdrawn",
    "arm controller did not take plan {plan} within {wait:g} s; the start request could not "
    "be withdrawn: check the machine",
)
M_LOST_DURING = register(
    "arm_lost_during_plan",
    "lost the arm link during plan {plan} after {done} of {count} points ({err}); the machine "
    "may still be running it: check it before sending again",
)
M_RESTARTED = register(
    "arm_restarted",
    "arm controller no longer holds plan {plan} (acknowledged {ack}, state {state}) after "
    "{done} of {count} points: it restarted; the plan was not restarted",
)
M_DONE_COUNT = register(
    "arm_done_count", "arm controller reports {done_now} points done after {done} of {count}"
)
M_PLAN_TIMEOUT = register(
    "arm_plan_timeout",
    "plan {plan} did not finish within {timeout:g} s ({done} of {count} points)",
)
