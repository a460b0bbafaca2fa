"""The Python module: each bound function, and bad arguments (clear exceptions, never
a crash). Run by CTest with PYTHONPATH at the build's python/ and STANCE_SOURCE_DIR at
the source tree."""
import os
import threading
import time

import numpy as np
import pytest

import stance

SOURCE = os.environ.get("STANCE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
ROBOT = os.path.join(SOURCE, "robots", "hrp2c", "hrp2c.stance.yaml")


def scenario(name):
    return stance.load_scenario(os.path.join(SOURCE, "scenarios", name + ".yaml"))


@pytest.fixture(scope="module")
def robot():
    return stance.Robot(ROBOT)


def test_version():
    assert stance.__version__.count(".") == 2


def test_robot_description(robot):
    assert robot.name == "hrp2c"
    assert (robot.nq, robot.nv) == (37, 36)
    assert 50 < robot.mass < 70
    assert len(robot.joint_names) == 30
    assert "r_sole" in robot.surface_names
    assert "half_sitting" in robot.posture_names
    q = robot.posture("half_sitting")
    assert q.shape == (37,) and q.dtype == np.float64
    assert np.isclose(np.linalg.norm(q[3:7]), 1.0)
    assert robot.neutral().shape == (37,)


def test_kinematics_match_finite_differences(robot):
    q = robot.posture("half_sitting")
    rotation, position = robot.frame_placement(q, "r_sole")
    assert rotation.shape == (3, 3) and position.shape == (3,)
    assert np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    assert abs(position[2]) < 0.7  # below the waist
    jacobian = robot.frame_jacobian(q, "r_sole")
    com_jacobian = robot.center_of_mass_jacobian(q)
    assert jacobian.shape == (6, 36) and com_jacobian.shape == (3, 36)
    # A joint's column: the sole and the CoM moved by a small turn of that joint.
    joint = 7 + robot.joint_names.index("RLEG_JOINT3")  # the right knee
    h = 1e-6
    q2 = q.copy()
    q2[joint] += h
    sole_rate = (robot.frame_placement(q2, "r_sole")[1] - position) / h
    com_rate = (robot.center_of_mass(q2) - robot.center_of_mass(q)) / h
    assert np.allclose(jacobian[:3, joint - 1], sole_rate, atol=1e-5)
    assert np.allclose(com_jacobian[:, joint - 1], com_rate, atol=1e-5)


def test_bad_arguments_raise(robot):
    q = robot.posture("half_sitting")
    with pytest.raises(ValueError, match="expected 37 values, got 3"):
        robot.center_of_mass(np.zeros(3))
    bad = q.copy()
    bad[8] = np.nan
    with pytest.raises(ValueError, match="finite"):
        robot.frame_jacobian(bad, "r_sole")
    with pytest.raises(ValueError, match="no frame 'tail'"):
        robot.frame_placement(q, "tail")
    with pytest.raises(ValueError, match="no posture 'handstand'"):
        robot.posture("handstand")
    with pytest.raises(TypeError):
        robot.center_of_mass("not an array")
    with pytest.raises(RuntimeError, match="no_such.stance.yaml"):
        stance.Robot("/nonexistent/no_such.stance.yaml")
    with pytest.raises(RuntimeError, match="missing.yaml"):
        stance.load_scenario("/nonexistent/missing.yaml")


def test_scenario_distances_and_postures():
    s = scenario("stairs")
    assert s.name == "stairs" and s.robot.name == "hrp2c"
    assert s.start_contacts == [("r_sole", "floor"), ("l_sole", "floor")]
    names, distances = s.distances(s.start_posture)
    assert len(names) == distances.shape[0] > 100
    assert any("step_1" in n for n in names)
    # Standing: the soles touch the floor, nothing else comes near.
    touching = [n for n, d in zip(names, distances) if d < 1e-6]
    assert touching and all("floor" in n for n in touching)
    result = s.generate_posture([("r_sole", "floor"), ("l_sole", "floor")], s.start_posture)
    assert result["status"] == "solved"
    assert result["q"].shape == (37,)
    with pytest.raises(ValueError, match="no environment surface 'moon'"):
        s.generate_posture([("r_sole", "moon")], s.start_posture)
    with pytest.raises(ValueError, match="start: expected 37 values"):
        s.generate_posture([("r_sole", "floor")], np.zeros(2))


def test_plan_with_progress_and_writing(tmp_path):
    s = scenario("stairs")
    s.threads = 2
    reports = []
    plan = stance.plan(s, progress=lambda p: reports.append(p.nodes_generated))
    assert plan.success and plan.stop_reason == "goal reached"
    assert len(plan) == len(plan.configurations) == len(plan.contacts) >= 3
    assert plan.contacts[-1] == [("r_sole", "landing_top"), ("l_sole", "landing_top")] or \
        sorted(plan.contacts[-1]) == sorted([("r_sole", "landing_top"), ("l_sole", "landing_top")])
    assert reports and reports == sorted(reports)
    assert plan.motion_complete
    times, qs = plan.motion
    assert len(times) == len(qs) > len(plan) and times == sorted(times)
    path = tmp_path / "stairs.json"
    plan.write(str(path))
    again = stance.read_plan(str(path))
    assert again.scenario == "stairs" and again.robot == "hrp2c" and len(again) == len(plan)
    assert len(again.q_names) == 37 and again.q_names[0] == "root_x"
    assert again.contacts == plan.contacts
    for read, planned in zip(again.configurations, plan.configurations):
        assert np.array_equal(read, planned)  # shortest round-trip numbers: the same bits
    read_times, read_qs = again.motion
    assert again.motion_complete and read_times == sorted(set(times)) and len(read_qs) == len(read_times)


def test_reading_a_bad_plan_names_the_file_and_the_field(tmp_path):
    with pytest.raises(RuntimeError, match="nowhere.json"):
        stance.read_plan(str(tmp_path / "nowhere.json"))
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "stance-plan", "version": 1, "nodes": [}')
    with pytest.raises(RuntimeError, match="bad.json.*line 1"):
        stance.read_plan(str(bad))
    bad.write_text('{"format": "stance-plan", "version": 2}')
    with pytest.raises(RuntimeError, match="bad.json: version: expected 1, got 2"):
        stance.read_plan(str(bad))


def test_a_callback_that_raises_ends_the_search_with_its_exception():
    s = scenario("stairs")

    def fail(progress):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        stance.plan(s, progress=fail)


def test_a_stop_from_another_thread_cancels_the_search():
    s = scenario("under_table")  # seconds of search
    stop = stance.StopSource()
    started = threading.Event()
    timer = threading.Thread(target=lambda: (started.wait(), time.sleep(0.2), stop.request_stop()))
    timer.start()
    plan = stance.plan(s, progress=lambda p: started.set(), stop=stop)
    timer.join()
    assert stop.stop_requested
    assert not plan.success and plan.stop_reason == "cancelled"
    assert len(plan) == 0


def test_invalid_settings_raise_value_error():
    s = scenario("default")
    s.max_nodes = 0
    with pytest.raises(ValueError, match="limits.max_nodes"):
        stance.plan(s)
    with pytest.raises(TypeError):
        s.threads = "two"


def test_a_search_stopped_short_gives_its_best_path_when_asked(tmp_path):
    s = scenario("under_table")
    s.max_nodes = 40
    assert len(stance.plan(s)) == 0  # not asked: no plan
    plan = stance.plan(s, partial=True)
    assert not plan.success and plan.partial and plan.stop_reason == "node limit"
    assert len(plan) >= 2 and len(plan.motion[0]) == 0
    path = tmp_path / "partial.json"
    plan.write(str(path))
    again = stance.read_plan(str(path))
    assert again.partial and len(again) == len(plan)
