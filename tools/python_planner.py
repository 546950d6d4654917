#!/usr/bin/env python3
"""A planner written in Python drives a scenario's robot through dbugsim.Env and prints its
metrics. A planner is a function from the observation to a twist (v, omega).

    PYTHONPATH=build/python /usr/bin/python3 tools/python_planner.py [SCENARIO] [SEED]
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
import dbugsim  # noqa: E402


def potential_field(obs):
    """Head for the goal; within 0.5 m of the nearest obstacle, blend in the direction away from
    it, more the nearer it is; slow down while the heading is off, and near the goal."""
    x, y, theta = obs["pose"]
    goal_x, goal_y = obs["goal"]
    heading = math.atan2(goal_y - y, goal_x - x)
    distance, bearing = obs["nearest"]  # centre to centre, world frame
    if distance < 0.5:
        weight = (0.5 - distance) / 0.5
        away = bearing + math.pi
        heading = math.atan2((1 - weight) * math.sin(heading) + weight * math.sin(away),
                             (1 - weight) * math.cos(heading) + weight * math.cos(away))
    error = math.atan2(math.sin(heading - theta), math.cos(heading - theta))
    speed = min(0.5, 1.5 * math.hypot(goal_x - x, goal_y - y))
    return speed * max(0.0, math.cos(error)), 3.0 * error


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.normpath(os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "paper.yaml"))
    env = dbugsim.Env(dbugsim.load_scenario(path))
    obs, info = env.reset(int(sys.argv[2]) if len(sys.argv) > 2 else None)
    done = False
    while not done:
        obs, info, done = env.step(potential_field(obs))
    print(f"scenario        {path}")
    print(f"outcome         {info['outcome']}")
    arrival = info["arrival_time_s"]
    print(f"reached goal    {'yes, at t = %.2f s' % arrival if info['reached'] else 'no'}")
    print(f"path length     {info['path_length_m']:.4f} m")
    print(f"collisions      {info['collision_ticks']} ticks in contact, "
          f"{info['collision_events']} separate contacts")
    print(f"ticks           {info['tick']}")


if __name__ == "__main__":
    main()
