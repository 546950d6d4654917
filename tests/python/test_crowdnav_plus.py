"""`dbugsim generate crowdnav_plus` against CrowdNav++'s own drawing, recomputed here with numpy.

CrowdNav++'s test (Shuijing725/CrowdNav_Prediction_AttnGraph, env CrowdSimVarNum-v0 with
trained_models/ORCA_no_rand/configs/config.py, holonomic robot) seeds numpy's global generator
with 1000 + case + 425 in reset, then draws the robot (generate_robot_humans) and 20 humans
(generate_circle_crossing_human of crowd_sim_var_num.py). The functions below follow them, so a
case's robot and humans must come out bit for bit the same, and the scene's respawn stream must
start where CrowdNav++'s drawing left numpy's.
"""
import os
import subprocess

import numpy as np
import yaml
from places import same_places

SOURCE = os.environ.get("DBUGSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("DBUGSIM_BINARY", os.path.join(SOURCE, "build", "dbugsim"))

RADIUS, DISCOMFORT, ARENA, HUMANS = 0.3, 0.25, 6, 20
CIRCLE = 6 * np.sqrt(2)


class Counted:
    """numpy's global functions CrowdNav++ calls, counting the doubles they draw."""

    def __init__(self, seed):
        np.random.seed(seed)
        self.draws = 0

    def uniform(self, low, high, size=None):
        self.draws += 1 if size is None else size
        return np.random.uniform(low, high, size)

    def random(self):
        self.draws += 1
        return np.random.random()


def plus_case(case):
    seed = 1000 + case + 425
    numpy = Counted(seed)
    while True:
        px, py, gx, gy = numpy.uniform(-ARENA, ARENA, 4)
        if np.linalg.norm([px - gx, py - gy]) >= 8:
            break
    state = np.random.get_state()
    assert np.random.randint(low=HUMANS, high=HUMANS + 1) == HUMANS
    after = np.random.get_state()
    assert state[2] == after[2] and (state[1] == after[1]).all(), "randint(20, 21) drew"
    placed = [((px, py), (gx, gy))]
    for _ in range(HUMANS):
        while True:
            angle = numpy.random() * np.pi * 2
            x = CIRCLE * np.cos(angle) + numpy.uniform(0, 1) * 2
            y = CIRCLE * np.sin(angle) + numpy.uniform(0, 1) * 2
            least = RADIUS + RADIUS + DISCOMFORT
            if not any(np.linalg.norm((x - s[0], y - s[1])) < least or
                       np.linalg.norm((x - g[0], y - g[1])) < least for s, g in placed):
                break
        placed.append(((x, y), (-x, -y)))
    return placed, seed, numpy.draws


def test_every_test_case_has_crowdnav_plus_robot_humans_and_stream(tmp_path):
    out = tmp_path / "out"
    subprocess.run([BINARY, "generate", "crowdnav_plus", "--count", "500", "--out", str(out)],
                   capture_output=True, text=True, check=True)
    names = sorted(os.listdir(out))
    assert len(names) == 500
    for case, name in enumerate(names):
        scene = yaml.safe_load((out / name).read_text())
        placed, seed, draws = plus_case(case)
        robot = scene["robot"]["start"]
        assert same_places([((robot["x"], robot["y"]), (scene["goal"]["x"], scene["goal"]["y"]))],
                           [placed[0]])
        humans = [(tuple(a["start"]), tuple(a["goal"])) for a in scene["agents"]]
        assert same_places(humans, placed[1:]), f"case {case}"
        assert scene["respawn"] == {"rule": "crowdnav_plus", "seed": seed, "skip": draws}


def test_the_order_test_py_meets_the_cases_in(tmp_path):
    out = tmp_path / "out"
    subprocess.run([BINARY, "generate", "crowdnav_plus", "--count", "3", "--set", "case_step=2",
                    "--set", "first_case=497", "--out", str(out)],
                   capture_output=True, text=True, check=True)
    names = [yaml.safe_load((out / n).read_text())["name"] for n in sorted(os.listdir(out))]
    assert names == ["crowdnav_plus-test-497", "crowdnav_plus-test-499", "crowdnav_plus-test-1"]


def test_a_run_whose_humans_are_replaced_replays_bit_for_bit(tmp_path):
    scenes = tmp_path / "scenes"
    subprocess.run([BINARY, "generate", "crowdnav_plus", "--count", "1", "--set", "first_case=22",
                    "--out", str(scenes)], capture_output=True, text=True, check=True)
    recording = tmp_path / "run.rec"
    subprocess.run([BINARY, "run", str(scenes / "crowdnav_plus-0001.yaml"), "--planner",
                    "social-force:holonomic", "--record", str(recording)],
                   capture_output=True, text=True, check=True)
    table = tmp_path / "run.csv"
    subprocess.run([BINARY, "replay", str(recording), "--verify", "--csv", str(table)],
                   capture_output=True, text=True, check=True)
    rows = np.genfromtxt(table, delimiter=",", names=True)
    # A human replaced at its goal starts again by the circle, metres from where it was.
    jumps = 0
    for k in range(1, HUMANS + 1):
        steps = np.hypot(np.diff(rows[f"obstacle{k}_x_m"]), np.diff(rows[f"obstacle{k}_y_m"]))
        jumps += int((steps > 1.0).sum())
    assert len(rows) == 197 and jumps >= 10  # a timeout of 49 s: each human crosses 17 m in 17 s


def test_social_force_ends_most_cases_as_crowdnav_plus_own_log_says(tmp_path):
    # CrowdNav++'s test of its social force robot (trained_models/SF_no_rand) lists the episodes
    # that collided and timed out. Ours differ in what CrowdNav++'s robot does not see (beyond
    # 5 m it extrapolates, at rest it sees nothing) and in float rounding, so not every case can
    # end alike; 235 of 250 do (docs/benchmark.md). Fewer than 225 means the cases or the
    # simulation changed.
    import sys
    sys.path.insert(0, os.path.join(SOURCE, "tools", "crowdnav"))
    import compare_log
    out = tmp_path / "b"
    subprocess.run([BINARY, "benchmark", os.path.join(SOURCE, "scenarios", "suites",
                                                       "crowdnav_plus.yaml"),
                    "--planners", "social-force:holonomic", "--out", str(out)],
                   capture_output=True, text=True, check=True)
    log = os.path.join(SOURCE, "tests", "fixtures", "crowdnav_plus", "sf_no_rand_test.log")
    alike, pairs, twice = compare_log.compare(out / "episodes.csv", "social-force:holonomic", log)
    assert twice, "the log's episodes k and k + 250 are one case"
    assert alike >= 225, pairs


def test_social_force_humans_are_the_same_people_moving_by_crowdnav_plus_rule(tmp_path):
    out = {}
    for policy in ("orca", "social_force"):
        out[policy] = tmp_path / policy
        subprocess.run([BINARY, "generate", "crowdnav_plus", "--count", "2", "--set",
                        f"human_policy={policy}", "--out", str(out[policy])],
                       capture_output=True, text=True, check=True)
    for name in sorted(os.listdir(out["orca"])):
        orca = yaml.safe_load((out["orca"] / name).read_text())
        sf = yaml.safe_load((out["social_force"] / name).read_text())
        assert [a["start"] for a in sf["agents"]] == [a["start"] for a in orca["agents"]]
        assert {a["behaviour"] for a in sf["agents"]} == {"crowdnav_sf"}
        assert all("parameters" not in a for a in sf["agents"])  # config.py's sf: the defaults


def test_crowdnav_plus_orca_robot_ends_most_cases_as_crowdnav_plus_own_code(tmp_path):
    # CrowdNav++'s own code, its ORCA robot without randomised humans
    # (tests/fixtures/crowdnav_plus/orca_cases.csv): 195 successes and 55 collisions; ours end
    # 203 of the 250 alike (docs/benchmark.md). Among 20 ORCA humans a small difference grows,
    # so fewer agree than for social force; fewer than 190 means the cases or the simulation
    # changed.
    import csv
    import sys
    sys.path.insert(0, os.path.join(SOURCE, "tools", "crowdnav"))
    import crowdnav_plus_cases
    fixture = os.path.join(SOURCE, "tests", "fixtures", "crowdnav_plus", "orca_cases.csv")
    with open(fixture, newline="", encoding="utf-8") as file:
        cases = [(int(r["case"]), r["outcome"], float(r["time_s"])) for r in csv.DictReader(file)]
    out = tmp_path / "b"
    subprocess.run([BINARY, "benchmark", os.path.join(SOURCE, "scenarios", "suites",
                                                       "crowdnav_plus.yaml"),
                    "--planners", "orca-crowdnav-plus:holonomic", "--out", str(out)],
                   capture_output=True, text=True, check=True)
    alike, pairs = crowdnav_plus_cases.compare(cases, out / "episodes.csv",
                                               "orca-crowdnav-plus:holonomic")
    assert len(cases) == 250 and alike >= 190, pairs
