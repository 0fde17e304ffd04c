"""plan_tour(): the tours of a job's robot, points and obstacles are `robotour run`'s bit for bit."""
import json
import re
import textwrap

import numpy as np
import pytest

import robotour
from conftest import SOURCE, cli, cli_error_line, interrupted_run

JOB = f"{SOURCE}/jobs/paper8.yaml"


@pytest.fixture(scope="module")
def plan():
    """jobs/paper8.yaml as values: its robot, points, obstacle plane and the keys it sets."""
    points = np.loadtxt(f"{SOURCE}/jobs/points/paper8.csv", delimiter=",", skiprows=1)
    return robotour.plan_tour(robotour.Robot.from_job(JOB), points, obstacles=robotour.Obstacles.from_job(JOB),
                              ik="front_up", grid=50, optimize_path=True, starts=4, seed=1, threads=2)


def csv_rows(s):
    """A sampled tour as trajectory.csv writes it (engine/output/outputs.cpp: %.9f for t, %.12g for the rest)."""
    return [f"{t:.9f},{seg}," + ",".join("%.12g" % v for v in np.concatenate([q, qd, qdd, tau, tip]))
            for t, seg, q, qd, qdd, tau, tip in zip(s.t, s.segment, s.q, s.qd, s.qdd, s.tau, s.tip)]


def test_plan_tour_matches_robotour_run(tmp_path, plan):
    cli("run", JOB, "--threads", 2, "--out", tmp_path, "--cache", "none")
    with open(tmp_path / "summary.json") as f:
        methods = json.load(f)["methods"]
    for tour in (plan.min_time, plan.min_distance, plan.min_angle):
        theirs = methods[tour.method]
        assert tour.order == theirs["order"]
        assert tour.configurations == theirs["configs"]
        assert tour.transfer_times == theirs["transfer_times"]  # floats compared exactly
        assert tour.time == theirs["total_time"]
        assert tour.path_length == theirs["path_length"]
        assert tour.angular_travel == theirs["angular_travel"]
    # The sampled min_time tour is trajectory.csv, row for row.
    with open(tmp_path / "trajectory.csv") as f:
        assert csv_rows(plan.sample("min_time", 500.0)) == f.read().splitlines()[1:]


def test_tours_visit_every_point_once_on_the_plans_transfers(plan):
    times = plan.time_matrix()
    for tour in (plan.min_time, plan.min_distance, plan.min_angle):
        assert sorted(tour.order) == list(range(len(plan.points)))
        assert [plan.point_of[c] for c in tour.configurations] == tour.order
        legs = list(zip(tour.configurations, tour.configurations[1:] + tour.configurations[:1]))
        assert [times[a, b] for a, b in legs] == tour.transfer_times
        assert plan.min_time.time <= tour.time
    a, b = legs[0]
    assert plan.transfer(a, b).time == times[a, b]
    assert plan.tour("min_angle").order == plan.min_angle.order


def test_given_configurations_plan_the_same_min_time_tour(plan):
    again = robotour.plan_tour(robotour.Robot.from_job(JOB), configurations=plan.configurations,
                               clusters=plan.point_of, obstacles=robotour.Obstacles.from_job(JOB), grid=50,
                               optimize_path=True, starts=4, seed=1, threads=2)
    assert again.min_time.order == plan.min_time.order
    assert again.min_time.transfer_times == plan.min_time.transfer_times


