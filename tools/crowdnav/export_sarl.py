#!/usr/bin/env python3
"""Converts CrowdNav's trained SARL value network to the plain format dbugsim ships, and
computes the cases its tests check our network and action choice against, with CrowdNav's own
code.

    /usr/bin/python3 tools/crowdnav/export_sarl.py MODEL_DIR CROWDNAV_DIR

MODEL_DIR holds CrowdNav's rl_model.pth and policy.config (its
crowd_nav/data/output-torch-1.7.0-converted/ folder); CROWDNAV_DIR is a checkout of
vita-epfl/CrowdNav, whose SARL class is run here as it is (with stand-ins for the `gym` and
`rvo2` modules its package imports but SARL does not use). Needs Debian's python3-torch and
python3-numpy. Writes:

- assets/models/sarl/rl_model.f32: every parameter, float32 little-endian, in the order of
  assets/models/sarl/rl_model.json (name and shape of each, and the file's SHA-256);
- tests/fixtures/sarl/cases.json: joint states drawn from a seeded generator, each with the
  13 rotated features CrowdNav's rotate() makes of every human, the value its network gives
  them, and the action its predict() chooses with the 81 values it compares; all computed in
  float64 (CrowdNav runs float32: the script prints how far that moves the values and whether
  it changes a choice).
"""
import configparser
import hashlib
import json
import os
import sys
import types

import numpy as np
import torch

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# The network's parameters, in the order CrowdNav's ValueNetwork declares them (crowd_nav/policy/
# sarl.py: mlp1 13-150-100, mlp2 100-100-50, attention 200-100-100-1, mlp3 56-150-100-100-1).
ORDER = ["mlp1.0", "mlp1.2", "mlp2.0", "mlp2.2", "attention.0", "attention.2", "attention.4",
         "mlp3.0", "mlp3.2", "mlp3.4", "mlp3.6"]


def stand_ins():
    """crowd_sim's package imports gym (to register its env) and rvo2 (for its simulator)."""
    gym = types.ModuleType("gym")
    gym.Env = object
    envs = types.ModuleType("gym.envs")
    registration = types.ModuleType("gym.envs.registration")
    registration.register = lambda **_: None
    gym.envs, envs.registration = envs, registration
    sys.modules.update({"gym": gym, "gym.envs": envs, "gym.envs.registration": registration,
                        "rvo2": types.ModuleType("rvo2")})


def export_weights(state_dict):
    folder = os.path.join(ROOT, "assets", "models", "sarl")
    os.makedirs(folder, exist_ok=True)
    layers, blob = [], bytearray()
    for name in ORDER:
        weight, bias = state_dict[name + ".weight"], state_dict[name + ".bias"]
        layers.append({"name": name, "inputs": weight.shape[1], "outputs": weight.shape[0]})
        blob += weight.numpy().astype("<f4").tobytes()  # row-major: outputs x inputs
        blob += bias.numpy().astype("<f4").tobytes()
    with open(os.path.join(folder, "rl_model.f32"), "wb") as out:
        out.write(blob)
    manifest = {
        "network": "SARL value network (Chen et al., ICRA 2019), CrowdNav's rl_model.pth",
        "layout": "per layer: weight (outputs x inputs, row-major) then bias, float32 little-endian",
        "sha256": hashlib.sha256(blob).hexdigest(),
        "layers": layers,
    }
    with open(os.path.join(folder, "rl_model.json"), "w") as out:
        json.dump(manifest, out, indent=1)
        out.write("\n")


def draw_case(rng, humans):
    """A robot somewhere on CrowdNav's test field heading for its goal, and humans around it."""
    px, py = rng.uniform(-3, 3), rng.uniform(-4, 3)
    angle = rng.uniform(-np.pi, np.pi)
    speed = rng.uniform(0, 1)
    robot = [px, py, speed * np.cos(angle), speed * np.sin(angle), 0.3, 0.0, 4.0, 1.0, 0.0]
    people = []
    for _ in range(humans):
        hx, hy = px + rng.uniform(-4, 4), py + rng.uniform(-4, 4)
        a, s = rng.uniform(-np.pi, np.pi), rng.uniform(0, 1.2)
        people.append([hx, hy, s * np.cos(a), s * np.sin(a), 0.3])
    return robot, people


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    model_dir, crowdnav = sys.argv[1], sys.argv[2]
    state_dict = torch.load(os.path.join(model_dir, "rl_model.pth"), map_location="cpu")
    export_weights(state_dict)

    stand_ins()
    sys.path.insert(0, crowdnav)
    from crowd_nav.policy.sarl import SARL  # noqa: E402 (CrowdNav's own code)
    from crowd_sim.envs.utils.state import FullState, JointState, ObservableState  # noqa: E402

    config = configparser.RawConfigParser()
    config.read(os.path.join(model_dir, "policy.config"))

    def policy(dtype):
        torch.set_default_dtype(dtype)
        sarl = SARL()
        sarl.configure(config)
        sarl.model.load_state_dict(state_dict)
        sarl.model.to(dtype)
        sarl.set_phase("test")
        sarl.set_device(torch.device("cpu"))
        sarl.time_step = 0.25  # env.config, [env] time_step
        return sarl

    rng = np.random.RandomState(2019)
    cases, drift, changed = [], 0.0, 0
    for k in range(24):
        robot, people = draw_case(rng, [1, 2, 5, 10][k % 4])
        state = JointState(FullState(*robot), [ObservableState(*p) for p in people])
        results = {}
        for dtype in (torch.float64, torch.float32):
            sarl = policy(dtype)
            action = sarl.predict(state)
            joint = torch.tensor([robot + p for p in people], dtype=dtype)
            features = sarl.rotate(joint)
            value = sarl.model(features.unsqueeze(0)).item()
            results[dtype] = (features, value, (action.vx, action.vy), list(sarl.action_values))
        features, value, action, values = results[torch.float64]
        drift = max(drift, max(abs(a - b) for a, b in zip(values, results[torch.float32][3])))
        changed += action != tuple(float(v) for v in results[torch.float32][2])
        cases.append({"robot": robot, "humans": people, "features": features.tolist(),
                      "value": value, "action": list(action), "action_values": values})
    torch.set_default_dtype(torch.float32)
    folder = os.path.join(ROOT, "tests", "fixtures", "sarl")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "cases.json"), "w") as out:
        json.dump({"source": "tools/crowdnav/export_sarl.py, CrowdNav's SARL in float64",
                   "cases": cases}, out, indent=1)
        out.write("\n")
    print(f"{len(cases)} cases; float32 moves an action's value by at most {drift:.3g} and "
          f"changes {changed} of {len(cases)} choices")


if __name__ == "__main__":
    main()
