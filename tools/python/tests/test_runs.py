"""fly, study, optimize and open against the CLI on the same inputs: the same files byte for
byte, DataFrames equal to the CSVs, dicts equal to the JSON files, errors as the CLI words them."""
import copy
import csv
import json

import pandas as pd
import pytest

import spinfin
from conftest import SOURCE, cli, cli_error

SCENARIO = SOURCE / "configs" / "scenarios" / "linear-reentry-demo.json"


def short_scenario():
    s = json.loads(SCENARIO.read_text())
    s["stop"]["max_time_s"] = 20.0  # through the first resonance, a fraction of a second to fly
    return s


def trajectory_study(samples=6):
    return {"name": "py-dispersion", "kind": "trajectory", "base": short_scenario(),
            "parameters": [{"path": "aero.trim_alpha_deg", "distribution": {"type": "uniform", "min": 0.5, "max": 1.5}},
                           {"path": "initial.spin_hz", "distribution": {"type": "normal", "mean": 3, "std": 0.2}}],
            "design": {"type": "monte_carlo", "samples": samples, "seed": 7}}


def write_json(path, doc):
    path.write_text(json.dumps(doc))
    return path


def assert_frame_is_the_csv(frame, path):
    """Every cell of the DataFrame is the CSV's text read as its number (or the text itself)."""
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    assert list(frame.columns) == rows[0]
    assert len(frame) == len(rows) - 1
    for j, name in enumerate(rows[0]):
        for i, row in enumerate(rows[1:]):
            cell, value = row[j], frame[name].iloc[i]
            if cell == "":
                assert pd.isna(value), (name, i)
            elif cell in ("true", "false"):  # yes/no columns read as booleans
                assert bool(value) is (cell == "true"), (name, i)
            else:
                try:
                    assert float(value) == float(cell), (name, i, value, cell)
                except ValueError:
                    assert str(value) == cell, (name, i)