@pytest.mark.parametrize("normals", ["points", "plane"])
def test_six_axis_tours_match_robotour_run(tmp_path, normals):
    """Three holes of jobs/puma560_6dof.yaml (tool poses: point and surface normal), dense, three
    tool rotations: the same job through plan_tour and through `robotour run`. The normals come
    with the points (rows x, y, z, nx, ny, nz, as the job's CSV), or from the work plane the holes
    lie on, with a standoff (a CSV of x, y, z and task.standoff_m)."""
    rows = np.loadtxt(f"{SOURCE}/jobs/points/puma560_6dof.csv", delimiter=",", skiprows=1)[:3]
    columns = rows if normals == "points" else rows[:, :3]
    np.savetxt(tmp_path / "holes.csv", columns, delimiter=",", header="x,y,z,nx,ny,nz" if normals == "points" else "x,y,z",
               comments="", fmt="%.17g")
    with open(f"{SOURCE}/jobs/puma560_6dof.yaml") as f:
        text = f.read()
    edits = [("points/puma560_6dof.csv", str(tmp_path / "holes.csv")), ("step_deg: 60", "step_deg: 120"),
             ("matrix: sparse", "matrix: dense"), ("  candidates: 8\n", ""),
             ("  trajectory_rate: 500\n", "  trajectory_rate: 500\n  export: [urscript]\n")]
    keywords = {"tool_rotation": [0.0, 120.0, 240.0]}
    if normals == "plane":  # and the rotations as the job's step, not as its angles
        edits.append(("  ik: front_up\n", "  ik: front_up\n  standoff_m: 0.01\n"))
        keywords = {"standoff_m": 0.01, "tool_rotation": {"step_deg": 120}}
    for old, new in edits:
        assert old in text
        text = text.replace(old, new)
    job = tmp_path / "job.yaml"
    job.write_text(text)
    plan = robotour.plan_tour(robotour.Robot.from_job(str(job)), columns,
                              obstacles=robotour.Obstacles.from_job(str(job)), ik="front_up", grid=50,
                              optimize_path=True, starts=9, tolerance=1e-6, start_tolerance=1e-3,
                              same_basin_distance=0.03, seed=1, threads=2, name="puma560_6dof", **keywords)
    cli("run", job, "--threads", 2, "--out", tmp_path / "out", "--cache", "none")
    # A six-joint arm's URScript export (a servoj program at 500 Hz), byte for byte the run's.
    with open(plan.export("urscript", tmp_path / "tour.script"), "rb") as a:
        with open(tmp_path / "out" / "export" / "min_time.script", "rb") as b:
            assert a.read() == b.read()
    with open(tmp_path / "out" / "summary.json") as f:
        summary = json.load(f)
    assert len(plan.configurations) == summary["configs"]
    for tour in (plan.min_time, plan.min_distance, plan.min_angle):
        theirs = summary["methods"][tour.method]
        assert (tour.order, tour.configurations) == (theirs["order"], theirs["configs"])
        assert tour.transfer_times == theirs["transfer_times"]
        assert tour.time == theirs["total_time"]
    assert [plan.branch[c] for c in plan.min_time.configurations] == summary["methods"]["min_time"]["branches"]
    if normals == "plane":  # 1 cm out of the plane, on its free side (the plane's normal points into it)
        plane = robotour.Obstacles.from_job(str(job)).planes[0]
        offsets = [float(np.dot(plane.normal, p - plane.point)) for p in plan.points]
        assert offsets == pytest.approx([-0.01] * 3, abs=1e-12)


# A subprocess: SIGINT arrives while plan_tour solves its matrix with the GIL released; the call
# ends with robotour.Interrupted (a KeyboardInterrupt, code 4) after caching the finished batches.
INTERRUPTED = textwrap.dedent("""
    import os, signal, sys, threading
    import numpy as np
    import robotour
    configs = np.random.default_rng(5).uniform([-1.5, 0.2, -2.0], [1.5, 1.4, -0.3], size=(int(sys.argv[2]), 3))
    threading.Timer(float(sys.argv[3]), lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    try:
        robotour.plan_tour(robotour.Robot("elbow3"), configurations=configs, threads=2, cache=sys.argv[1])
        print("completed")
    except robotour.Interrupted as e:
        assert isinstance(e, KeyboardInterrupt) and e.code == 4, e
        print("interrupted", str(e))
""")


def test_ctrl_c_stops_the_plan_and_keeps_the_cache(tmp_path):
    cache = str(tmp_path / "cache.h5")
    n = 60  # 3,540 pairs (1,770 solves, ~3 ms each): far longer than the time before the signal
    interrupted_run(INTERRUPTED, cache, n, 0.5)
    kept = robotour.Cache(cache).entries
    assert 0 < kept < n * (n - 1)
    # The rerun takes what the cache kept and plans the whole tour.
    configs = np.random.default_rng(5).uniform([-1.5, 0.2, -2.0], [1.5, 1.4, -0.3], size=(n, 3))
    plan = robotour.plan_tour(robotour.Robot("elbow3"), configurations=configs, threads=2, cache=cache)
    assert plan.from_cache > 0 and plan.solved > 0
    assert sorted(plan.min_time.order) == list(range(n))


def test_plan_tour_errors():
    two = [[1.0, 0.0, 0.5], [1.0, 0.2, 0.5]]
    with pytest.raises(robotour.Error) as e:
        robotour.plan_tour(robotour.Robot("elbow3"), two, matrix="tiled")
    assert e.value.code == 2 and "matrix" in str(e.value)
    with pytest.raises(robotour.Error) as e:
        robotour.plan_tour(robotour.Robot("elbow3"), two, colour="red")
    assert e.value.code == 2 and "colour" in str(e.value)
    with pytest.raises(robotour.Error) as e:
        robotour.plan_tour(robotour.Robot("elbow3"))
    assert e.value.code == 2


