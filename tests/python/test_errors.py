"""Bad input: robotour.Error with the command line's message and exit code."""
import math
import re

import numpy as np
import pytest

import robotour
from conftest import SOURCE, cli, cli_error_line


def expect_cli_error(call, *cli_args):
    code, line = cli_error_line(*cli_args)
    with pytest.raises(robotour.Error) as e:
        call()
    assert (e.value.code, str(e.value)) == (code, line)
    return e.value


def test_unknown_preset():
    err = expect_cli_error(lambda: robotour.Robot("nope"), "transfer", "--robot", "nope", "--qa", "0,0,0", "--qb", "1,1,1")
    assert err.code == 2 and "elbow3" in str(err)


def test_bad_job_file(tmp_path, source):
    job = tmp_path / "bad.yaml"
    job.write_text("name: bad\nrobot: {model: elbow3}\ntask: {points: [[1.0, 0.0]]}\n")
    expect_cli_error(lambda: robotour.run(str(job)), "run", str(job))
    expect_cli_error(lambda: robotour.Robot.from_job(str(tmp_path / "missing.yaml")), "validate",
                     str(tmp_path / "missing.yaml"))


def test_missing_urdf(tmp_path):
    path = str(tmp_path / "none.urdf")
    with pytest.raises(robotour.Error) as e:
        robotour.Robot.from_urdf(path)
    assert e.value.code == 2 and path in str(e.value)


def test_wrong_configuration_size_names_the_argument():
    with pytest.raises(robotour.Error) as e:
        robotour.transfer(robotour.Robot("elbow3"), np.zeros(2), np.ones(3))
    assert e.value.code == 2
    assert str(e.value) == "robotour: error: argument: qa: expected 3 joint angles (robot 'elbow3' has 3 joints), got 2"
    with pytest.raises(robotour.Error) as e:
        robotour.solve_matrix(robotour.Robot("elbow3"), np.zeros((3, 4)))
    assert e.value.code == 2 and "configurations" in str(e.value)


def test_bad_settings():
    robot = robotour.Robot("elbow3")
    for kwargs, word in (({"grid": 1}, "grid"), ({"optimizer": "newton"}, "optimizer"), ({"gird": 40}, "gird")):
        with pytest.raises(robotour.Error) as e:
            robotour.transfer(robot, np.zeros(3), np.ones(3), **kwargs)
        assert e.value.code == 2 and word in str(e.value), kwargs
    code, line = cli_error_line("transfer", "--robot", "elbow3", "--qa", "0,0,0", "--qb", "1,1,1", "--grid", "1")
    with pytest.raises(robotour.Error) as e:
        robotour.transfer(robot, np.zeros(3), np.ones(3), grid=1)
    assert e.value.code == code and line.endswith("--grid: expected an integer >= 2, found 1") and str(e.value).endswith(
        "grid: expected an integer >= 2, found 1")


def test_one_rule_for_transfer_settings(tmp_path):
    # transfer, solve_matrix and plan_tour refuse a transfer setting as the job file's transfer:
    # section does: by its field table's bounds, in the job file's words.
    robot = robotour.Robot("elbow3")
    job = tmp_path / "bad.yaml"
    points = [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15]]
    for kwargs, key in ((dict(grid=10001), "grid"), (dict(starts=0), "starts"), (dict(check_factor=1001), "check_factor"),
                        (dict(tolerance=0), "tolerance")):
        (name, value), = kwargs.items()
        job.write_text(f"name: bad\nrobot: {{model: elbow3}}\ntask: {{points: {points}}}\ntransfer: {{{name}: {value}}}\n")
        code, line = cli_error_line("validate", str(job))
        words = re.split(rf"transfer\.{name} \(line \d+\): ", line)[1]
        calls = (lambda: robotour.transfer(robot, np.zeros(3), np.ones(3), **kwargs),
                 lambda: robotour.solve_matrix(robot, np.zeros((2, 3)), **kwargs),
                 lambda: robotour.plan_tour(robot, points, **kwargs))
        for call in calls:
            with pytest.raises(robotour.Error) as e:
                call()
            assert e.value.code == code == 2 and str(e.value) == f"robotour: error: argument: {key}: {words}", kwargs


# A bad obstacle plane as values, the field its error names; the same plane in a job file's
# obstacles: list (None: a job file cannot write the value, YAML's .nan is no number there).
BAD_PLANES = [
    (([0, 0, 0], [0, 0, 0]), "normal", "{point: [0, 0, 0], normal: [0, 0, 0]}"),
    (([1, 0, 0], [1, 0, 0], -0.1), "clearance", "{point: [1, 0, 0], normal: [1, 0, 0], clearance: -0.1}"),
    (([1, 0, 0], [1, 0, 0], -2), "clearance", "{point: [1, 0, 0], normal: [1, 0, 0], clearance: -2}"),
    (([1, 0, 0], [1, 0, 0], math.inf), "clearance", None),
    (([1, math.nan, 0], [1, 0, 0]), "point[1]", None),
    (([1, 0, 0], [1, 0, -math.inf]), "normal[2]", None),
]


