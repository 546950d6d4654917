"""An example that learns (docs/python.md, "An example that learns"): a policy for CrowdNav's
circle crossing (5 people, a holonomic robot) trained in dbugsim.gym.VectorNavEnv with torch,
first by cloning the actions of CrowdNav's ORCA robot (orca-crowdnav, with DAgger's relabelling
of the policy's own states), then by PPO on CrowdNav's reward; after each stage it is tried on
CrowdNav's first 100 test cases (the `crowdnav` family, cases 0-99), as random actions and the
ORCA robot itself are.

    PYTHONPATH=build/python /usr/bin/python3 tools/learning_example.py [--minutes 4]
        [--figure assets/figures/learning_curve.png] [--csv out/learning_curve.csv] [--check]

--check exits non-zero unless the trained policy succeeds in more cases than random actions.
PPO: Schulman et al., "Proximal Policy Optimization Algorithms", 2017 (clipped objective, GAE of
Schulman et al. 2016); DAgger: Ross, Gordon and Bagnell, AISTATS 2011. The network sizes and
step sizes are common defaults, not tuned here.
"""
import argparse
import csv
import os
import sys
import time

import numpy as np
import torch
from torch import nn

import dbugsim.gym as nav

ENVS = 64         # environments stepped together
HORIZON = 64      # steps of each per PPO update: 4096 transitions
GAMMA = 0.99      # per step of 0.25 s
LAMBDA = 0.95     # GAE
CLIP = 0.2
EPOCHS = 4
BATCH = 1024
TEST_CASES = 100


class Policy(nn.Module):
    """A Gaussian policy and a value, each an MLP of two hidden layers of 128 on the
    observation normalised by the mean and spread of the cloned expert's states."""

    def __init__(self, size, mean, std):
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(std, dtype=torch.float32))

        def mlp(out):
            return nn.Sequential(nn.Linear(size, 128), nn.Tanh(), nn.Linear(128, 128), nn.Tanh(),
                                 nn.Linear(128, out))

        self.actor, self.critic = mlp(2), mlp(1)
        self.log_std = nn.Parameter(torch.full((2,), -1.0))

    def features(self, obs):
        return (torch.as_tensor(obs, dtype=torch.float32) - self.mean) / self.std

    def distribution(self, x):
        return torch.distributions.Normal(self.actor(x), self.log_std.exp())

    def act(self, obs):
        with torch.no_grad():
            return self.actor(self.features(obs)).numpy()


def success_rate(act):
    """The share of CrowdNav's first TEST_CASES test cases that act(obs) -> action crosses."""
    env = nav.NavEnv({"generator": "crowdnav", "cases": TEST_CASES}, model="holonomic",
                     expert="orca-crowdnav")
    successes = 0
    for case in range(TEST_CASES):
        obs, _ = env.reset(seed=case, options={"scene": case})
        while True:
            obs, _, terminated, truncated, info = env.step(act(env, obs))
            if terminated or truncated:
                successes += info["outcome"] == "success"
                break
    return successes / TEST_CASES


def clone(env, steps_per_round, rounds, seed):
    """DAgger: states from the expert's own driving, then from the policy's, each labelled with
    the expert's action; a policy fitted to all of them after each round."""
    torch.manual_seed(seed)
    observations, labels = [], []
    obs, _ = env.reset(seed=seed)
    policy = None
    for round_ in range(rounds):
        for _ in range(steps_per_round):
            expert = env.expert_actions()
            observations.append(obs.copy())
            labels.append(expert)
            drive = expert if policy is None else np.clip(policy.act(obs), -1, 1)
            obs, *_ = env.step(drive)
        x = np.concatenate(observations)
        y = np.concatenate(labels)
        if policy is None:
            policy = Policy(x.shape[1], x.mean(0), x.std(0) + 1e-3)
        optimiser = torch.optim.Adam(policy.actor.parameters(), lr=1e-3)
        features, targets = policy.features(x), torch.as_tensor(y)
        for _ in range(30):
            for batch in torch.randperm(len(x)).split(BATCH):
                loss = ((policy.actor(features[batch]) - targets[batch]) ** 2).mean()
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
    return policy, len(np.concatenate(labels))