def test_plan_tour_refuses_tool_rotations_a_job_file_refuses():
    """The same check as the job file's tool_rotation.angles_deg: a whole turn apart is one rotation."""
    rows = np.loadtxt(f"{SOURCE}/jobs/points/puma560_6dof.csv", delimiter=",", skiprows=1)[:3]
    robot = robotour.Robot.from_job(f"{SOURCE}/jobs/puma560_6dof.yaml")
    for angles, words in [([0.0, 360.0], "listed twice"), ([0.0, 400.0], "[-360, 360]")]:
        with pytest.raises(robotour.Error) as e:
            robotour.plan_tour(robot, rows[:, :3], normals=rows[:, 3:], tool_rotation=angles)
        assert e.value.code == 2 and "tool_rotation_deg[1]" in str(e.value) and words in str(e.value), str(e.value)


THREE = [[1.0, 0.0, 0.5], [1.0, 0.2, 0.5], [1.0, -0.2, 0.4]]

# A bad value given to plan_tour, the argument its error names; the same value in a job file, the
# key that error names. P: THREE as the job's task.points.
SAME_RULE = [
    (dict(ik="sideways"), "ik", "task: {points: P, ik: sideways}", "task.ik"),
    (dict(ik=["front_up", "back_up", "front_up"]), "ik[2]", "task: {points: P, ik: [front_up, back_up, front_up]}",
     "task.ik[2]"),
    (dict(start=3), "start", "task: {points: P, start: 3}", "task.start"),
    (dict(plane_tolerance=0.01), "plane_tolerance", "task: {points: P, plane_tolerance: 0.01}", "task.plane_tolerance"),
    (dict(standoff_m=2.5), "standoff_m", "task: {points: P, standoff_m: 2.5}", "task.standoff_m"),
    (dict(standoff_m=-0.5), "standoff_m", "task: {points: P, standoff_m: -0.5}", "task.standoff_m"),
    (dict(normal=[0, 0, 0]), "normal", "task: {points: P, normal: [0, 0, 0]}", "task.normal"),
    (dict(tool_rotation=[0, 360]), "tool_rotation_deg[1]", "task: {points: P, tool_rotation: {angles_deg: [0, 360]}}",
     "task.tool_rotation.angles_deg[1]"),
    (dict(tool_rotation={"step_deg": 400}), "tool_rotation_step_deg",
     "task: {points: P, tool_rotation: {step_deg: 400}}", "task.tool_rotation.step_deg"),
    (dict(tool_rotation={"step_deg": 0.5}), "tool_rotation_step_deg",
     "task: {points: P, tool_rotation: {step_deg: 0.5}}", "task.tool_rotation.step_deg"),
    (dict(tool_rotation={"min_deg": -400}), "tool_rotation_min_deg",
     "task: {points: P, tool_rotation: {min_deg: -400}}", "task.tool_rotation.min_deg"),
    (dict(tool_rotation={"min_deg": 90, "max_deg": 10}), "tool_rotation_max_deg",
     "task: {points: P, tool_rotation: {min_deg: 90, max_deg: 10}}", "task.tool_rotation.max_deg"),
    (dict(refine_grid=20000), "refine_grid", "task: {points: P}\ntransfer: {refine_grid: 20000}", "transfer.refine_grid"),
    (dict(refine_grid=200, refine_knots=4), "refine_knots", "task: {points: P}\ntransfer: {refine_grid: 200, refine_knots: 4}",
     "transfer.refine_knots"),
    (dict(refine_knots=-1), "refine_knots", "task: {points: P}\ntransfer: {refine_knots: -1}", "transfer.refine_knots"),
    (dict(grid=10001), "grid", "task: {points: P}\ntransfer: {grid: 10001}", "transfer.grid"),
    (dict(start_tolerance=2.5), "start_tolerance", "task: {points: P}\ntransfer: {start_tolerance: 2.5}",
     "transfer.start_tolerance"),
    (dict(matrix="tiled"), "matrix", "task: {points: P}\nsequence: {matrix: tiled}", "sequence.matrix"),
    (dict(candidates=0), "candidates", "task: {points: P}\nsequence: {candidates: 0}", "sequence.candidates"),
    (dict(islands=0), "islands", "task: {points: P}\nsequence: {islands: 0}", "sequence.islands"),
    (dict(target_gap=5.0), "target_gap", "task: {points: P}\nsequence: {target_gap: 5}", "sequence.target_gap"),
    (dict(bound_rounds=-1), "bound_rounds", "task: {points: P}\nsequence: {bound_rounds: -1}", "sequence.bound_rounds"),
    (dict(migrants=50, population=40), "migrants", "task: {points: P}\nsequence: {migrants: 50, population: 40}",
     "sequence.migrants"),
]


