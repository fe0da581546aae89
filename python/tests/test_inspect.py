# impnav.inspect and impnav.Arm against `impnav inspect` (the CLI's JSON), to 1e-12.
import json

import numpy as np
import pytest

import impnav
from conftest import SOURCE_DIR, cli, cli_error

STATES = [
    ("elbow3", [0.3, -0.7, 1.1], [0.5, -1.2, 2.0], [1.0, -2.0, 0.5], None),
    ("planar2", [0.4, 1.3], [-0.8, 0.6], [0.2, -0.1], [0.0, -9.81]),
    ("panda", [0.1, -0.4, 0.2, -2.0, 0.3, 1.6, 0.7], [0.2, -0.1, 0.3, 0.1, -0.2, 0.4, 0.1],
     [1.0, 2.0, -1.0, 0.5, 0.2, -0.1, 0.05], None),
    ("ur5e", [0.2, -1.1, 1.4, -0.5, 1.2, 0.3], [0.1] * 6, [0.0] * 6, [0.0, 0.0, -9.0]),
]


def csv(v):
    return ",".join(repr(float(x)) for x in v)


@pytest.mark.parametrize("robot,q,qd,tau,gravity", STATES, ids=[s[0] for s in STATES])
def test_inspect_equals_the_cli(robot, q, qd, tau, gravity):
    args = ["inspect", "--robot", robot, "--q", csv(q), "--qd", csv(qd), "--tau", csv(tau)]
    if gravity is not None:
        args += ["--gravity", csv(gravity)]
    status, out, err = cli(*args)
    assert status == 0, err
    expected = json.loads(out)
    got = impnav.inspect(robot, np.array(q), qd, tau, gravity=gravity)
    assert list(got) == list(expected)  # the same keys, in the CLI's order
    for key, value in expected.items():
        assert isinstance(got[key], np.ndarray)
        np.testing.assert_allclose(got[key], np.array(value), rtol=0, atol=1e-12, err_msg=key)


def test_arm_from_a_file_with_a_tool_equals_the_cli():
    urdf = SOURCE_DIR / "robots" / "panda.urdf"
    q = [0.3, 0.2, -0.1, -1.5, 0.1, 1.2, 0.4]
    status, out, err = cli("inspect", "--robot", urdf, "--tool", "panda_link8", "--q", csv(q),
                           "--payload", "0.5")
    assert status == 0, err
    expected = json.loads(out)
    arm = impnav.Arm(str(urdf), tool="panda_link8", payload=0.5)
    assert arm.is_chain and arm.dof == 7 and arm.dim == 3
    got = arm.inspect(q)
    for key, value in expected.items():
        np.testing.assert_allclose(got[key], np.array(value), rtol=0, atol=1e-12, err_msg=key)


def test_arm_methods_are_the_inspected_fields():
    arm = impnav.Arm("elbow3")
    q, qd, tau = np.array([0.2, -0.5, 0.9]), np.array([0.3, 0.1, -0.4]), np.array([1.0, 0, 2.0])
    full = arm.inspect(q, qd, tau)
    np.testing.assert_array_equal(arm.position(q), full["x"])
    np.testing.assert_array_equal(arm.jacobian(q), full["J"])
    np.testing.assert_array_equal(arm.mass_matrix(q), full["M"])
    np.testing.assert_array_equal(arm.bias(q, qd), full["bias"])
    np.testing.assert_array_equal(arm.forward_dynamics(q, qd, tau), full["qdd"])
    # and they are the physics: M qdd + bias = tau (no friction set)
    np.testing.assert_allclose(full["M"] @ full["qdd"] + full["bias"], tau, atol=1e-12)


BAD = [
    # (python call, the CLI's arguments)
    (lambda: impnav.inspect("elbow3", [0.1, 0.2]), ["--robot", "elbow3", "--q", "0.1,0.2"]),
    (lambda: impnav.inspect("nope", [0.1]), ["--robot", "nope", "--q", "0.1"]),
    (lambda: impnav.inspect("planar2", [0.1, 0.2], gravity=[0, 0, -9.81]),
     ["--robot", "planar2", "--q", "0.1,0.2", "--gravity", "0,0,-9.81"]),
    (lambda: impnav.inspect("elbow3", [0.1, 0.2, 0.3], tool="x"),
     ["--robot", "elbow3", "--q", "0.1,0.2,0.3", "--tool", "x"]),
    (lambda: impnav.inspect("panda", [0.0] * 7, tool="no_such_link"),
     ["--robot", "panda", "--q", ",".join(["0"] * 7), "--tool", "no_such_link"]),
    (lambda: impnav.inspect("elbow3", [0.1, 0.2, 0.3], [1e200, 1e200, 1e200]),
     ["--robot", "elbow3", "--q", "0.1,0.2,0.3", "--qd", "1e200,1e200,1e200"]),
]


@pytest.mark.parametrize("call,args", BAD, ids=["count", "robot", "gravity", "tool", "link", "overflow"])
def test_bad_input_raises_the_cli_message(call, args):
    expected = cli_error("inspect", *args)
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == expected
