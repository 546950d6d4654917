"""The Python module against the CLI and against cases worked out by hand.

Run by CTest (tests/CMakeLists.txt) as
    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import subprocess

import numpy as np
import pandas
import pytest

import dbugsim

SOURCE = os.environ.get("DBUGSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("DBUGSIM_BINARY", os.path.join(SOURCE, "build", "dbugsim"))
PAPER = os.path.join(SOURCE, "scenarios", "paper.yaml")


def cli(*arguments):
    return subprocess.run([BINARY, *arguments], capture_output=True, text=True, check=True)


def test_bad_input_is_an_input_error_with_its_place(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ndt: 0.03\nduration: -1\n")
    with pytest.raises(dbugsim.InputError) as error:
        dbugsim.load_scenario(str(bad))
    assert str(error.value).startswith(f"{bad}:3:11: ")
    assert isinstance(error.value, ValueError)
    with pytest.raises(dbugsim.InputError, match=r"^here\.yaml:1:1: "):
        dbugsim.Scenario.from_yaml("- a list\n", "here.yaml")


def test_yaml_round_trips():
    scenario = dbugsim.load_scenario(PAPER)
    again = dbugsim.Scenario.from_yaml(scenario.to_yaml())
    assert again.to_yaml() == scenario.to_yaml()
    assert (scenario.name, scenario.dt, scenario.obstacle_count) == (again.name, 0.03, 7)


def test_a_run_is_the_cli_run_bit_for_bit(tmp_path):
    recording = tmp_path / "run.rec"
    out = cli("run", PAPER, "--planner", "dbug0", "--seed", "4", "--record", str(recording), "--json")
    summary, states = dbugsim.run(dbugsim.load_scenario(PAPER), "dbug0", seed=4)
    recorded_summary, recorded = dbugsim.read_recording(str(recording))
    assert list(states) == list(recorded)
    for name in states:
        assert states[name].dtype == recorded[name].dtype, name
        assert np.array_equal(states[name], recorded[name]), name
    printed = json.loads(out.stdout)
    del printed["exec_time_s"], summary["exec_time_s"]
    assert summary == printed
    assert recorded_summary["ticks"] == summary["ticks"] == len(states["tick"]) - 1
    assert states["tick"].tolist() == list(range(len(states["tick"])))


def test_settings_change_the_run_as_set_does():
    scenario = dbugsim.load_scenario(PAPER)
    summary, _ = dbugsim.run(scenario, "dbug0", seed=2, settings={"planner.dbug0.population": 10})
    printed = json.loads(cli("run", PAPER, "--planner", "dbug0", "--seed", "2", "--json",
                             "--set", "planner.dbug0.population=10").stdout)
    assert summary["path_length_m"] == printed["path_length_m"]
    with pytest.raises(ValueError, match="population"):
        dbugsim.run(scenario, "dbug0", settings={"planner.dbug0.population": 3})


def test_experiment_rows_make_a_data_frame():
    scenario = dbugsim.load_scenario(PAPER)
    rows = dbugsim.experiment([scenario], planners=["bug0+", "bug0-"], runs=3, seed_base=5, jobs=2)
    frame = pandas.DataFrame(rows)
    assert frame.shape[0] == 6
    assert list(frame.columns[:4]) == ["scenario", "run", "planner", "seed"]
    assert frame["seed"].tolist() == [5, 6, 7, 5, 6, 7]
    assert set(frame["outcome"]) <= {"success", "collision", "timeout"}
    one, _ = dbugsim.run(scenario, "bug0+", seed=6)
    assert frame.loc[1, "path_length_m"] == one["path_length_m"]


def test_a_damaged_recording_is_refused(tmp_path):
    recording = tmp_path / "run.rec"
    cli("run", PAPER, "--planner", "bug0+", "--record", str(recording))
    data = bytearray(recording.read_bytes())
    data[len(data) // 2] ^= 0x01
    recording.write_bytes(bytes(data))
    with pytest.raises(dbugsim.InputError, match=str(recording)):
        dbugsim.read_recording(str(recording))


def test_a_python_driven_robot_moves_as_worked_out_by_hand():
    # The paper's robot starts at (0, 0) facing x with no limits; dt = 0.03 s, explicit Euler
    # (method §1): (0.5, 0) for a tick moves it 0.015 m along x; then (0, 1) turns it 0.03 rad.
    env = dbugsim.Env(dbugsim.load_scenario(PAPER))
    obs, info = env.reset()
    assert obs["pose"] == (0.0, 0.0, 0.0) and obs["time"] == 0.0 and info["tick"] == 0
    assert obs["obstacles"].shape == (7, 3)
    obs, info, done = env.step((0.5, 0.0))
    assert obs["pose"] == (0.5 * 0.03, 0.0, 0.0)
    assert obs["twist"] == (0.5, 0.0)
    assert not done and info["tick"] == 1
    obs, _, _ = env.step((0.0, 1.0))
    assert obs["pose"] == (0.015, 0.0, 0.03)
    with pytest.raises(ValueError):
        env.step(None)


def test_an_env_with_a_planner_is_the_run():
    scenario = dbugsim.load_scenario(PAPER)
    _, states = dbugsim.run(scenario, "bug0+")
    env = dbugsim.Env(scenario, "bug0+")
    obs, _ = env.reset()
    with pytest.raises(ValueError, match="driven by bug0"):
        env.step((1.0, 0.0))
    xs, ys = [obs["pose"][0]], [obs["pose"][1]]
    done = False
    while not done:
        obs, info, done = env.step()
        xs.append(obs["pose"][0])
        ys.append(obs["pose"][1])
    assert np.array_equal(np.array(xs), states["x_m"])
    assert np.array_equal(np.array(ys), states["y_m"])
    assert info["outcome"] == "collision"
    with pytest.raises(RuntimeError, match="the episode has ended"):
        env.step()


def test_the_example_planner_prints_its_metrics():
    script = os.path.join(SOURCE, "tools", "python_planner.py")
    out = subprocess.run(["/usr/bin/python3", script, PAPER], capture_output=True, text=True,
                         check=True, env={**os.environ})
    assert "outcome" in out.stdout and "path length" in out.stdout


def test_help_explains_itself():
    assert "summary" in dbugsim.run.__doc__ and "numpy" in dbugsim.run.__doc__
    assert "Gymnasium" in dbugsim.Env.__doc__
    assert "bug0+" in dbugsim.planners


def untimed(csv_text):
    """episodes.csv without the columns that depend on the machine: exec_time_s and all after it."""
    rows = [line.split(",") for line in csv_text.splitlines()]
    return [row[: rows[0].index("exec_time_s")] for row in rows]


def small_suite(tmp_path):
    suite = tmp_path / "suite.yaml"
    suite.write_text(f"suite: small\nscenes:\n  - {os.path.abspath(PAPER)}\n"
                     "  - generate: circle_crossing\n    count: 2\n    seed: 3\n"
                     "    parameters: {humans: 3}\n")
    return str(suite)


def test_a_benchmark_is_the_cli_benchmark(tmp_path):
    suite = small_suite(tmp_path)
    plan = dict(planners=["bug0+", "orca"], seeds=2, settings={"planner.orca.time_horizon": 3})
    result = dbugsim.benchmark(suite, str(tmp_path / "py"), jobs=2, **plan)
    cli("benchmark", suite, "--planners", "bug0+,orca", "--seeds", "2", "--jobs", "1",
        "--set", "planner.orca.time_horizon=3", "--out", str(tmp_path / "cli"))
    ours = (tmp_path / "py" / "episodes.csv").read_text()
    theirs = (tmp_path / "cli" / "episodes.csv").read_text()
    assert untimed(ours) == untimed(theirs)
    assert len(untimed(ours)) == 1 + 3 * 2 * 2  # header, scenes x seeds x planners
    assert result["status"] == "complete"
    assert (result["episodes_done"], result["episodes_total"]) == (12, 12)
    assert result["episodes_csv"] == str(tmp_path / "py" / "episodes.csv")
    assert result["summary"] == json.loads((tmp_path / "py" / "summary.json").read_text())
    assert result["report"] == (tmp_path / "py" / "report.md").read_text()
    # Shards merged from Python are the whole benchmark.
    for k in (1, 2):
        shard = dbugsim.benchmark(suite, str(tmp_path / f"s{k}"), shard=f"{k}/2", **plan)
        assert (shard["status"], shard["report"]) == ("shard_complete", None)
    merged = dbugsim.merge([str(tmp_path / "s2"), str(tmp_path / "s1")], str(tmp_path / "merged"))
    assert untimed((tmp_path / "merged" / "episodes.csv").read_text()) == untimed(ours)
    assert merged["status"] == "complete"


def test_a_bad_benchmark_request_raises_naming_the_parameter(tmp_path):
    suite = small_suite(tmp_path)
    with pytest.raises(ValueError, match=r"^seeds: must be between 1 and 1000000$"):
        dbugsim.benchmark(suite, str(tmp_path / "a"), seeds=0)
    with pytest.raises(ValueError, match=r"^shard: expected K/N"):
        dbugsim.benchmark(suite, str(tmp_path / "a"), shard="3/2")
    with pytest.raises(ValueError, match=r"^set planner\.orca\.nope: no setting"):
        dbugsim.benchmark(suite, str(tmp_path / "a"), settings={"planner.orca.nope": 1})
    with pytest.raises(ValueError, match=r"^planners: no planner teleport \(bug0\+, "):
        dbugsim.benchmark(suite, str(tmp_path / "a"), planners=["teleport"])
    dbugsim.benchmark(suite, str(tmp_path / "b"), planners=["bug0+"])
    before = (tmp_path / "b" / "episodes.csv").read_text()
    with pytest.raises(ValueError, match=r"^out: .* holds a benchmark already"):
        dbugsim.benchmark(suite, str(tmp_path / "b"), planners=["bug0+"])
    assert (tmp_path / "b" / "episodes.csv").read_text() == before
    with pytest.raises(ValueError, match=r"^resume: "):
        dbugsim.benchmark(suite, str(tmp_path / "b"), planners=["orca"], resume=True)
    dbugsim.benchmark(suite, str(tmp_path / "c"), planners=["bug0+"], shard="1/2")
    with pytest.raises(ValueError, match=r"^shards: shard 2/2 missing$"):
        dbugsim.merge([str(tmp_path / "c")], str(tmp_path / "d"))


def test_env_actions_are_two_finite_numbers_and_an_ended_episode_steps_no_more():
    env = dbugsim.Env(dbugsim.load_scenario(PAPER))
    env.reset(seed=1)
    for bad in ["ab", (1.0,), (1.0, 2.0, 3.0), ("a", 0.0), 3.0, {"v": 1}]:
        with pytest.raises(TypeError, match=r"^the action must be \(v, omega\), two numbers"):
            env.step(bad)
    with pytest.raises(ValueError, match="must be finite"):
        env.step((float("inf"), 0.0))
    obs, info, done = env.step(np.array([0.5, 0.0]))  # any sequence of two numbers
    assert not done and obs["pose"][0] == pytest.approx(0.015)
    # Far beyond the world (32768 m) in one tick: the episode ends, saying so.
    obs, info, done = env.step((1.7e308, 0.0))
    assert done and info["outcome"] == "left_world"
    assert obs["nearest"] == (float("inf"), 0.0) and obs["obstacles"].shape == (0, 3)
    with pytest.raises(RuntimeError, match="the episode has ended: call reset"):
        env.step((0.0, 0.0))
    obs, info = env.reset(seed=1)
    assert obs["pose"] == (0.0, 0.0, 0.0) and info["outcome"] != "left_world"


def test_a_holonomic_robot_is_driven_by_its_world_velocity(tmp_path):
    scene = tmp_path / "holonomic.yaml"
    scene.write_text("name: holonomic\ndt: 0.25\nduration: 10\n"
                     "robot: {start: {x: 0, y: 0, theta: 0.5}, model: holonomic, radius: 0.3,\n"
                     "        limits: {v_max: 1.0}}\n"
                     "goal: {x: 5, y: 5}\nobstacles: []\n")
    env = dbugsim.Env(dbugsim.load_scenario(str(scene)))
    env.reset(seed=1)
    with pytest.raises(TypeError, match=r"^the action must be \(vx, vy\), two numbers"):
        env.step((1.0,))
    # (3, 4) m/s is cut to 1 m/s along it: 0.25 s later the robot is at (0.15, 0.2), its
    # heading as it started.
    obs, info, done = env.step((3.0, 4.0))
    assert obs["pose"] == pytest.approx((0.15, 0.2, 0.5), abs=1e-15)
    assert obs["twist"] == pytest.approx((0.6, 0.8), abs=1e-15)
    # A planner that drives no holonomic robot is refused, naming the scene.
    with pytest.raises(dbugsim.InputError, match=r"planner dbug0 does not drive a holonomic"):
        dbugsim.Env(dbugsim.load_scenario(str(scene)), "dbug0").reset(seed=1)


def test_a_lidar_robot_sent_out_of_the_world_ends_its_episode(tmp_path):
    scene = tmp_path / "lidar.yaml"
    scene.write_text("name: far\ndt: 0.03\nduration: 5\n"
                     "robot: {start: {x: 9000, y: 0.5}, lidar: {beams: 4, range: 0.001}}\n"
                     "goal: {x: 9001, y: 0.5}\nobstacles: []\n")
    env = dbugsim.Env(dbugsim.load_scenario(str(scene)))
    obs, _ = env.reset(seed=1)
    assert len(obs["lidar"]) == 4
    obs, info, done = env.step((1e10, 0.0))
    assert done and info["outcome"] == "left_world" and list(obs["lidar"]) == [float("inf")] * 4


def test_an_experiment_needs_a_scenario():
    with pytest.raises(ValueError, match="scenarios: give at least one"):
        dbugsim.experiment([])


REPLAY = """name: replay
dt: 0.1
duration: 4
robot: {start: {x: 0, y: 0, theta: 0}}
goal: {x: 10, y: 0}
obstacles: []
agents:
  - {behaviour: replay, radius: 0.2, track: [[1, 3, 1], [3, 5, 1]]}