def ppo(policy, env, seconds, seed, evaluate, curve, steps_so_far):
    """PPO until `seconds` have passed; evaluate() every 10 updates, into curve."""
    optimiser = torch.optim.Adam(policy.parameters(), lr=3e-4)
    obs, _ = env.reset(seed=seed + 1)
    restarting = np.zeros(ENVS, dtype=bool)  # this step resets (autoreset): its action unread
    start, updates = time.perf_counter(), 0
    while time.perf_counter() - start < seconds:
        rows = {k: [] for k in ("obs", "action", "logp", "value", "reward", "ended", "cut",
                                "valid", "next_value")}
        for _ in range(HORIZON):
            with torch.no_grad():
                x = policy.features(obs)
                dist = policy.distribution(x)
                action = dist.sample()
                rows["logp"].append(dist.log_prob(action).sum(-1).numpy())
                rows["value"].append(policy.critic(x)[:, 0].numpy())
            rows["obs"].append(obs)
            rows["action"].append(action.numpy())
            rows["valid"].append(~restarting)
            obs, reward, terminated, truncated, _ = env.step(action.numpy())
            with torch.no_grad():
                # Next-step autoreset: the observation a step ends on is the episode's last, so a
                # truncated episode is bootstrapped from it and a terminated one is not.
                rows["next_value"].append(policy.critic(policy.features(obs))[:, 0].numpy())
            rows["reward"].append(reward)
            rows["ended"].append(terminated)
            rows["cut"].append(terminated | truncated)
            restarting = terminated | truncated
        data = {k: np.stack(v) for k, v in rows.items()}
        advantages = np.zeros((HORIZON, ENVS), dtype=np.float32)
        following = np.zeros(ENVS, dtype=np.float32)
        for t in reversed(range(HORIZON)):
            delta = (data["reward"][t] + GAMMA * data["next_value"][t] * ~data["ended"][t]
                     - data["value"][t])
            following = delta + GAMMA * LAMBDA * ~data["cut"][t] * following
            advantages[t] = following
        returns = advantages + data["value"]
        valid = data["valid"].reshape(-1)
        flat = {k: torch.as_tensor(v.reshape(-1, *v.shape[2:])[valid]) for k, v in
                (("obs", data["obs"]), ("action", data["action"]), ("logp", data["logp"]),
                 ("advantage", advantages), ("return", returns))}
        norm = (flat["advantage"] - flat["advantage"].mean()) / (flat["advantage"].std() + 1e-8)
        features = policy.features(flat["obs"])
        for _ in range(EPOCHS):
            for batch in torch.randperm(len(norm)).split(BATCH):
                dist = policy.distribution(features[batch])
                ratio = (dist.log_prob(flat["action"][batch]).sum(-1) - flat["logp"][batch]).exp()
                surrogate = torch.min(ratio * norm[batch],
                                      ratio.clamp(1 - CLIP, 1 + CLIP) * norm[batch])
                value_loss = ((policy.critic(features[batch])[:, 0] - flat["return"][batch]) ** 2)
                loss = -surrogate.mean() + 0.5 * value_loss.mean()
                optimiser.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(policy.parameters(), 0.5)
                optimiser.step()
        updates += 1
        steps_so_far += HORIZON * ENVS
        if updates % 10 == 0:
            curve.append(("ppo", steps_so_far, evaluate()))
            print(f"PPO update {updates}: {steps_so_far:,} steps, success {curve[-1][2]:.0%}",
                  flush=True)
    return steps_so_far


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=4.0, help="of PPO (default 4)")
    parser.add_argument("--clone-steps", type=int, default=300,
                        help="steps of the batch per DAgger round (2 rounds; default 300)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--figure", help="the learning curve as a PNG")
    parser.add_argument("--csv", help="the learning curve as CSV")
    parser.add_argument("--check", action="store_true",
                        help="fail unless the policy beats random actions")
    args = parser.parse_args()
    torch.set_num_threads(2)
    began = time.perf_counter()
    env = nav.VectorNavEnv(ENVS, model="holonomic", expert="orca-crowdnav")

    rng = np.random.default_rng(args.seed)
    random_rate = success_rate(lambda e, o: rng.uniform(-1, 1, 2).astype(np.float32))
    expert_rate = success_rate(lambda e, o: e.expert_action())
    print(f"random actions: {random_rate:.0%}; CrowdNav's ORCA robot: {expert_rate:.0%}")

    policy, cloned = clone(env, args.clone_steps, 2, args.seed)
    evaluate = lambda: success_rate(lambda e, o: np.clip(policy.act(o), -1, 1))  # noqa: E731
    curve = [("random", 0, random_rate), ("cloned", cloned, evaluate())]
    print(f"cloned on {cloned:,} states: {curve[-1][2]:.0%}", flush=True)
    steps = ppo(policy, env, args.minutes * 60, args.seed, evaluate, curve, cloned)
    final = evaluate()
    if curve[-1][1] != steps:
        curve.append(("ppo", steps, final))
    minutes = (time.perf_counter() - began) / 60
    print(f"after {steps:,} steps ({minutes:.1f} min): success {final:.0%} on CrowdNav's first "
          f"{TEST_CASES} test cases (ORCA {expert_rate:.0%}, random {random_rate:.0%})")

    if args.csv:
        os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
        with open(args.csv, "w", newline="") as out:
            writer = csv.writer(out)
            writer.writerow(["stage", "environment_steps", "success_rate"])
            writer.writerows(curve)
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        figure, axes = plt.subplots(figsize=(6, 3.6))
        axes.plot([c[1] for c in curve], [c[2] for c in curve], "o-", label="policy")
        axes.axhline(expert_rate, color="grey", linestyle="--", label="ORCA robot (cloned)")
        axes.set_xlabel("environment steps (cloning, then PPO)")
        axes.set_ylabel(f"success, CrowdNav test cases 0-{TEST_CASES - 1}")
        axes.set_ylim(0, 1)
        axes.legend(loc="lower right")
        figure.tight_layout()
        figure.savefig(args.figure, dpi=120)
    if args.check and not final > random_rate:
        print(f"check failed: {final:.0%} is no better than random actions' {random_rate:.0%}",
              file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
