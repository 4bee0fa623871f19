"""Mode labels (femodal.modes.labels): one format and one parse, round trips for every family."""

import pytest

from femodal.errors import InputError
from femodal.frames import Direction
from femodal.modes.labels import ModeLabel, mode_label
from femodal.rom.contact.point import ContactOutput, output_names


@pytest.mark.parametrize(
    "text",
    [
        "(0,0)",
        "(2,1)",
        "(12,3)#2",
        "(3,r)",
        "(0,c)",
        "(4,layer)",
        "(1,centre)#3",
        "rigid",
        "rigid#2",
    ],
)
def test_a_label_round_trips(text):
    assert str(ModeLabel.parse(text)) == text


def test_fields_and_base():
    label = ModeLabel.parse("(4,r)#2")
    assert (label.n, label.family, label.m, label.repeat) == (4, "radial", -1, 2)
    assert label.base() == "(4,r)" == mode_label(4, "radial")
    assert mode_label(2, "axial", 0) == "(2,0)"


@pytest.mark.parametrize("text", ["(2,x)", "2,0", "(a,0)", "", "(3,r)#"])
def test_text_that_is_no_label_is_refused(text):
    assert not ModeLabel.is_label(text)
    with pytest.raises(InputError, match="not a mode label"):
        ModeLabel.parse(text)


def test_contact_outputs_name_a_contact_and_a_direction():
    assert output_names("tread", (1, 3, 6)) == ("tread.1", "tread.3", "tread.6")
    out = ContactOutput.parse("flange2.3")
    assert out == ("flange2", Direction.NORMAL) and str(out) == "flange2.3"
    assert Direction.SPIN.code == "6"
    with pytest.raises(InputError, match="contact signal"):
        ContactOutput.parse("tread.7")
