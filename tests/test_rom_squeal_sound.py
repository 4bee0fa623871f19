"""From a limit cycle to sound: tone amplitudes of the modal velocities, and the radiated power
against the mode's own σ (two paths through the same BEM)."""

import dataclasses

import numpy as np
import pytest

from femodal.errors import InputError
from femodal.rom.signals import ModeId
from femodal.rom.squeal.sound import squeal_sound, tone_amplitudes
from femodal.rom.squeal.timedomain import LimitCycle, TimeHistory
from femodal.sound import (
    AIR,
    Microphone,
    SoundSpec,
    mean_square_velocity,
    mode_radiation,
)
from femodal.sound.resample import surface_at


def history_of(basis, label, f_hz, amplitude, t_end=0.1, fs=40_000.0):
    t = np.arange(0.0, t_end, 1.0 / fs)
    i = basis.index(label)
    members = ("I", "II") if basis.n[i] > 0 else ("",)
    velocity = np.zeros((len(t), len(members) + 1))
    velocity[:, 0] = amplitude * np.cos(2 * np.pi * f_hz * t + 0.3)
    empty = np.zeros((len(t), 4))
    return TimeHistory(
        t=t,
        relative_velocity=empty,
        relative_displacement=empty,
        normal_load=np.ones((len(t), 1)),
        wheel_velocity=empty,
        wheel_displacement=empty,
        wheel_modal_velocity=velocity,
        # the last coordinate stands for residual flexibility: no basis index, not radiated
        wheel_modes=tuple(ModeId(label, i, m) for m in members) + (ModeId("residual"),),
    )


def test_tone_amplitudes_recover_a_sine():
    t = np.arange(0.0, 0.2, 1 / 20_000.0)
    v = 0.02 * np.cos(2 * np.pi * 2684.7 * t + 0.3)[:, None]
    history = TimeHistory(t, v, v, v, v, v, wheel_modal_velocity=v)
    amplitude = tone_amplitudes(history, 2684.7)
    assert abs(amplitude[0]) == pytest.approx(0.02, rel=1e-3)


def test_limit_cycle_power_is_the_modes_sigma_times_its_velocity(example_basis):
    label, f, amplitude = "(5,0)", 2684.7, 0.01  # m/s kg^1/2 of the modal coordinate
    history = history_of(example_basis, label, f, amplitude)
    cycle = LimitCycle(f, 0.0, 0.0, 0.0, 1.0, 0.0)
    spec = SoundSpec(microphones=(Microphone("near", 2.5, 1.2),), harmonics=1)
    sound = squeal_sound(example_basis, history, cycle, spec)
    i = example_basis.index(label)
    sigma = mode_radiation(example_basis, [f], [i]).sigma[0, 0]
    surface = surface_at(example_basis, f)
    u = surface.normal_displacement(example_basis.shapes[[i]])[0]
    v2 = mean_square_velocity(surface, int(example_basis.n[i]), amplitude * u)
    expected = AIR.impedance * surface.area_m2 * sigma * v2
    assert sound.power_w[0] == pytest.approx(expected, rel=2e-3)
    assert sound.spectra.total_dba[0] > sound.spectra.total_db[0]  # +1.3 dB(A) at 2.5 kHz
    assert sound.rows()[0]["f_hz"] == pytest.approx(f)


def test_a_microphone_inside_the_wheel_is_refused(example_basis):
    history = history_of(example_basis, "(2,0)", 355.7, 0.01)
    cycle = LimitCycle(355.7, 0.0, 0.0, 0.0, 1.0, 0.0)
    # the wheel's tape circle is 0.75 m from the track centre: 0.75 m lateral, 0.2 m above the
    # rail head is inside the rim
    spec = SoundSpec(microphones=(Microphone("in the rim", 0.75, 0.2),), harmonics=1)
    with pytest.raises(InputError, match="inside the wheel"):
        squeal_sound(example_basis, history, cycle, spec)
    no_modes = dataclasses.replace(history, wheel_modes=(ModeId("a"), ModeId("b")))
    with pytest.raises(InputError, match="built from a basis"):
        squeal_sound(example_basis, no_modes, cycle, SoundSpec())
