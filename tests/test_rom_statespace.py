"""Modal models and their state-space form."""

import numpy as np
import pytest

from femodal.errors import InputError
from femodal.rom.statespace import (
    ModalModel,
    ModeId,
    combine,
    modal_model,
    passivity_margin,
    state_space,
    to_control,
)

F = np.array([10.0, 90.0, 300.0, 1000.0, 4000.0])


def _two_dof():
    return modal_model(
        [100.0, 800.0],
        [0.02, 0.05],
        [[0.1, 0.3], [0.2, -0.1]],
        ("a", "b"),
        modal_mass_kg=[2.0, 0.5],
    )


def test_state_space_response_equals_modal_mobility():
    m = _two_dof()
    ss = state_space(m)
    np.testing.assert_allclose(ss.frequency_response(F), m.mobility(F), rtol=1e-10)
    assert ss.is_stable()
    assert ss.inputs == ("Fa", "Fb") and ss.outputs == ("va", "vb")


def test_modal_mass_scaling_and_reciprocity():
    m = _two_dof()
    Y = m.mobility(F)
    np.testing.assert_allclose(Y, np.swapaxes(Y, 1, 2), rtol=1e-12)
    w = 2 * np.pi * 10.0  # far below both modes: receptance -> sum phi^2 / (m w_n^2)
    static = (0.1**2 / 2.0) / (2 * np.pi * 100) ** 2 + (0.3**2 / 0.5) / (2 * np.pi * 800) ** 2
    assert abs(Y[0, 0, 0] / (1j * w)) == pytest.approx(static, rel=0.02)


def test_passivity_check_catches_negative_damping():
    good = _two_dof()
    assert passivity_margin(good.mobility(np.geomspace(1, 1e4, 2000))) >= 0
    bad = ModalModel(
        stiffness=good.stiffness,
        damping=-good.damping,
        shapes=good.shapes,
        outputs=good.outputs,
        modes=good.modes,
    )
    assert passivity_margin(bad.mobility(np.geomspace(1, 1e4, 2000))) < 0
    assert not state_space(bad).is_stable()


def test_combine_is_block_diagonal_and_rejects_shared_outputs():
    a = modal_model([50.0], [0.1], [[0.2]], ("1",))
    b = modal_model([70.0, 300.0], [0.1, 0.2], [[0.1, 0.3]], ("2",))
    ab = combine([a, b])
    Y = ab.mobility(F)
    np.testing.assert_allclose(Y[:, 0, 1], 0)
    np.testing.assert_allclose(Y[:, 1, 1], b.mobility(F)[:, 0, 0])
    with pytest.raises(InputError, match="disjoint"):
        combine([a, a])


def test_without_drops_coordinates():
    m = _two_dof()
    one = m.without([1])
    assert one.n_modes == 1 and one.mode_labels == (m.mode_labels[0],)


def test_to_control_keeps_poles_and_names():
    pytest.importorskip("control")
    ss = state_space(_two_dof())
    sys = to_control(ss)
    np.testing.assert_allclose(
        np.sort_complex(sys.poles()), np.sort_complex(ss.poles()), rtol=1e-10
    )
    assert list(sys.input_labels) == list(ss.inputs)


def test_bad_input_names_the_field():
    with pytest.raises(InputError, match="modal_mass_kg"):
        modal_model([100.0], [0.01], [[1.0]], ("a",), modal_mass_kg=[0.0])
    with pytest.raises(InputError, match="shapes"):
        ModalModel(
            stiffness=np.eye(2),
            damping=np.eye(2),
            shapes=np.ones((1, 3)),
            outputs=("a",),
            modes=(ModeId("x"), ModeId("y")),
        )