def test_fly_writes_the_cli_files_and_returns_them(tmp_path):
    scenario = write_json(tmp_path / "s.json", short_scenario())
    r = cli("fly", scenario, "--out", tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    flight = spinfin.fly(scenario, out=tmp_path / "py", quiet=True)
    for name in ("trajectory.csv", "summary.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert flight.summary == json.loads(r.stdout)
    assert_frame_is_the_csv(flight.trajectory, tmp_path / "cli" / "trajectory.csv")
    # The module parses trajectory.csv itself (speed): the very frame pandas reads, dtypes included.
    pd.testing.assert_frame_equal(flight.trajectory, pd.read_csv(tmp_path / "cli" / "trajectory.csv",
                                                                 float_precision="round_trip"), check_exact=True)
    assert {"time_s", "alpha_total_deg", "spin_hz", "critical_spin_rad_s"} <= set(flight.trajectory.columns)
    # A dict and a JSON string go through the same reader: the same flight, no folder left.
    for given in (short_scenario(), json.dumps(short_scenario())):
        again = spinfin.fly(given, quiet=True)
        assert again.folder is None
        assert again.summary == flight.summary
        pd.testing.assert_frame_equal(again.trajectory, flight.trajectory, check_exact=True)
    opened = spinfin.open(tmp_path / "cli")
    assert isinstance(opened, spinfin.Flight) and opened.summary == flight.summary
    pd.testing.assert_frame_equal(opened.trajectory, flight.trajectory, check_exact=True)


def test_fly_bad_input_and_files(tmp_path):
    bad = short_scenario()
    bad["initial"]["speed_m_s"] = -5.0
    path = write_json(tmp_path / "bad.json", bad)
    message, code = cli_error("fly", path, "--out", tmp_path / "cli")
    assert code == 2
    with pytest.raises(ValueError) as e:
        spinfin.fly(path, out=tmp_path / "py", quiet=True)
    assert str(e.value) == message
    with pytest.raises(ValueError) as e:  # the same check on a dict, named <dict>
        spinfin.fly(bad, quiet=True)
    assert str(e.value) == message.replace(str(path), "<dict>")
    with pytest.raises(FileNotFoundError):
        spinfin.fly(tmp_path / "missing.json")
    with pytest.raises(ValueError):
        spinfin.fly(short_scenario(), threads=-1)


def test_study_gives_the_cli_bytes_and_dataframes(tmp_path):
    spec = write_json(tmp_path / "study.json", trajectory_study())
    r = cli("study", spec, "--out", tmp_path / "cli", "--quiet")
    assert r.returncode == 0, r.stderr
    calls = []
    s = spinfin.study(trajectory_study(), out=tmp_path / "py", threads=2, progress=lambda *a: calls.append(a))
    for name in ("results.csv", "study.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert_frame_is_the_csv(s.results, tmp_path / "cli" / "results.csv")
    assert s.run["rows"] == 6 and s.run["evaluated"] == 6
    assert calls[-1][:2] == (6, 6)  # (done, total, failed) ends complete
    opened = spinfin.open(tmp_path / "cli")
    assert isinstance(opened, spinfin.Study) and opened.study == s.study
    pd.testing.assert_frame_equal(opened.results, s.results, check_exact=True)


def test_study_with_a_summary_and_relative_base_from_the_current_directory(tmp_path, monkeypatch):
    # A grid over cant with the dispersion inside: summary.csv, and the base named relative to
    # the current directory (a dict has no folder of its own).
    spec = trajectory_study(samples=3)
    spec["base"] = "s.json"
    write_json(tmp_path / "s.json", short_scenario())
    spec["parameters"] = [{"path": "aero.roll_per_cant_per_rad", "values": [0.008, 0.012]}]
    spec["design"] = {"type": "grid", "inner": {"type": "monte_carlo", "samples": 3, "seed": 7,
                                               "parameters": trajectory_study()["parameters"]}}
    path = write_json(tmp_path / "nested.json", spec)
    r = cli("study", path, "--out", tmp_path / "cli", "--quiet")
    assert r.returncode == 0, r.stderr
    monkeypatch.chdir(tmp_path)
    s = spinfin.study(json.dumps(spec), out="py", quiet=True)
    for name in ("results.csv", "summary.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert_frame_is_the_csv(s.summary, tmp_path / "cli" / "summary.csv")


def test_study_bad_input_is_the_cli_message(tmp_path):
    bad = trajectory_study()
    bad["design"]["samples"] = -3
    path = write_json(tmp_path / "bad.json", bad)
    message, code = cli_error("study", path, "--out", tmp_path / "cli")
    assert code == 2
    with pytest.raises(ValueError) as e:
        spinfin.study(path, out=tmp_path / "py")
    assert str(e.value) == message
    with pytest.raises(ValueError, match="outside the allowed range"):
        spinfin.study(trajectory_study(), threads=5000)


def rosenbrock(evaluations=40):
    return {"name": "rosenbrock-disk", "kind": "rosenbrock", "base": {"x": 0, "y": 0},
            "variables": [{"path": "x", "min": -2, "max": 2, "initial": -1.2}, {"path": "y", "min": -2, "max": 2, "initial": 1}],
            "objective": {"minimize": "rosenbrock"},
            "constraints": [{"output": "disk", "max": 1}, {"output": "line", "min": -1}],
            "algorithm": "LN_COBYLA", "stop": {"max_evaluations": evaluations}}


def test_optimize_gives_the_cli_bytes(tmp_path):
    path = write_json(tmp_path / "opt.json", rosenbrock())
    r = cli("optimize", path, "--out", tmp_path / "cli", "--quiet")
    assert r.returncode == 0, r.stderr
    o = spinfin.optimize(rosenbrock(), out=tmp_path / "py", quiet=True)
    for name in ("history.csv", "best.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert o.best == json.loads((tmp_path / "cli" / "best.json").read_text())
    assert o.run["feasible"] is True and o.run["evaluations"] == len(o.history)
    assert_frame_is_the_csv(o.history, tmp_path / "cli" / "history.csv")
    opened = spinfin.open(tmp_path / "cli")
    assert isinstance(opened, spinfin.Optimization) and opened.best == o.best


def test_open_refuses_what_is_not_an_output_folder(tmp_path):
    with pytest.raises(ValueError, match="not a spinfin output folder"):
        spinfin.open(tmp_path)
    with pytest.raises(FileNotFoundError):
        spinfin.open(tmp_path / "missing")


def test_the_fast_csv_reader_types_columns_as_pandas_does(tmp_path):
    # Integers, floats with gaps, all-empty, yes/no with and without gaps, text with gaps, exponents.
    path = tmp_path / "t.csv"
    path.write_text("n,x,e,b,bg,s,big\n"
                    "0,0.1,,true,true,ok,1e300\n"
                    "7,,,false,,error,-2.5e-310\n"
                    "-3,3,,true,false,,0.30000000000000004\n")
    fast = pd.DataFrame(spinfin._core.read_plain_csv(path.read_bytes()))
    pd.testing.assert_frame_equal(fast, pd.read_csv(path, float_precision="round_trip"), check_exact=True)
    quoted = tmp_path / "q.csv"
    quoted.write_text('a,message\n1,"x, y"\n')
    assert spinfin._core.read_plain_csv(quoted.read_bytes()) is None  # pandas reads quoted files
