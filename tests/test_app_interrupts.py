"""femodal.app.interrupts: a signal always reaches the command, and held blocks finish whole."""

import os
import signal
import subprocess
import sys
import time

import pytest

from femodal.app.interrupts import RESEND_S, Interrupted, handled, held, unwinding

DEADLINE_S = 60.0  # far above the one-second repeat: only a lost signal reaches it


def _wait_for_the_exception() -> None:
    deadline = time.monotonic() + DEADLINE_S
    while time.monotonic() < deadline:
        time.sleep(0.01)  # polling for the exception, which ends the loop
    pytest.fail("the signal's exception never arrived")


class _Swallows:
    """Sends SIGTERM to its own process while it is finalized: the handler's exception is raised
    inside ``__del__``, where Python prints it and carries on (what broke a CI run)."""

    def __del__(self):
        os.kill(os.getpid(), signal.SIGTERM)
        for _ in range(100_000):  # bytecode for the handler to run in
            pass


def test_a_signal_whose_exception_a_finalizer_swallowed_is_sent_again(monkeypatch):
    swallowed = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: swallowed.append(u.exc_type))
    with handled(), pytest.raises(Interrupted):
        _Swallows()  # finalized at once
        _wait_for_the_exception()
    assert swallowed == [Interrupted]  # the first one was lost, the repeat arrived


def test_sigint_raises_keyboard_interrupt():
    with handled(), pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        _wait_for_the_exception()


def test_a_held_block_runs_to_its_end_and_then_raises():
    done = []
    with handled(), pytest.raises(Interrupted):
        with held():
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(
                2.5 * RESEND_S
            )  # longer than the repeat interval: repeats are noted, not raised
            done.append(True)
    assert done == [True]


def test_after_unwinding_signals_are_ignored():
    with handled():
        unwinding()
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.2)  # a handler would raise here at once


def test_the_previous_handlers_come_back():
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with handled():
        pass
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


def test_the_cli_loads_nothing_heavy_before_its_signal_handlers():
    """``femodal`` installs its SIGINT/SIGTERM handlers first thing in main(); what loads before
    (the cli module itself) is the standard library and the handlers: no rich, no command
    module, no numerical library. A Ctrl-C at start-up then ends in one line, not in an import's
    traceback (a study interrupted at 0.3 s printed rich.progress's)."""
    code = (
        "import sys, femodal.app.cli\n"
        "heavy = [m for m in ('rich', 'numpy', 'femodal.app.common', 'femodal.app.study')"
        " if m in sys.modules]\n"
        "print(heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
