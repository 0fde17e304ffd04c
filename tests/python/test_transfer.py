"""transfer(): bit for bit the CLI's `robotour transfer --json`, and against a hand-timed path."""
import math

import numpy as np
import pytest

import robotour
from conftest import cli_error_line, cli_json, joined

QA = np.array([0.3, 0.6, -1.0])
QB = np.array([-0.5, 1.1, -0.4])


def test_default_settings_match_the_cli_bit_for_bit():
    t = robotour.transfer(robotour.Robot("elbow3"), QA, QB)
    j = cli_json("transfer", "--robot", "elbow3", "--qa", joined(QA), "--qb", joined(QB), "--json")
    assert t.time == j["time"]
    assert t.straight_time == j["straight_time"]
    assert list(t.slopes) == j["slopes"]
    assert t.status == j["status"]
    for field in ("alpha", "max_torque_ratio", "max_velocity_ratio", "path_length", "angular_travel",
                  "iterations", "evaluations"):
        assert getattr(t, field) == j[field], field
    assert t.grid == j["grid"] and t.check_factor == j["check_factor"]


def test_settings_are_the_clis_options():
    robot = robotour.Robot("puma560")
    t = robotour.transfer(robot, QA, QB, grid=30, optimizer="slsqp")
    j = cli_json("transfer", "--robot", "puma560", "--qa", joined(QA), "--qb", joined(QB), "--grid", 30,
                 "--optimizer", "slsqp", "--json")
    assert (t.time, list(t.slopes), t.grid) == (j["time"], j["slopes"], 30)


def straight_line_time(robot, qa, qb, steps=20000):
    """The minimum time along the straight joint line by phase-plane integration (Bobrow's
    method): the fastest forward pass from rest meets the slowest backward pass to rest, under
    |tau| <= tau_b and |qd| <= qd_b, on a fine grid in s with x = sdot^2. Independent of TOPP-RA."""
    dq = qb - qa
    zero = np.zeros_like(qa)
    tau_b, v_b = robot.torque_limits, robot.velocity_limits
    s = np.linspace(0.0, 1.0, steps + 1)
    coeff = []  # tau = a(s) sddot + b(s) x + c(s)
    for si in s:
        q = qa + si * dq
        c = robot.inverse_dynamics(q, zero, zero)
        coeff.append((robot.inverse_dynamics(q, zero, dq) - c, robot.inverse_dynamics(q, dq, zero) - c, c))
    x_cap = np.min((v_b / np.maximum(np.abs(dq), 1e-300)) ** 2)

    def sddot_range(k, x):
        a, b, c = coeff[k]
        lo, hi = -math.inf, math.inf
        for j in range(len(a)):
            if abs(a[j]) < 1e-12:
                continue
            u, v = (tau_b[j] - b[j] * x - c[j]) / a[j], (-tau_b[j] - b[j] * x - c[j]) / a[j]
            lo, hi = max(lo, min(u, v)), min(hi, max(u, v))
        return lo, hi

    h = s[1] - s[0]
    forward = np.zeros(steps + 1)
    for k in range(steps):
        lo, hi = sddot_range(k, forward[k])
        forward[k + 1] = min(max(forward[k] + 2 * h * hi, 0.0), x_cap) if lo <= hi else 0.0
    backward = np.zeros(steps + 1)
    for k in range(steps, 0, -1):
        lo, hi = sddot_range(k, backward[k])
        backward[k - 1] = min(max(backward[k] - 2 * h * lo, 0.0), x_cap) if lo <= hi else 0.0
    x = np.minimum(forward, backward)
    sdot = np.sqrt(x)
    return float(np.sum(2 * h / (sdot[1:] + sdot[:-1])))  # constant sddot per step


def test_straight_line_against_a_hand_timed_path():
    robot = robotour.Robot("elbow3")
    t = robotour.transfer(robot, QA, QB, straight_only=True)
    assert t.status == "straight"
    j = cli_json("transfer", "--robot", "elbow3", "--qa", joined(QA), "--qb", joined(QB), "--straight-only", "--json")
    assert t.time == j["time"]
    reference = straight_line_time(robot, QA, QB)
    # TOPP-RA on 50 intervals, verified on 500 and stretched by alpha, against the continuous
    # optimum on 20,000 steps: equal up to the coarse grid's discretisation.
    assert abs(t.time - reference) / reference < 0.01, (t.time, reference)


