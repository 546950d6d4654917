"""dbugsim.gym against Gymnasium itself: its environment checker and its own SyncVectorEnv (the
copy in tests/vendor, see its SOURCE.md), and without any gymnasium importable.

Run by CTest with the rest of tests/python.
"""
import json
import os
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pytest

SOURCE = os.environ.get("DBUGSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
VENDOR = os.path.join(SOURCE, "tests", "vendor")
sys.path.insert(0, VENDOR)

import gymnasium  # noqa: E402 (from tests/vendor)
from gymnasium.utils.env_checker import check_env, check_space_limit  # noqa: E402

import dbugsim  # noqa: E402
import dbugsim.gym as nav  # noqa: E402

CORRIDOR = os.path.join(SOURCE, "scenarios", "corridor.yaml")


def test_the_vendored_gymnasium_is_the_one_the_module_uses():
    assert gymnasium.__version__ == "1.4.0"
    assert nav.HAVE_GYMNASIUM
    assert issubclass(nav.NavEnv, gymnasium.Env)
    assert issubclass(nav.VectorNavEnv, gymnasium.vector.VectorEnv)
    assert isinstance(nav.NavEnv().observation_space, gymnasium.spaces.Box)


def checker_warnings(make):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(make())
    return [str(w.message) for w in caught]


def test_gymnasiums_checker_finds_nothing_to_warn_of():
    # The capture sees what the checker warns of: an unbounded Box, say.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_space_limit(gymnasium.spaces.Box(-np.inf, np.inf, (2,)), "observation")
    assert any("infinity" in str(w.message) for w in caught)
    # Through gymnasium.make, so that the checker also makes it with each render mode.
    assert checker_warnings(lambda: gymnasium.make("dbugsim/CrowdNav-v0").unwrapped) == []
    assert checker_warnings(
        lambda: gymnasium.make("dbugsim/CrowdNav-v0", actions="discrete").unwrapped) == []
    # A map scene with a lidar and a differential drive robot.
    assert checker_warnings(lambda: gymnasium.make(
        "dbugsim/CrowdNav-v0", scenes=CORRIDOR, lidar=True, neighbours=3).unwrapped) == []


def test_observations_follow_the_documented_layout():
    env = nav.NavEnv(neighbours=4)
    obs, info = env.reset(seed=3)
    assert obs.dtype == np.float32 and obs.shape == (9 + 6 * 4,)
    assert len(env.layout) == obs.shape[0] and env.layout[9] == "neighbour0_px"
    # CrowdNav's robot starts at (0, -4) heading +y toward (0, 4): 8 m straight ahead, at rest.
    assert obs[env.layout.index("goal_x")] == pytest.approx(8.0)
    assert obs[env.layout.index("goal_y")] == pytest.approx(0.0, abs=1e-6)
    assert obs[env.layout.index("goal_distance")] == pytest.approx(8.0)
    assert obs[env.layout.index("radius")] == pytest.approx(0.3)
    present = obs[[env.layout.index(f"neighbour{k}_present") for k in range(4)]]
    assert present.tolist() == [1.0] * 4  # five humans, four nearest kept
    gaps = [np.hypot(obs[env.layout.index(f"neighbour{k}_px")],
                     obs[env.layout.index(f"neighbour{k}_py")]) for k in range(4)]
    assert gaps == sorted(gaps)  # equal radii: nearest centre first
    assert env.observation_space.contains(obs)


def test_seeding_and_an_episodes_end():
    env = nav.NavEnv()
    first, _ = env.reset(seed=11)
    again, _ = env.reset(seed=11)
    assert np.array_equal(first, again)
    following, _ = env.reset()  # the next episode of the stream: another scene
    assert not np.array_equal(first, following)
    env.reset(seed=11)
    total, info, steps = 0.0, {}, 0
    env.action_space.seed(5)
    while True:
        _, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        steps += 1
        if terminated or truncated:
            break
        assert info == {}
    assert info["outcome"] in ("success", "collision", "timeout")
    assert terminated == (info["outcome"] != "timeout")
    assert info["episode_return"] == pytest.approx(total)
    assert info["episode_length"] == steps == info["ticks"]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(env.action_space.sample())


def test_render_gives_an_rgb_image_of_the_scene_now():
    env = nav.NavEnv(render_mode="rgb_array")
    env.reset(seed=2)
    before = env.render()
    assert before.dtype == np.uint8 and before.ndim == 3 and before.shape[2] == 3
    for _ in range(8):
        env.step(np.array([1.0, 0.0], dtype=np.float32))
    assert not np.array_equal(before, env.render())  # the robot and the people moved
    assert nav.NavEnv().render() is None


def random_actions(space, steps, seed):
    space.seed(seed)
    return [space.sample() for _ in range(steps)]


def test_the_vector_env_follows_gymnasiums_own_sync_vector_env_with_next_step_autoreset():
    count, steps = 3, 160
    ours = nav.VectorNavEnv(count, threads=2)
    theirs = gymnasium.vector.SyncVectorEnv(
        [lambda: nav.NavEnv() for _ in range(count)],
        autoreset_mode=gymnasium.vector.AutoresetMode.NEXT_STEP)
    assert ours.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    assert ours.single_observation_space == theirs.single_observation_space
    obs, _ = ours.reset(seed=40)
    expected, _ = theirs.reset(seed=40)  # environment i seeded 40 + i, as ours
    assert np.array_equal(obs, expected)
    ended = 0
    for action in random_actions(ours.action_space, steps, 1):
        obs, rewards, terminated, truncated, info = ours.step(action)
        e_obs, e_rewards, e_terminated, e_truncated, e_info = theirs.step(action)
        assert np.array_equal(obs, e_obs)
        assert np.array_equal(rewards, e_rewards)
        assert np.array_equal(terminated, e_terminated)
        assert np.array_equal(truncated, e_truncated)
        done = terminated | truncated
        if done.any():
            ended += int(done.sum())
            assert np.array_equal(info["_episode"], done)
            assert (info["episode"]["outcome"][done] > 0).all()
    assert ended >= count  # every environment went through an autoreset at least once


def test_the_same_seeds_give_the_same_batch_on_one_thread_and_two():
    runs = []
    for threads in (1, 2):
        env = nav.VectorNavEnv(16, threads=threads, actions="discrete")
        obs, _ = env.reset(seed=[7 * i for i in range(16)])
        trace = [obs]
        for action in random_actions(env.action_space, 120, 3):
            obs, rewards, terminated, truncated, _ = env.step(action)
            trace += [obs, rewards, terminated, truncated]
        runs.append(trace)
    assert all(np.array_equal(a, b) for a, b in zip(*runs))


def test_reset_mask_resets_only_those():
    env = nav.VectorNavEnv(4, threads=1)
    obs, _ = env.reset(seed=1)
    for _ in range(5):
        moved, *_ = env.step(np.ones((4, 2), dtype=np.float32))
    again, _ = env.reset(options={"reset_mask": np.array([True, False, False, True])})
    assert np.array_equal(again[1:3], moved[1:3])
    assert not np.array_equal(again[0], moved[0])


def test_an_expert_driving_the_env_runs_as_its_planner_runs_the_scene(tmp_path):
    # CrowdNav's first 12 test cases with its ORCA robot: `dbugsim run` against NavEnv stepped
    # with expert_action(), case by case: the same outcome after the same number of ticks.
    binary = os.environ.get("DBUGSIM_BINARY", os.path.join(SOURCE, "build", "dbugsim"))
    out = tmp_path / "cases"
    subprocess.run([binary, "generate", "crowdnav", "--count", "12", "--out", str(out)],
                   check=True, capture_output=True)
    env = nav.NavEnv({"generator": "crowdnav", "cases": 12}, model="holonomic",
                     expert="orca-crowdnav")
    outcomes = set()
    for case, name in enumerate(sorted(os.listdir(out))):
        run = subprocess.run([binary, "run", str(out / name), "--planner",
                              "orca-crowdnav:holonomic", "--json"], check=True,
                             capture_output=True, text=True)
        expected = json.loads(run.stdout)
        env.reset(seed=0, options={"scene": case})
        while True:
            _, _, terminated, truncated, info = env.step(env.expert_action())
            if terminated or truncated:
                break
        assert (info["outcome"], info["ticks"]) == (expected["outcome"], expected["ticks"]), case
        assert info["path_length_m"] == pytest.approx(expected["path_length_m"], rel=1e-6)
        outcomes.add(info["outcome"])
    assert outcomes == {"success", "collision"}  # both kinds of end among them


def test_bad_settings_and_actions_are_refused_with_what_is_wrong():
    with pytest.raises(ValueError, match="no family named 'nowhere'"):
        nav.NavEnv({"generator": "nowhere"})
    with pytest.raises(ValueError, match="humans"):
        nav.NavEnv({"generator": "circle_crossing", "parameters": {"humans": -3}})
    with pytest.raises(ValueError, match="no term 'bonus'"):
        nav.NavEnv(reward={"bonus": 1})
    with pytest.raises(ValueError, match="the robot of corridor has no lidar|no lidar"):
        nav.NavEnv(os.path.join(SOURCE, "scenarios", "paper.yaml"), lidar=True)
    with pytest.raises(dbugsim.InputError):
        nav.NavEnv(os.path.join(SOURCE, "no_such_scene.yaml"))
    u_trap = os.path.join(SOURCE, "scenarios", "navigation", "u_trap.yaml")
    fine = {"planner.navigation.global_planner": "astar", "planner.navigation.resolution": 0.002}
    with pytest.raises(dbugsim.InputError, match="planning grid of 6100 x 4650 cells"):
        nav.NavEnv(u_trap, settings=fine)
    with pytest.raises(dbugsim.InputError, match="raise planner.navigation.resolution"):
        dbugsim.run(dbugsim.load_scenario(u_trap), "orca", settings=fine)
    env = nav.NavEnv()
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2, dtype=np.float32))
    env.reset(seed=1)
    with pytest.raises(ValueError, match="two numbers"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([np.nan, 0.0]))
    discrete = nav.NavEnv(actions="discrete")
    discrete.reset(seed=1)
    with pytest.raises(ValueError, match="from 0 to 80"):
        discrete.step(81)
    with pytest.raises(TypeError, match="index"):
        discrete.step(0.5)
    batch = nav.VectorNavEnv(2)
    batch.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2, 2\)"):
        batch.step(np.zeros((3, 2)))