@pytest.mark.parametrize("plane, field, job_plane", BAD_PLANES, ids=[c[1] + "=" + str(c[0]) for c in BAD_PLANES])
def test_a_bad_plane_is_refused_in_the_job_files_words(tmp_path, plane, field, job_plane):
    # Obstacles(planes) names obstacles[k], Obstacles.cell planes[k]; both by the job file's rule.
    with pytest.raises(robotour.Error) as e:
        robotour.transfer(robotour.Robot("elbow3"), np.zeros(3), np.ones(3), obstacles=[plane])
    assert e.value.code == 2 and f"argument: obstacles[0].{field}: " in str(e.value), str(e.value)
    ours = str(e.value).split(f"argument: obstacles[0].{field}: ", 1)[1]
    robot = robotour.Robot.from_urdf(f"{SOURCE}/jobs/robots/ur5.urdf")
    with pytest.raises(robotour.Error) as e:
        robotour.Obstacles.cell(robot, planes=[([1, 0, 0], [1, 0, 0]), plane])
    assert (e.value.code, str(e.value)) == (2, f"robotour: error: argument: planes[1].{field}: {ours}")
    if job_plane is None:
        assert ours.startswith("expected a finite number, found "), ours
        return
    job = tmp_path / "bad.yaml"
    job.write_text("name: bad\nrobot: {model: elbow3}\ntask: {points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15]]}\n"
                   f"obstacles:\n  - plane: {job_plane}\n")
    code, line = cli_error_line("validate", str(job))
    assert code == 2
    assert re.split(rf"obstacles\[0\]\.plane\.{re.escape(field)} \(line \d+\): ", line)[1] == ours, line


def test_an_infeasible_transfer_cannot_be_sampled(tmp_path):
    # Torque bounds of 1 N·m: gravity alone breaks them on every path, as the CLI says (exit 3).
    job = tmp_path / "weak.yaml"
    job.write_text("name: weak\nrobot: {model: elbow3, torque_limits: [1, 1, 1]}\n"
                   "task: {points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15]], ik: front_up}\n")
    assert cli("transfer", str(job), "--from", 1, "--to", 2, "--json", check=False).returncode == 3
    elbow = robotour.Robot("elbow3")
    qa, qb = (dict(elbow.ik(p))["front_up"] for p in ([1.0, -0.55, 0.20], [1.0, -0.05, 0.15]))
    t = robotour.transfer(robotour.Robot.from_job(str(job)), qa, qb)
    assert not t.feasible and t.status == "infeasible" and t.time == np.inf
    with pytest.raises(robotour.Error) as e:
        t.sample(100.0)
    assert e.value.code == 3 and "infeasible" in str(e.value)


def test_bad_rate():
    t = robotour.transfer(robotour.Robot("elbow3"), np.array([0.3, 0.6, -1.0]), np.array([-0.5, 1.1, -0.4]),
                          straight_only=True)
    with pytest.raises(robotour.Error) as e:
        t.sample(0.0)
    assert e.value.code == 2 and "rate" in str(e.value)


def test_a_jobs_cell_takes_the_jobs_robot(source):
    job = f"{source}/jobs/cell_ur5/cell_ur5.yaml"
    cell = robotour.Obstacles.from_job(job)
    assert cell.checks_collision
    with pytest.raises(robotour.Error) as e:
        robotour.transfer(robotour.Robot("puma560_6dof"), np.zeros(6), np.ones(6), obstacles=cell)
    assert e.value.code == 2 and "Robot::from_job" in str(e.value)
    # The job's own robot is accepted (qa = qb: the degenerate transfer, time 0).
    q = np.array([0.1, -1.2, 1.4, -1.8, -1.57, 0.3])
    t = robotour.transfer(robotour.Robot.from_job(job), q, q, obstacles=cell)
    assert (t.status, t.time) == ("degenerate", 0.0)


# What only a whole job shows, said in the job file's words at its keys (the pipeline builds the
# job's plan by plan_tour's code, api/pipeline.cpp): robotour run and robotour.run alike.
WHOLE_JOB = [
    ("robot: {model: elbow3}\ntask: {points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15]]}\n"
     "obstacles:\n  - plane: {point: [0.9, 0, 0], normal: [1, 0, 0]}\n",
     "task.points: 2 task points lie beyond an obstacle plane by more than task.plane_tolerance"),
    ("robot: {model: puma560_6dof}\ntask: {points: [[0.5, 0.1, 0.2], [0.5, -0.1, 0.2]]}\n",
     "task.normal: P1 (0.500000, 0.100000, 0.200000) has no surface normal for the tool axis of a six-axis arm: "
     "give the points CSV nx,ny,nz columns, set task.normal, or put the point on an obstacle plane"),
    ("robot: {model: elbow3}\ntask: {points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15]], standoff_m: 0.01}\n",
     "task.normal: P1 (1.000000, -0.550000, 0.200000) has no surface normal"),
    ("robot: {model: ROBOTS/ur5.urdf, joints: [shoulder_pan, shoulder_lift, elbow, wrist_1]}\n"
     "task: {points: [[0.4, 0.1, 0.2], [0.4, -0.1, 0.2]]}\n",
     "robot.model: robot 'ur5' has 4 moving joints; jobs plan for arms of 3 joints (the tool point) or of 6 or more "
     "(the tool pose: point and approach axis)"),
]


@pytest.mark.parametrize("body, words", WHOLE_JOB, ids=["beyond", "six_axis_normal", "standoff_normal", "four_joints"])
def test_what_only_a_whole_job_shows_names_its_keys(tmp_path, source, body, words):
    job = tmp_path / "whole.yaml"
    job.write_text("name: whole\n" + body.replace("ROBOTS", f"{source}/jobs/robots"))
    run = cli("run", job, "--out", tmp_path / "out", check=False)
    with pytest.raises(robotour.Error) as e:
        robotour.run(str(job), out=str(tmp_path / "out"))
    assert (e.value.code, str(e.value)) == (run.returncode, run.stderr.strip())  # the whole message, every line
    assert e.value.code == 2 and str(e.value).startswith(f"robotour: error: {job}: {words}"), str(e.value)