def job_ga_keys():
    """The GA keys of a job file's sequence: section as `robotour validate` echoes them (it writes
    every key of the GA's field table), without matrix and candidates, which are not the GA's."""
    echo = cli("validate", JOB).stdout
    section = echo.split("\nsequence:\n", 1)[1]
    keys = []
    for line in section.splitlines():
        if not line.startswith("  "):
            break
        keys.append(line.split(":", 1)[0].strip())
    return [k for k in keys if k not in ("matrix", "candidates")]


def test_every_ga_key_of_a_job_file_is_a_plan_tour_keyword():
    # -1 is below every GA key's range (the seed's too): the error names the key only if the
    # keyword reached the key's rule, an unknown keyword is refused in other words.
    keys = job_ga_keys()
    assert "generations" in keys and "seed" in keys, keys
    for key in keys:
        with pytest.raises(robotour.Error) as e:
            robotour.plan_tour(robotour.Robot("elbow3"), THREE, **{key: -1})
        assert e.value.code == 2 and f"argument: {key}: expected " in str(e.value), (key, str(e.value))


@pytest.mark.parametrize("keywords, argument, job_keys, key", SAME_RULE, ids=[c[1] + "=" + str(list(c[0].values())[0])
                                                                             for c in SAME_RULE])
def test_plan_tour_refuses_what_a_job_file_refuses_in_its_words(tmp_path, keywords, argument, job_keys, key):
    with pytest.raises(robotour.Error) as e:
        robotour.plan_tour(robotour.Robot("elbow3"), THREE, **keywords)
    assert e.value.code == 2
    assert f"argument: {argument}: " in str(e.value), str(e.value)
    theirs = str(e.value).split(f"argument: {argument}: ", 1)[1]
    job = tmp_path / "job.yaml"
    job.write_text("name: t\nrobot: {model: elbow3}\n" + job_keys.replace("P", str(THREE)) + "\n")
    code, line = cli_error_line("validate", job)
    assert code == 2
    assert re.split(rf"{re.escape(key)} \(line \d+\): ", line)[1] == theirs, line


@pytest.mark.parametrize("refine_grid, knots", [(0, 1), (200, 2)])
def test_refine_knots_against_the_refine_grid_are_refused_in_the_job_files_words(tmp_path, refine_grid, knots):
    # The words name the refine grid's key: refine_grid here, transfer.refine_grid in a job file.
    with pytest.raises(robotour.Error) as e:
        robotour.plan_tour(robotour.Robot("elbow3"), THREE, refine_grid=refine_grid, refine_knots=knots)
    assert e.value.code == 2 and "argument: refine_knots: " in str(e.value), str(e.value)
    ours = str(e.value).split("argument: refine_knots: ", 1)[1]
    job = tmp_path / "job.yaml"
    job.write_text(f"name: t\nrobot: {{model: elbow3}}\ntask: {{points: {THREE}}}\n"
                   f"transfer: {{refine_grid: {refine_grid}, refine_knots: {knots}}}\n")
    code, line = cli_error_line("validate", job)
    assert code == 2
    theirs = re.split(r"transfer\.refine_knots \(line \d+\): ", line)[1]
    assert theirs.replace("transfer.refine_grid", "refine_grid") == ours and "transfer.refine_grid" in theirs