def test_sample_is_the_verified_trajectory():
    robot = robotour.Robot("elbow3")
    t = robotour.transfer(robot, QA, QB)
    s = t.sample(1000.0)
    assert s.t[0] == 0.0 and s.t[-1] == t.time
    assert np.all(np.diff(s.t) > 0)
    assert np.array_equal(s.q[0], QA) and np.array_equal(s.q[-1], QB)
    assert np.allclose(s.qd[0], 0.0) and np.allclose(s.qd[-1], 0.0)
    assert s.q.shape == s.qd.shape == s.qdd.shape == s.tau.shape == (len(s.t), 3)
    # The torques are the robot's inverse dynamics of the sampled motion, within its bounds.
    for k in range(0, len(s.t), 37):
        assert np.allclose(s.tau[k], robot.inverse_dynamics(s.q[k], s.qd[k], s.qdd[k]), rtol=1e-12, atol=1e-9)
    assert np.max(np.abs(s.tau) / robot.torque_limits) <= 1 + 1e-9
    assert np.max(np.abs(s.qd) / robot.velocity_limits) <= 1 + 1e-9
    assert np.allclose(s.tip[-1], robot.fk(QB))


SETTINGS = ("grid", "optimize_path", "starts", "check_factor", "tolerance", "max_iterations", "optimizer",
            "start_tolerance", "same_basin_distance")


def test_a_jobs_robot_and_obstacles_match_the_job_form(source):
    # paper8: elbow3 with the work plane x = 1 m as an obstacle; the CLI's job form prints the
    # pair and every setting it used.
    job = f"{source}/jobs/paper8.yaml"
    j = cli_json("transfer", job, "--from", 1, "--to", 5, "--json")
    settings = {k: j[k] for k in SETTINGS}
    t = robotour.transfer(robotour.Robot.from_job(job), np.array(j["qa"]), np.array(j["qb"]),
                          obstacles=robotour.Obstacles.from_job(job), **settings)
    assert (t.time, list(t.slopes)) == (j["time"], j["slopes"])
    # The same plane given as a Plane, or as (point, normal, clearance).
    for plane in (robotour.Plane([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]), ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0)):
        u = robotour.transfer(robotour.Robot("elbow3"), np.array(j["qa"]), np.array(j["qb"]), obstacles=[plane])
        assert (u.time, list(u.slopes)) == (j["time"], j["slopes"])


# The refined object's fields, as `robotour transfer --json` prints them under "refined".
REFINED_FIELDS = ("time", "straight_time", "status", "alpha", "max_torque_ratio", "max_velocity_ratio",
                  "path_length", "angular_travel", "iterations", "evaluations", "grid", "interior_knots")


@pytest.mark.parametrize("knots", [0, 1, 2])
def test_refinement_matches_the_cli_bit_for_bit(knots):
    # refine_grid= re-times the transfer as tour refinement does; refine_knots= also tries the
    # richer path family (transfer.refine_knots): `robotour transfer --refine-grid --refine-knots`.
    refine_grid = 210  # a multiple of 2 and 3: every knot count divides it into whole stretches
    t = robotour.transfer(robotour.Robot("elbow3"), QA, QB, refine_grid=refine_grid, refine_knots=knots)
    j = cli_json("transfer", "--robot", "elbow3", "--qa", joined(QA), "--qb", joined(QB), "--refine-grid", refine_grid,
                 "--refine-knots", knots, "--json")
    r, theirs = t.refined, j["refined"]
    assert t.time == j["time"] and list(t.slopes) == j["slopes"] and t.interior_knots == 0
    for field in REFINED_FIELDS:
        assert getattr(r, field) == theirs[field], field
    assert list(r.slopes) == theirs["slopes"] and r.kept == theirs["refined"]
    assert r.time <= t.time
    if knots > 0:  # the pair's richer path verifies faster: the B-spline's (2 + k)·dof parameters
        assert (r.interior_knots, len(r.slopes)) == (knots, (2 + knots) * 3)
    # The refined trajectory runs to the refined time.
    assert r.sample(500.0).t[-1] == r.time
    assert robotour.transfer(robotour.Robot("elbow3"), QA, QB).refined is None


@pytest.mark.parametrize("grid, knots", [(0, 1), (200, 2), (200, 4)])
def test_refine_knots_are_refused_by_the_clis_rule(grid, knots):
    # The CLI names its options (--refine-grid), transfer its keywords; the words are one rule's.
    with pytest.raises(robotour.Error) as e:
        robotour.transfer(robotour.Robot("elbow3"), QA, QB, refine_grid=grid, refine_knots=knots)
    assert e.value.code == 2 and str(e.value).startswith("robotour: error: argument: refine_knots: "), str(e.value)
    ours = str(e.value).split("argument: refine_knots: ", 1)[1]
    code, line = cli_error_line("transfer", "--robot", "elbow3", "--qa", joined(QA), "--qb", joined(QB),
                                "--refine-grid", grid, "--refine-knots", knots)
    assert code == 2
    assert line.split("--refine-knots: ", 1)[1].replace("--refine-grid", "refine_grid") == ours
