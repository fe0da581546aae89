# impnav.Controller and impnav.Plant: a closed loop written in Python reproduces the C++
# simulation (`impnav run`) of thesis scenarios with obstacles, step for step.
import numpy as np
import pytest

import impnav
from conftest import cli_error, scenario


def python_loop(path):
    ctl = impnav.Controller(path)
    plant = impnav.Plant(path)
    dt = ctl.dt
    steps = round(ctl.duration / dt)
    rows = {"q": [], "qd": [], "mode": []}
    tau = np.zeros(ctl.dof)
    for k in range(steps + 1):
        q, qd = plant.q, plant.qd
        ctl.step(q, qd, k * dt, dt, tau)  # tau written in place
        rows["q"].append(q)
        rows["qd"].append(qd)
        rows["mode"].append(ctl.mode)
        if k < steps:
            plant.step(tau)
    return {k: np.array(v) for k, v in rows.items()}


@pytest.mark.parametrize("name", ["thesis/fig4_3_4.yaml", "thesis/fig4_5_2.yaml"],
                         ids=["elbow3-sphere", "planar2-trap-navigation"])
def test_a_python_loop_reproduces_the_simulation(name):
    path = scenario(name)
    ref = impnav.run(path).trajectory
    got = python_loop(path)
    n = got["q"].shape[1]
    assert len(ref["t"]) == len(got["q"])  # record_every 1: every step
    for i in range(n):
        np.testing.assert_allclose(got["q"][:, i], ref[f"q{i + 1}"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(got["qd"][:, i], ref[f"qd{i + 1}"], rtol=0, atol=1e-12)
    assert list(got["mode"]) == list(ref["mode"])
    if "navigation" in name:
        assert "navigation" in got["mode"]  # the trap was detected and left


def test_step_writes_into_out_or_returns_a_new_array():
    ctl = impnav.Controller(scenario("thesis/fig4_3_4.yaml"))
    q0 = ctl.start_q
    qd0 = np.zeros(3)
    fresh = ctl.step(q0, qd0, 0.0, ctl.dt)
    ctl.reset()
    out = np.full(3, np.nan)
    same = ctl.step(q0, qd0, 0.0, ctl.dt, out=out)
    assert same is out or np.shares_memory(same, out)
    np.testing.assert_array_equal(out, fresh)
    assert np.all(np.abs(fresh) > 0)
    # lists are converted
    np.testing.assert_array_equal(ctl.step(list(q0), [0, 0, 0], 0.0, ctl.dt), fresh)
    with pytest.raises(ValueError, match=r"q: expected 3 values \(a 1-D array of numbers\)"):
        ctl.step(np.zeros(2), qd0, 0.0, ctl.dt)
    with pytest.raises(ValueError, match="out: expected a writable C-contiguous float64 array"):
        ctl.step(q0, qd0, 0.0, ctl.dt, out=np.zeros(4))
    with pytest.raises(ValueError, match="out: expected a writable C-contiguous float64 array"):
        ctl.step(q0, qd0, 0.0, ctl.dt, out=np.zeros(3, dtype=np.float32))


def test_controller_of_a_bad_scenario_raises_the_cli_message(tmp):
    bad = tmp / "bad.yaml"
    bad.write_text(scenario("thesis/fig4_3_4.yaml").read_text().replace("damping: 4.0", "damping: -1"))
    expected = cli_error("run", bad, "--out", tmp / "out")
    for cls in (impnav.Controller, impnav.Plant):
        with pytest.raises(ValueError) as e:
            cls(bad)
        assert str(e.value) == expected


def test_plant_refuses_a_step_that_blows_up(tmp):
    # the run of test_run.py's blow-up: `impnav run` stops it at step 2 (|qd1| > 1e4 rad/s)
    path = tmp / "blow.yaml"
    path.write_text(scenario("thesis/fig4_3_4.yaml").read_text()
                    .replace("stiffness: 4.0", "stiffness: 1e5").replace("damping: 4.0", "damping: 1e4"))
    ctl, plant = impnav.Controller(path), impnav.Plant(path)
    tau = np.zeros(3)
    ctl.step(plant.q, plant.qd, 0.0, ctl.dt, out=tau)
    plant.step(tau)
    ctl.step(plant.q, plant.qd, ctl.dt, ctl.dt, out=tau)
    q1, qd1 = plant.q, plant.qd
    with pytest.raises(RuntimeError, match=r"^step 2, t = 0.008 s: .*the integration is unstable"):
        plant.step(tau)
    np.testing.assert_array_equal(plant.q, q1)  # the state is the one before the step
    np.testing.assert_array_equal(plant.qd, qd1)
    assert plant.t == ctl.dt
