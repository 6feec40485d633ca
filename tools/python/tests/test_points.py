"""The one-point physics from Python against `spinfin CMD` on the same options: the same
fields and the same doubles (the CLI prints shortest round-trip numbers); the same one-line
message for bad input, as ValueError; missing files as OSError."""
import numpy as np
import pytest

import spinfin
from conftest import SOURCE, cli_error, cli_json, plain

VEHICLE = SOURCE / "configs" / "vehicles" / "paper-blunt-four-fin.json"

# (python function, its keyword arguments, the CLI command line for the same point)
CASES = [
    (spinfin.shock, dict(mach=3.0, deflection=10.0), ["shock", "--mach", "3.0", "--deflection", "10.0"]),
    (spinfin.shock, dict(mach=2.5, deflection=30, gamma=1.3), ["shock", "--mach", "2.5", "--deflection", "30", "--gamma", "1.3"]),
    (spinfin.expansion, dict(mach=2.0, turn=12.5), ["expansion", "--mach", "2.0", "--turn", "12.5"]),
    (spinfin.cone, dict(mach=6.0, half_angle=10.0), ["cone", "--mach", "6.0", "--half-angle", "10.0"]),
    (spinfin.cone, dict(mach=1.5, half_angle=40.0), ["cone", "--mach", "1.5", "--half-angle", "40.0"]),  # detached: nulls
    (spinfin.atmosphere, dict(altitude_m=35000.0), ["atmosphere", "--altitude-m", "35000.0"]),
    (spinfin.crossflow, dict(mach=8.0, half_angle=10.0, bluntness=0.1, alpha=5.0, step=15),
     ["crossflow", "--mach", "8.0", "--half-angle", "10.0", "--bluntness", "0.1", "--alpha", "5.0", "--step", "15"]),
    (spinfin.crossflow, dict(mach=5.0, half_angle=12.0, bluntness=0.2, alpha=3.0, entropy="sharp", station_x_over_rn=20.0),
     ["crossflow", "--mach", "5.0", "--half-angle", "12.0", "--bluntness", "0.2", "--alpha", "3.0", "--entropy", "sharp",
      "--station-x-over-rn", "20.0"]),
    (spinfin.body, dict(mach=8.0, half_angle=10.0, bluntness=0.1, alpha=4.0, moment_ref_x_over_d=1.5),
     ["body", "--mach", "8.0", "--half-angle", "10.0", "--bluntness", "0.1", "--alpha", "4.0", "--moment-ref-x-over-d", "1.5"]),
    (spinfin.fins, dict(vehicle=VEHICLE, mach=6.0, alpha=5.0, cant=2.0, roll=30.0),
     ["fins", "--vehicle", VEHICLE, "--mach", "6.0", "--alpha", "5.0", "--cant", "2.0", "--roll", "30.0"]),
]


@pytest.mark.parametrize("function,kwargs,args", CASES, ids=[" ".join(map(str, c[2][:3])) for c in CASES])
def test_same_fields_and_numbers_as_the_cli(function, kwargs, args):
    result = function(**kwargs)
    assert plain(result) == cli_json(*args)  # exact: every double equal, every key in the same place


def test_numeric_lists_are_numpy_arrays_over_roll():
    r = spinfin.crossflow(mach=8.0, half_angle=10.0, bluntness=0.1, alpha=5.0, step=15)
    assert isinstance(r["roll_deg"], np.ndarray) and r["roll_deg"].dtype == float
    np.testing.assert_array_equal(r["roll_deg"], np.arange(0.0, 181.0, 15.0))
    assert r["pressure_ratio"].shape == r["roll_deg"].shape
    assert isinstance(r["status"], str)


@pytest.mark.parametrize("function,kwargs,args", [
    (spinfin.shock, dict(mach=0.5, deflection=10.0), ["shock", "--mach", "0.5", "--deflection", "10.0"]),
    (spinfin.cone, dict(mach=3.0, half_angle=float("nan")), ["cone", "--mach", "3.0", "--half-angle", "nan"]),
    (spinfin.atmosphere, dict(altitude_m=90000), ["atmosphere", "--altitude-m", "90000"]),
    (spinfin.crossflow, dict(mach=8.0, half_angle=10.0, bluntness=0.1, alpha=5.0, step=7),  # does not divide 180
     ["crossflow", "--mach", "8.0", "--half-angle", "10.0", "--bluntness", "0.1", "--alpha", "5.0", "--step", "7"]),
    (spinfin.crossflow, dict(mach=8.0, half_angle=10.0, bluntness=0.1, alpha=5.0, entropy="fuzzy"),
     ["crossflow", "--mach", "8.0", "--half-angle", "10.0", "--bluntness", "0.1", "--alpha", "5.0", "--entropy", "fuzzy"]),
    (spinfin.fins, dict(vehicle=VEHICLE, mach=6.0, alpha=75.0), ["fins", "--vehicle", VEHICLE, "--mach", "6.0", "--alpha", "75.0"]),
])
def test_bad_input_is_a_value_error_with_the_cli_message(function, kwargs, args):
    message, code = cli_error(*args)
    assert code == 2
    with pytest.raises(ValueError) as e:
        function(**kwargs)
    assert str(e.value) == message


def test_a_missing_vehicle_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        spinfin.fins(vehicle=tmp_path / "nope.json", mach=6.0, alpha=5.0)


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError):
        spinfin.shock(mach=True, deflection=10.0)
    with pytest.raises(TypeError):
        spinfin.shock(mach=3.0)  # a required option missing
