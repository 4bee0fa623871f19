"""Fixtures of the study command tests (registered by conftest.py's pytest_plugins)."""

import pytest


@pytest.fixture
def fail_thin_webs(monkeypatch):
    """A run-time failure of one design (as an eigen-solver failure would be): the basis of the
    20 mm web cannot be had."""
    import femodal.app.study.runner as runner
    from femodal.errors import ConvergenceError

    state_basis = runner.state_basis

    def failing(state, store):
        if state.params.get("web_thickness_m") == 0.02:
            raise ConvergenceError("deliberate eigen-solver failure of the thin web")
        return state_basis(state, store)

    monkeypatch.setattr(runner, "state_basis", failing)