def test_refined_tours_with_the_richer_path_match_robotour_run(tmp_path):
    """transfer.refine_knots: the tours re-timed on the sharp grid with the richer path tried,
    plan_tour as `robotour run`, tour for tour and trajectory.csv row for row."""
    points = np.loadtxt(f"{SOURCE}/jobs/points/paper8.csv", delimiter=",", skiprows=1)
    with open(JOB) as f:
        text = f.read()
    job = tmp_path / "job.yaml"
    job.write_text(text.replace("points: points/paper8.csv", f"points: {SOURCE}/jobs/points/paper8.csv")
                   .replace("  starts: 4\n", "  starts: 4\n  refine_grid: 200\n  refine_knots: 1\n"))
    cli("run", job, "--threads", 2, "--out", tmp_path / "out", "--cache", "none")
    with open(tmp_path / "out" / "summary.json") as f:
        summary = json.load(f)
    plan = robotour.plan_tour(robotour.Robot.from_job(JOB), points, obstacles=robotour.Obstacles.from_job(JOB),
                              ik="front_up", grid=50, optimize_path=True, starts=4, seed=1, threads=2,
                              refine_grid=200, refine_knots=1)
    for tour in (plan.min_time, plan.min_distance, plan.min_angle):
        theirs = summary["methods"][tour.method]
        assert (tour.order, tour.transfer_times, tour.time) == (theirs["order"], theirs["transfer_times"],
                                                                theirs["total_time"])
    assert plan.min_time.time == summary["refinement"]["refined_tour_time"]
    with open(tmp_path / "out" / "trajectory.csv") as f:
        assert csv_rows(plan.sample("min_time", 500.0)) == f.read().splitlines()[1:]
    # The cubic alone on the same sharp grid is slower: the knots reached the refinement.
    cubic = robotour.plan_tour(robotour.Robot.from_job(JOB), points, obstacles=robotour.Obstacles.from_job(JOB),
                               ik="front_up", grid=50, optimize_path=True, starts=4, seed=1, threads=2, refine_grid=200)
    assert plan.min_time.time < cubic.min_time.time


def test_plan_tour_refuses_points_a_job_file_refuses():
    for points, words in [(THREE[:1], "expected at least 2 points, found 1"),
                          (THREE + THREE[:1], "points 0 and 3 (0-based) coincide; every task point must be distinct")]:
        with pytest.raises(robotour.Error) as e:
            robotour.plan_tour(robotour.Robot("elbow3"), points)
        assert e.value.code == 2 and f"argument: points: {words}" in str(e.value), str(e.value)
    with pytest.raises(robotour.Error) as e:  # a standoff needs a normal at every point
        robotour.plan_tour(robotour.Robot("elbow3"), THREE, standoff_m=0.01)
    assert e.value.code == 2 and "argument: normals: points[0] " in str(e.value), str(e.value)
    with pytest.raises(robotour.Error) as e:
        robotour.plan_tour(robotour.Robot("elbow3"), np.hstack([THREE, [[1.0, 0, 0]] * 3]), normals=[[1.0, 0, 0]] * 3)
    assert e.value.code == 2 and "not both" in str(e.value), str(e.value)


def test_plan_exports_equal_what_robotour_run_writes(tmp_path):
    """Plan.export writes output.export's files byte for byte: the same job run by `robotour run`
    with output.export and planned by plan_tour under the job's name."""
    job = tmp_path / "paper8.yaml"
    job.write_text(open(JOB).read().replace("points: points/paper8.csv", f"points: {SOURCE}/jobs/points/paper8.csv")
                   .replace("  trajectory_rate: 500", "  trajectory_rate: 500\n  export: [ros2, csv]\n  export_rate: 250"))
    cli("run", job, "--threads", 2, "--out", tmp_path / "out", "--cache", "none")
    points = np.loadtxt(f"{SOURCE}/jobs/points/paper8.csv", delimiter=",", skiprows=1)
    plan = robotour.plan_tour(robotour.Robot.from_job(str(job)), points, obstacles=robotour.Obstacles.from_job(str(job)),
                              name="paper8", ik="front_up", grid=50, optimize_path=True, starts=4, seed=1, threads=2)
    for fmt, theirs in (("ros2", "min_time.ros2.yaml"), ("csv", "min_time_250hz.csv")):
        ours = plan.export(fmt, tmp_path / theirs, rate=250)
        assert ours == str(tmp_path / theirs)
        with open(ours, "rb") as a, open(tmp_path / "out" / "export" / theirs, "rb") as b:
            assert a.read() == b.read(), fmt
    # At the run's own rate the csv export is trajectory.csv, byte for byte (docs/exports.md).
    with open(plan.export("csv", tmp_path / "t.csv"), "rb") as a, open(tmp_path / "out" / "trajectory.csv", "rb") as b:
        assert a.read() == b.read()
    for args, argument, words in ((("urscript", tmp_path / "x.script"), "format",
                                   "URScript drives six-joint UR arms; robot elbow3 has 3 joints"),
                                  (("gcode", tmp_path / "x.g"), "format", "expected ros2, urscript or csv, found 'gcode'"),
                                  (("csv", tmp_path / "x.csv", "min_speed"), "tour",
                                   "no tour min_speed (min_time, min_distance or min_angle)")):
        with pytest.raises(robotour.Error) as e:
            plan.export(*args)
        assert e.value.code == 2 and str(e.value) == f"robotour: error: argument: {argument}: {words}"