def test_it_works_with_no_gymnasium_importable():
    # A fresh interpreter in which importing gymnasium fails, as on a machine without it.
    script = textwrap.dedent("""
        import sys, numpy as np
        class NoGymnasium:
            def find_spec(self, name, path=None, target=None):
                if name == "gymnasium" or name.startswith("gymnasium."):
                    raise ImportError("no gymnasium here")
        sys.meta_path.insert(0, NoGymnasium())
        import dbugsim.gym as nav
        assert not nav.HAVE_GYMNASIUM
        env = nav.NavEnv(actions="discrete")
        assert env.action_space.n == 81 and env.observation_space.shape == (39,)
        obs, info = env.reset(seed=4)
        assert obs.dtype == np.float32 and env.observation_space.contains(obs)
        env.action_space.seed(9)
        draws = [env.action_space.sample() for _ in range(5)]
        env.action_space.seed(9)
        assert draws == [env.action_space.sample() for _ in range(5)]
        assert env.action_space.contains(80) and not env.action_space.contains(81)
        for a in draws:
            obs, reward, terminated, truncated, info = env.step(a)
        batch = nav.VectorNavEnv(3)
        obs, _ = batch.reset(seed=2)
        assert obs.shape == (3, 39) and batch.observation_space.contains(obs)
        assert batch.metadata["autoreset_mode"] == "NextStep"
        obs, rewards, terminated, truncated, info = batch.step(batch.action_space.sample())
        print("ok")
    """)
    environment = dict(os.environ)
    environment["PYTHONPATH"] = os.pathsep.join(
        p for p in sys.path if p and os.path.isdir(os.path.join(p, "dbugsim")))
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=environment)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"
