# impnav.run and impnav.sweep against `impnav run` / `impnav sweep`: the same files, the same
# numbers; bad input raises the CLI's message.
import csv
import json

import numpy as np
import pytest

import impnav
from conftest import cli, cli_error, scenario

THESIS = "thesis/fig4_3_4.yaml"  # elbow3 around a sphere


def without_wall_time(summary):
    return {k: v for k, v in summary.items() if k != "wall_time_s"}


def test_run_equals_the_cli(tmp):
    status, _, err = cli("run", scenario(THESIS), "--out", tmp / "cli", "--no-plots", "--quiet")
    assert status == 0, err
    r = impnav.run(scenario(THESIS), tmp / "py")
    assert r.status == 0 and r.error == "" and r.name == "fig4_3_4"
    assert r.dir == tmp / "py" / "fig4_3_4"
    cli_dir = tmp / "cli" / "fig4_3_4"
    assert (r.dir / "trajectory.csv").read_bytes() == (cli_dir / "trajectory.csv").read_bytes()
    expected = json.loads((cli_dir / "summary.json").read_text())
    assert without_wall_time(r.summary) == without_wall_time(expected)
    # .trajectory: every column of the CLI's trajectory.csv (read here by the csv module), as
    # numbers (empty cells NaN) or, for mode and flags, as text
    with open(cli_dir / "trajectory.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert list(r.trajectory) == rows[0]
    for i, name in enumerate(rows[0]):
        cells = [row[i] for row in rows[1:]]
        if name in ("mode", "flags"):
            assert list(r.trajectory[name]) == cells, name
        else:
            expected_col = np.array([float(c) if c else np.nan for c in cells])
            np.testing.assert_array_equal(r.trajectory[name], expected_col, err_msg=name)
    assert r.trajectory["mode"][0] == "impedance"
    assert r.summary["reached"] is True


def test_run_from_text_and_from_a_dict_equal_the_file(tmp):
    text = scenario(THESIS).read_text()
    from_file = impnav.run(scenario(THESIS))
    from_text = impnav.run(text)  # named "scenario": no `name:` key in the file
    assert from_text.name == "scenario" and from_text.dir is None
    for name in ("x", "y", "z", "q1", "q2", "q3", "tau1"):
        np.testing.assert_array_equal(from_text.trajectory[name], from_file.trajectory[name])
    as_dict = {
        "name": "d", "robot": {"model": "elbow3"}, "start": [0.40, 0.25, 0.27],
        "target": [0.40, -0.25, 0.25], "obstacles": [{"center": [0.4, 0.0, 0.25], "radius": 0.05}],
        "controller": {"type": "impedance", "stiffness": 4.0, "damping": 4.0,
                       "repulsion": {"gain": 5000, "range": 0.05, "damping": 10.0},
                       "joint_limit_damping": 10.0},
        "simulation": {"dt": 0.004, "duration": 20.0, "integrator": "euler"},
        "success": {"tolerance": 0.002},
    }
    from_dict = impnav.run(as_dict)
    assert from_dict.name == "d"
    np.testing.assert_array_equal(from_dict.trajectory["q2"], from_file.trajectory["q2"])


def test_a_run_that_blows_up_has_status_3(tmp):
    path = tmp / "blow.yaml"
    path.write_text(scenario(THESIS).read_text().replace("stiffness: 4.0", "stiffness: 1e5")
                    .replace("damping: 4.0", "damping: 1e4"))
    status, _, err = cli("run", path, "--out", tmp / "cli", "--no-plots", "--quiet")
    assert status == 3
    r = impnav.run(path)
    assert r.status == 3
    assert f"blow: the run stopped: {r.error}" in err
    assert "exceeds 10000 rad/s" in r.error
    assert r.summary["status"] == 3


def test_bad_scenarios_raise_the_cli_message(tmp):
    bad = tmp / "bad.yaml"
    bad.write_text(scenario(THESIS).read_text().replace("stiffness:", "stifness:"))
    for path in (bad, tmp / "missing.yaml", tmp):
        expected = cli_error("run", path, "--out", tmp / "out", "--no-plots")
        with pytest.raises(ValueError) as e:
            impnav.run(path, tmp / "out")
        assert str(e.value) == expected
        assert not (tmp / "out").exists()  # nothing written
    with pytest.raises(ValueError, match=r"^scenario: robot"):
        impnav.run({"start": [0.4, 0.2, 0.3]})


SPEC = """name: small
seed: 11
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  controller: {stiffness: 4.0, damping: 4.0, repulsion: {gain: 5000, range: 0.05}}
  simulation: {duration: 0.5}
random:
  samples: 2
  controller.repulsion.gain: {uniform: [3000, 6000]}
scenes:
  count: 2
  obstacles: [1, 3]
  radius: [0.03, 0.05]
  endpoints:
    region: {min: [0.25, -0.3, 0.1], max: [0.5, 0.3, 0.4]}
    distance: [0.25, 0.45]
"""


def test_sweep_equals_the_cli(tmp):
    spec = tmp / "spec.yaml"
    spec.write_text(SPEC)
    status, _, err = cli("sweep", spec, "--out", tmp / "cli", "--threads", "1", "--quiet")
    assert status == 0, err
    s = impnav.sweep(spec, tmp / "py", threads=1)
    assert s.runs == 4 and s.invalid == 0 and s.failed == 0 and s.name == "small"
    assert (tmp / "py" / "runs.csv").read_bytes() == (tmp / "cli" / "runs.csv").read_bytes()
    assert s.aggregate["runs"] == 4
    s2 = impnav.sweep(SPEC, tmp / "text", threads=1)  # YAML text
    assert (tmp / "text" / "runs.csv").read_bytes() == (tmp / "cli" / "runs.csv").read_bytes()
    bad = tmp / "bad.yaml"
    bad.write_text(SPEC.replace("samples:", "sampels:"))
    expected = cli_error("sweep", bad, "--out", tmp / "bad")
    with pytest.raises(ValueError) as e:
        impnav.sweep(bad, tmp / "bad")
    assert str(e.value) == expected
    assert s2.threads == 1


def test_run_with_plots_draws_the_pictures(tmp):
    short = tmp / "short.yaml"  # 1 s of fig4_2_2 (planar2, a circle): gnuplot's time is the rows'
    short.write_text(scenario("thesis/fig4_2_2.yaml").read_text().replace("duration: 20.0", "duration: 1.0"))
    r = impnav.run(short, tmp / "out", plots=True)
    files = {p.name for p in r.dir.iterdir()}
    assert {"path.png", "time.png", "plot.gp", "trajectory.csv", "summary.json"} <= files
    marker = (r.dir / ".impnav-run").read_text()
    assert "path.png" in marker  # an impnav run folder: a later run may replace it