"""


def test_a_replayed_person_is_observed_only_while_the_recording_has_them(tmp_path):
    # Their track: from (3, 1) at t = 1 s to (5, 1) at t = 3 s, 1 m/s along x.
    env = dbugsim.Env(dbugsim.Scenario.from_yaml(REPLAY, "replay.yaml"))
    obs, _ = env.reset()
    seen = []
    for _ in range(40):
        seen.append((round(obs["time"], 9), bool(obs["obstacles_present"][0]),
                     obs["obstacles"][0][0], obs["obstacle_velocities"][0][0]))
        obs, _, done = env.step((0.0, 0.0))
        if done:
            break
    there = {t: (present, x, vx) for t, present, x, vx in seen}
    assert not there[0.5][0] and not there[3.5][0]
    assert there[2.0][0] and there[2.0][1] == pytest.approx(4.0) and there[2.0][2] == pytest.approx(1.0)
    # The MCAP export leaves them out of the scene before they appear.
    recording = tmp_path / "replay.rec"
    out = tmp_path / "replay.mcap"
    (tmp_path / "replay.yaml").write_text(REPLAY)
    cli("run", str(tmp_path / "replay.yaml"), "--planner", "orca", "--record", str(recording))
    cli("replay", str(recording), "--mcap", str(out))
    data = out.read_bytes()
    assert data[:8] == b"\x89MCAP0\r\n"
    # Its /world messages are JSON in chunks left uncompressed: the people drawn at each time.
    drawn = {}
    decoder = json.JSONDecoder()
    at = data.find(b'{"deletions":[')
    while at >= 0:
        update, _ = decoder.raw_decode(data[at:].decode("utf-8", "replace"))
        for entity in update["entities"]:
            if entity["id"] == "obstacles":
                stamp = entity["timestamp"]
                drawn[round(stamp["sec"] + stamp["nsec"] * 1e-9, 6)] = len(entity["cylinders"])
        at = data.find(b'{"deletions":[', at + 1)
    assert drawn[0.5] == 0 and drawn[2.0] == 1 and drawn[3.5] == 0


def test_with_a_global_planner_the_env_shows_the_path_and_the_subgoal():
    # The U-trap with A*: the path runs from the start round an arm of the U to the goal, and
    # the sub-goal is on it, a lookahead (1 m) from the start; goal stays the goal.
    scenario = dbugsim.load_scenario(os.path.join(SOURCE, "scenarios", "navigation", "u_trap.yaml"))
    env = dbugsim.Env(scenario, "orca", {"planner.navigation.global_planner": "astar"})
    obs, _ = env.reset()
    assert obs["goal"] == (6.0, 0.0)
    path = obs["global_path"]
    assert path.shape[1] == 2 and len(path) >= 3
    assert tuple(path[0]) == (0.0, 0.0) and tuple(path[-1]) == (6.0, 0.0)
    assert abs(path[:, 1]).max() > 1.5  # round the U's arm, which is 1.5 m off the line
    sub = np.array(obs["subgoal"])
    assert np.linalg.norm(sub) == pytest.approx(1.0)
    # Without it, neither.
    plain, _ = dbugsim.Env(scenario, "orca").reset()
    assert "global_path" not in plain and "subgoal" not in plain
