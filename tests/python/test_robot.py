"""Robot: presets and URDF chains; fk, ik, dynamics and bounds as numpy arrays."""
import numpy as np
import pytest

import robotour
from conftest import cli_json, joined

UR5_JOINTS = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]


def test_presets_and_bounds():
    assert {"elbow3", "puma560", "puma560_6dof"} <= set(robotour.Robot.presets())
    r = robotour.Robot("elbow3")
    assert (r.name, r.dof) == ("elbow3", 3)
    assert isinstance(r.torque_limits, np.ndarray) and list(r.torque_limits) == [140, 140, 50]
    assert np.all(r.lower < r.upper)


def test_tool_point_ik_round_trips_through_fk():
    r = robotour.Robot("elbow3")
    tip = np.array([1.0, -0.05, 0.15])  # paper8's second hole
    solutions = r.ik(tip)
    assert {b for b, _ in solutions} >= {"front_up"}
    for _, q in solutions:
        assert np.allclose(r.fk(q), tip, atol=1e-9)


def test_pose_ik_matches_the_cli():
    r = robotour.Robot("puma560_6dof")
    q = np.array([0.2, -0.4, 0.3, 0.5, -0.6, 0.7])
    j = cli_json("ik", "--robot", "puma560_6dof", "--q", joined(q), "--json")
    # fk and the flange rotation: the pose the CLI computed from --q.
    assert list(r.fk(q)) == j["tip"]
    assert r.flange_rotation(q).tolist() == j["flange_rotation"]
    solutions = r.ik(r.fk(q), r.flange_rotation(q))
    assert [b for b, _ in solutions] == [s["branch"] for s in j["solutions"]]
    for (_, mine), theirs in zip(solutions, j["solutions"]):
        assert list(mine) == theirs["q"]


def test_inverse_dynamics_is_mass_matrix_plus_bias():
    r = robotour.Robot("puma560")
    q, qd, qdd = np.array([0.1, 0.7, -0.9]), np.array([0.5, -0.3, 0.8]), np.array([1.0, 2.0, -1.5])
    bias = r.inverse_dynamics(q, qd, np.zeros(3))
    assert np.allclose(r.inverse_dynamics(q, qd, qdd), r.mass_matrix(q) @ qdd + bias, rtol=1e-12, atol=1e-12)
    assert np.array_equal(r.inverse_dynamics(q, np.zeros(3), np.zeros(3)), r.gravity_torques(q))
    m = r.mass_matrix(q)
    assert np.allclose(m, m.T) and np.all(np.linalg.eigvalsh(m) > 0)


def test_ur5_from_urdf_with_a_tool(source):
    path = f"{source}/jobs/robots/ur5.urdf"
    bare = robotour.Robot.from_urdf(path, joints=UR5_JOINTS)
    tool = robotour.Robot.from_urdf(path, joints=UR5_JOINTS, tool=0.1)
    assert bare.dof == 6 and bare.joint_names == UR5_JOINTS
    q = np.array([0.1, -1.2, 1.4, -1.8, -1.57, 0.3])
    # The tool tip lies 0.1 m along the flange z axis.
    assert np.allclose(tool.fk(q), bare.fk(q) + 0.1 * bare.flange_rotation(q)[:, 2], atol=1e-12)
    three = robotour.Robot.from_urdf(path)
    assert three.dof == 3
