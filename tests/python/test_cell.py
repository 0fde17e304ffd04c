"""A robot cell from values (Obstacles.cell): the same transfers and tours as the same cell read from
a job file, and the job file's refusals in the job file's words."""
import os
import re

import numpy as np
import pytest

import robotour
from conftest import SOURCE, cli_error_line, cli_json

CELL = os.path.join(SOURCE, "jobs", "cell_ur5")
JOB = os.path.join(CELL, "cell_ur5.yaml")


def ur5_cell(robot):
    """jobs/cell_ur5's obstacles: and collision: sections, as values."""
    return robotour.Obstacles.cell(
        robot,
        solids=[robotour.Mesh(os.path.join(CELL, "panel.stl"), xyz=[0.45, 0.0, -0.1], rpy=[0, 0, 0], scale=1.0),
                robotour.Box([0.04, 0.7, 0.03], xyz=np.array([0.45, 0.0, -0.085]))],
        collision={"self": True, "clearance_m": 0.005})


def test_a_cell_transfer_equals_the_job_files_bit_for_bit():
    robot = robotour.Robot.from_job(JOB)
    cell = ur5_cell(robot)
    assert cell.checks_collision
    j = cli_json("transfer", JOB, "--from", "1", "--to", "2", "--json")
    t = robotour.transfer(robot, np.array(j["qa"]), np.array(j["qb"]), obstacles=cell)
    assert (t.time, list(t.slopes), t.status) == (j["time"], j["slopes"], j["status"])
    assert t.straight_time == j["straight_time"] and t.alpha == j["alpha"]


def test_a_cell_tour_equals_the_job_files_bit_for_bit():
    robot = robotour.Robot.from_job(JOB)
    holes = np.loadtxt(os.path.join(CELL, "holes.csv"), delimiter=",", skiprows=2)[:2]
    settings = dict(normals=holes[:, 3:], standoff_m=0.01, ik=["all"], tool_rotation=[0.0], matrix="dense", seed=1,
                    threads=2)
    ours = robotour.plan_tour(robot, holes[:, :3], obstacles=ur5_cell(robot), **settings)
    theirs = robotour.plan_tour(robot, holes[:, :3], obstacles=robotour.Obstacles.from_job(JOB), **settings)
    assert ours.min_time.time == theirs.min_time.time
    assert ours.min_time.configurations == theirs.min_time.configurations
    a, b = ours.time_matrix(), theirs.time_matrix()
    assert np.array_equal(np.isnan(a), np.isnan(b)) and np.array_equal(a[~np.isnan(a)], b[~np.isnan(b)])


def job_words(tmp_path, sections, key):
    """What `robotour validate` says about the job cell_ur5 with these sections, at `key`."""
    job = tmp_path / "cell.yaml"
    job.write_text(f"name: cell\nrobot: {{model: {CELL}/../robots/ur5.urdf, "
                   "joints: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3], "
                   "tool: {length_m: 0.1, radius_m: 0.02}}\n"
                   "task: {points: [[0.4, 0.1, 0.2], [0.4, -0.1, 0.2]]}\n" + sections)
    code, line = cli_error_line("validate", job)
    assert code == 2
    return re.split(rf"{re.escape(key)}(?: \(line \d+\))?: ", line, maxsplit=1)[1]


BAD = [
    (lambda: [robotour.Sphere(-1.0)], None, "solids[0].radius",
     "obstacles:\n  - sphere: {radius: -1}\n", "obstacles[0].sphere.radius"),
    (lambda: [robotour.Cylinder(0.1, 0)], None, "solids[0].length",
     "obstacles:\n  - cylinder: {radius: 0.1, length: 0}\n", "obstacles[0].cylinder.length"),
    (lambda: [robotour.Box([0.1, 0, 0.1])], None, "solids[0].size[1]",
     "obstacles:\n  - box: {size: [0.1, 0, 0.1]}\n", "obstacles[0].box.size[1]"),
    (lambda: [robotour.Mesh(os.path.join(CELL, "panel.stl"), scale=-2)], None, "solids[0].scale",
     f"obstacles:\n  - mesh: {{file: {CELL}/panel.stl, scale: -2}}\n", "obstacles[0].mesh.scale"),
    (lambda: [], {"clearance_m": 2}, "collision.clearance_m", "collision: {clearance_m: 2}\n", "collision.clearance_m"),
    (lambda: [], {"detour_samples": 5000}, "collision.detour_samples", "collision: {detour_samples: 5000}\n",
     "collision.detour_samples"),
    (lambda: [], {"allow": [("link3", "link3")]}, "collision.allow[0]", "collision: {allow: [[link3, link3]]}\n",
     "collision.allow[0]"),
]


@pytest.mark.parametrize("solids, collision, argument, sections, key", BAD, ids=[c[2] for c in BAD])
def test_a_cell_refuses_what_a_job_file_refuses_in_its_words(tmp_path, solids, collision, argument, sections, key):
    robot = robotour.Robot.from_job(JOB)
    with pytest.raises(robotour.Error) as e:
        robotour.Obstacles.cell(robot, solids=solids(), collision=collision)
    assert e.value.code == 2
    assert str(e.value).startswith(f"robotour: error: argument: {argument}: "), str(e.value)
    assert str(e.value).split(f"argument: {argument}: ", 1)[1] == job_words(tmp_path, sections, key)


def test_a_missing_stl_file_is_refused_in_the_job_files_words(tmp_path):
    missing = str(tmp_path / "missing.stl")
    with pytest.raises(robotour.Error) as e:
        robotour.Obstacles.cell(robotour.Robot.from_job(JOB), solids=[robotour.Mesh(missing)])
    assert e.value.code == 2
    assert str(e.value) == f"robotour: error: argument: solids[0].file: STL file not found: {missing}"
    assert job_words(tmp_path, f"obstacles:\n  - mesh: {{file: {missing}}}\n", "obstacles[0].mesh.file") == (
        f"STL file not found: {missing}")


def test_a_cell_needs_a_robot_with_collision_geometry():
    with pytest.raises(robotour.Error) as e:
        robotour.Obstacles.cell(robotour.Robot("elbow3"), solids=[robotour.Sphere(0.1, xyz=[1, 0, 0])])
    assert e.value.code == 2 and "has no collision geometry" in str(e.value)


def test_a_cell_takes_its_own_robot_only():
    cell = ur5_cell(robotour.Robot.from_job(JOB))
    with pytest.raises(robotour.Error) as e:
        robotour.transfer(robotour.Robot("puma560_6dof"), np.zeros(6), np.ones(6) * 0.1, obstacles=cell)
    assert e.value.code == 2 and "obstacles" in str(e.value)


def test_a_tool_radius_is_checked_as_robot_tool_radius_m(tmp_path):
    urdf = os.path.join(SOURCE, "jobs", "robots", "ur5.urdf")
    with pytest.raises(robotour.Error) as e:
        robotour.Robot.from_urdf(urdf, tool=0.1, tool_radius=-0.02)
    assert str(e.value).endswith("argument: tool_radius: expected a number > 0, found -0.02")
    with pytest.raises(robotour.Error) as e:
        robotour.Robot.from_urdf(urdf, tool_radius=0.02)
    assert "the tool's collision cylinder runs from the flange to the tool tip" in str(e.value)
