"""`dbugsim generate crowdnav` against CrowdNav's own drawing, recomputed here with numpy.

CrowdNav's reset (crowd_sim/envs/crowd_sim.py) seeds numpy's global generator with
1000 + case in the test phase (0 + case in validation) and draws each human by its test_sim
rule; the functions below follow generate_circle_crossing_human and
generate_square_crossing_human with env.config's values, so a case's humans must come out bit
for bit the same.
"""
import csv
import os
import subprocess

import numpy as np
import pytest
import yaml
from places import same_places

SOURCE = os.environ.get("DBUGSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("DBUGSIM_BINARY", os.path.join(SOURCE, "build", "dbugsim"))

RADIUS, V_PREF, DISCOMFORT, CIRCLE, SQUARE, HUMANS = 0.3, 1.0, 0.2, 4.0, 10.0, 5
ROBOT = ((0.0, -CIRCLE), (0.0, CIRCLE))  # robot.set(0, -circle_radius, 0, circle_radius, ...)


def too_close(point, placed, goals_too):
    least = RADIUS + RADIUS + DISCOMFORT  # human.radius + agent.radius + discomfort_dist
    for start, goal in placed:
        if np.linalg.norm((point[0] - start[0], point[1] - start[1])) < least:
            return True
        if goals_too and np.linalg.norm((point[0] - goal[0], point[1] - goal[1])) < least:
            return True
    return False


def circle_case(seed):
    np.random.seed(seed)
    placed = [ROBOT]
    for _ in range(HUMANS):
        while True:
            angle = np.random.random() * np.pi * 2
            px_noise = (np.random.random() - 0.5) * V_PREF
            py_noise = (np.random.random() - 0.5) * V_PREF
            px = CIRCLE * np.cos(angle) + px_noise
            py = CIRCLE * np.sin(angle) + py_noise
            if not too_close((px, py), placed, True):
                break
        placed.append(((px, py), (-px, -py)))
    return placed[1:]


def square_case(seed):
    np.random.seed(seed)
    placed = [ROBOT]
    for _ in range(HUMANS):
        sign = -1 if np.random.random() > 0.5 else 1
        while True:
            px = np.random.random() * SQUARE * 0.5 * sign
            py = (np.random.random() - 0.5) * SQUARE
            if not too_close((px, py), placed, False):
                break
        while True:
            gx = np.random.random() * SQUARE * 0.5 * -sign
            gy = (np.random.random() - 0.5) * SQUARE
            # CrowdNav compares a goal with the others' goals only.
            if not too_close((gx, gy), [(g, g) for _, g in placed], False):
                break
        placed.append(((px, py), (gx, gy)))
    return placed[1:]


def generated(tmp_path, count, *settings):
    out = tmp_path / "out"
    command = [BINARY, "generate", "crowdnav", "--count", str(count), "--out", str(out)]
    for setting in settings:
        command += ["--set", setting]
    subprocess.run(command, capture_output=True, text=True, check=True)
    scenes = []
    for name in sorted(os.listdir(out)):
        scene = yaml.safe_load((out / name).read_text())
        scenes.append([(tuple(a["start"]), tuple(a["goal"])) for a in scene["agents"]])
    return scenes


def test_every_test_case_has_crowdnavs_humans(tmp_path):
    scenes = generated(tmp_path, 500)
    assert len(scenes) == 500
    for case, humans in enumerate(scenes):
        assert same_places(humans, circle_case(1000 + case)), f"test case {case}"


@pytest.mark.parametrize("settings, seed_of, draw", [
    (["layout=square_crossing", "first_case=490"], lambda i: 1490 + i, square_case),
    (["phase=val", "first_case=7"], lambda i: 7 + i, circle_case),
])
def test_other_layouts_phases_and_first_cases(tmp_path, settings, seed_of, draw):
    for i, humans in enumerate(generated(tmp_path, 10, *settings)):
        assert same_places(humans, draw(seed_of(i))), f"scene {i + 1}"


def test_a_case_past_crowdnavs_thousand_is_refused(tmp_path):
    run = subprocess.run([BINARY, "generate", "crowdnav", "--count", "2", "--set", "first_case=999",
                          "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert run.returncode != 0
    assert "case 1000 is past CrowdNav's 1000 cases of a phase" in run.stderr
    assert not (tmp_path / "o").exists()


def test_a_seed_is_refused_for_cases_that_have_their_own(tmp_path):
    run = subprocess.run([BINARY, "generate", "crowdnav", "--count", "1", "--seed", "3",
                          "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert run.returncode == 2
    assert "--seed: crowdnav's scenes are drawn from seeds of their own" in run.stderr
    suite = tmp_path / "suite.yaml"
    suite.write_text("suite: s\nscenes:\n  - {generate: crowdnav, count: 2, seed: 3}\n")
    run = subprocess.run([BINARY, "benchmark", str(suite), "--out", str(tmp_path / "b")],
                         capture_output=True, text=True)
    assert run.returncode == 2
    assert f"{suite}:3:42: crowdnav's scenes are drawn from seeds of their own" in run.stderr
    suite.write_text("suite: s\nscenes:\n  - {generate: crowdnav, count: 2}\n")
    subprocess.run([BINARY, "benchmark", str(suite), "--planners", "orca", "--out",
                    str(tmp_path / "b")], capture_output=True, text=True, check=True)
    scenes = [line.split(",")[1] for line in (tmp_path / "b" / "episodes.csv").read_text().split()[1:]]
    assert scenes == ["crowdnav-0001", "crowdnav-0002"]


def crowdnav_cases(name):
    """CrowdNav's own outcome of each test case (tests/fixtures/crowdnav/SOURCE.md)."""
    path = os.path.join(SOURCE, "tests", "fixtures", "crowdnav", name)
    with open(path, newline="", encoding="utf-8") as file:
        return {int(row["case"]): row["outcome"] for row in csv.DictReader(file)}


def dbugsim_cases(tmp_path, planner, count):
    suite = tmp_path / "suite.yaml"
    suite.write_text(f"suite: s\nscenes:\n  - {{generate: crowdnav, count: {count}}}\n")
    out = tmp_path / planner.replace(":", "_")
    subprocess.run([BINARY, "benchmark", str(suite), "--planners", planner, "--out", str(out)],
                   capture_output=True, text=True, check=True)
    with open(out / "episodes.csv", newline="", encoding="utf-8") as file:
        return {int(row["scene"].rsplit("-", 1)[1]) - 1: row["outcome"]
                for row in csv.DictReader(file)}


@pytest.mark.parametrize("planner, fixture, count, least", [
    # CrowdNav's ORCA robot: 499 of the 500 cases end as CrowdNav's code ends them.
    ("orca-crowdnav:holonomic", "orca_cases.csv", 500, 495),
    # SARL: all 500 do; the first 100 here, to keep the suite fast (SARL is the slow one).
    ("sarl:holonomic", "sarl_cases.csv", 100, 99),
])
def test_each_case_ends_as_crowdnavs_own_code_ends_it(tmp_path, planner, fixture, count, least):
    # Not all can: CrowdNav rounds RVO2 in floats and tests contact by its humans' previous
    # velocities; a drop below `least` means the cases or the simulation changed.
    theirs = crowdnav_cases(fixture)
    ours = dbugsim_cases(tmp_path, planner, count)
    alike = sum(ours[case] == theirs[case] for case in range(count))
    differ = [(case, theirs[case], ours[case]) for case in range(count) if ours[case] != theirs[case]]
    assert alike >= least, differ
