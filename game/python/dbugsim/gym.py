"""Gymnasium environments on dbugsim (docs/python.md, "Learning"): NavEnv, one robot among
people and obstacles with Gymnasium's API exactly, and VectorNavEnv, N of them stepped in C++ on
worker threads with the GIL released, in Gymnasium's vector conventions.

Both are thin: every step, observation and reward is dbugsim._core._NavBatch's (C++,
game/learning/nav_task.h). Where gymnasium can be imported they subclass its Env and VectorEnv
and use its spaces, and `import dbugsim.gym` registers "dbugsim/CrowdNav-v0" (gymnasium.make);
where it cannot, the same classes stand on dbugsim._spaces, which has the same attributes.

Observation (float32, all in the robot's frame: x ahead, y to its left; NavEnv.layout names
every index):
    0-1   the goal, m            2   its distance, m
    3-4   the robot's velocity, m/s   5   its turn rate, rad/s (0 for a holonomic robot)
    6     its radius, m          7   its top speed (what an action of 1 means), m/s
    8     time left before truncation, s
    then K (neighbours) times: px, py (m), vx, vy (m/s), radius (m), present (1, 0 for padding),
    the discs about the robot (people, disc obstacles, other robots) nearest surface first;
    then, with lidar=True, the lidar's ranges (m; a miss reads the range).
Actions: continuous, two numbers in [-1, 1] (v, omega) over the top speed and turn rate, or
(vx, vy) in the robot's frame for a holonomic robot, cut to the top speed; or discrete, one of
CrowdNav's 81 (stop, then 16 directions by 5 speeds; cadrl.py, build_action_space).
Reward: CrowdNav's (crowd_sim.py, step): success 1, collision -0.25, timeout 0, and
(d - 0.2) * 0.5 * dt for a person within 0.2 m over the step; each term settable (reward=).
"""

import math
import os

import numpy as np

from dbugsim import _core

try:
    import gymnasium
    from gymnasium import spaces as _spaces
    from gymnasium.vector import AutoresetMode as _AutoresetMode
    from gymnasium.vector.utils import batch_space as _batch_space

    _Env = gymnasium.Env
    _VectorEnv = gymnasium.vector.VectorEnv
    HAVE_GYMNASIUM = True
    _NEXT_STEP = _AutoresetMode.NEXT_STEP
except ImportError:
    gymnasium = None
    from dbugsim import _spaces

    _Env = _spaces.Env
    _VectorEnv = _spaces.VectorEnv
    HAVE_GYMNASIUM = False
    _NEXT_STEP = "NextStep"  # gymnasium.vector.AutoresetMode.NEXT_STEP's value

Box = _spaces.Box
Discrete = _spaces.Discrete
MultiDiscrete = _spaces.MultiDiscrete

#: How an episode ended, by the code VectorNavEnv's info["episode"]["outcome"] gives.
END_NAMES = tuple(_core._end_names)

#: The robot's part of an observation, by index.
ROBOT_FIELDS = ("goal_x", "goal_y", "goal_distance", "vx", "vy", "omega", "radius",
                "top_speed", "time_left")
#: A neighbour's part, in order.
NEIGHBOUR_FIELDS = ("px", "py", "vx", "vy", "radius", "present")


def _scene_arguments(scenes):
    """What _NavBatch takes for scenes: (scenarios, generator, parameters, cases, model)."""
    if scenes is None:
        # CrowdNav's circle crossing with its holonomic robot, drawn anew at every reset.
        return None, "circle_crossing", {}, 0, "holonomic"
    if isinstance(scenes, dict):
        unknown = set(scenes) - {"generator", "parameters", "cases"}
        if "generator" not in scenes or unknown:
            raise ValueError("scenes: a generator is {'generator': NAME, 'parameters': {...}, "
                             "'cases': N (for a family with seeds of its own)}")
        return (None, str(scenes["generator"]), dict(scenes.get("parameters", {})),
                int(scenes.get("cases", 0)), None)
    if isinstance(scenes, (_core.Scenario, str, os.PathLike)):
        scenes = [scenes]
    loaded = []
    for scene in scenes:
        if isinstance(scene, (str, os.PathLike)):
            scene = _core.load_scenario(os.fspath(scene))
        if not isinstance(scene, _core.Scenario):
            raise TypeError("scenes: a dbugsim.Scenario, a scenario file, a list of them or a "
                            f"generator dict; got {type(scene).__name__}")
        loaded.append(scene)
    return loaded, None, {}, 0, None


def _batch(scenes, model, settings, neighbours, lidar, actions, reward, speed, omega,
           end_on_collision, keep_path, expert, num_envs, threads):
    scenarios, generator, parameters, cases, default_model = _scene_arguments(scenes)
    return _core._NavBatch(
        scenes=scenarios, generator=generator, parameters=parameters, cases=cases,
        settings=dict(settings or {}), model=model if model is not None else default_model,
        end_on_collision=end_on_collision, neighbours=neighbours, lidar=lidar,
        actions=actions, reward=dict(reward or {}), speed=speed, omega=omega,
        keep_path=keep_path, expert=expert, num_envs=num_envs, threads=threads)


def _single_spaces(batch):
    observation = Box(batch.low, batch.high, dtype=np.float32)
    if batch.action_count:
        action = Discrete(batch.action_count)
    else:
        action = Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
    return observation, action


def _layout(batch):
    names = list(ROBOT_FIELDS)
    for k in range(batch.neighbours):
        names += [f"neighbour{k}_{field}" for field in NEIGHBOUR_FIELDS]
    names += [f"beam{b}" for b in range(batch.beams)]
    return tuple(names)


class NavEnv(_Env):
    """One robot driven by a learner, with Gymnasium's API.

    scenes: None (CrowdNav's circle crossing, 5 people, holonomic robot, drawn anew at every
    reset), a dbugsim.Scenario or scenario file, a list of them (one drawn at every reset, or
    options={"scene": i}), or {"generator": NAME, "parameters": {...}, "cases": N} (a family of
    `dbugsim generate`; cases for one with seeds of its own, such as "crowdnav").
    model: the robot's model for every scene (differential_drive, unicycle, holonomic).
    settings: planner settings as --set takes them, for scenes with other robots or a global
    planner ({"planner.navigation.global_planner": "astar"}).
    neighbours: K. lidar: the lidar's ranges too. actions: "continuous" or "discrete".
    reward: CrowdNav's terms to change (success, collision, timeout, discomfort_distance,
    discomfort_factor). speed, omega: what an action of 1 means where the robot has no limit.
    end_on_collision: a contact ends the episode (CrowdNav's rule; else it is penalised and goes
    on). expert: a planner (dbugsim.planners) whose action expert_action() gives, to imitate
    (it also drives the scenes' other robots that have no planner of their own).
    render_mode: None or "rgb_array".
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenes=None, *, model=None, settings=None, neighbours=5, lidar=False,
                 actions="continuous", reward=None, speed=1.0, omega=math.pi,
                 end_on_collision=True, expert=None, render_mode=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: None or 'rgb_array', got {render_mode!r}")
        self._batch = _batch(scenes, model, settings, neighbours, lidar, actions, reward, speed,
                             omega, end_on_collision, render_mode is not None, expert, 1, 1)
        self.render_mode = render_mode
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": 1.0 / self._batch.dt}
        self.observation_space, self.action_space = _single_spaces(self._batch)
        self.layout = _layout(self._batch)
        self.robot_model = self._batch.model
        self._obs = np.zeros((1, self._batch.size), dtype=np.float32)
        self._action = np.zeros((1, 1 if self._batch.action_count else 2), dtype=np.float32)
        self._reward = np.zeros(1, dtype=np.float64)
        self._terminated = np.zeros(1, dtype=bool)
        self._truncated = np.zeros(1, dtype=bool)
        self._ends = np.zeros(1, dtype=np.int8)
        self._returns = np.zeros(1, dtype=np.float64)
        self._lengths = np.zeros(1, dtype=np.int64)
        self._seeded = False
        self._running = False

    def reset(self, *, seed=None, options=None):
        """Starts an episode: (obs, info). seed starts the environment's stream of episodes
        anew (as Gymnasium's seeding does); options={"scene": i} picks scene i of a list."""
        super().reset(seed=seed)
        if seed is not None:
            self._batch.seed([int(seed)])
            self._seeded = True
        elif not self._seeded:
            self._batch.seed([int(self.np_random.integers(2**63))])
            self._seeded = True
        scene = (options or {}).get("scene")
        self._batch.reset(self._obs, None, None if scene is None else int(scene))
        self._running = True
        return self._obs[0].copy(), {}

    def step(self, action):
        """One tick: (obs, reward, terminated, truncated, info); info holds the episode's
        metrics (as dbugsim.run's summary), outcome, episode_return and episode_length once it
        ends."""
        if not self._running:
            raise RuntimeError("call reset() first: no episode is under way")
        if self._batch.action_count:
            if isinstance(action, (bool, np.bool_)) or not isinstance(
                    action, (int, np.integer)) and not (
                    isinstance(action, np.ndarray) and action.shape == ()
                    and np.issubdtype(action.dtype, np.integer)):
                raise TypeError(f"the action is an index of {self._batch.action_count}; "
                                f"got {action!r}")
            self._action[0, 0] = int(action)
        else:
            values = np.asarray(action, dtype=np.float32)
            if values.shape != (2,):
                raise ValueError(f"the action is two numbers; got shape {values.shape}")
            self._action[0] = values
        self._batch.step(self._action, self._obs, self._reward, self._terminated,
                         self._truncated)
        terminated, truncated = bool(self._terminated[0]), bool(self._truncated[0])
        info = {}
        if terminated or truncated:
            self._running = False
            self._batch.episodes(self._ends, self._returns, self._lengths)
            info = self._batch.metrics(0)
            info["outcome"] = END_NAMES[self._ends[0]]
            info["episode_return"] = float(self._returns[0])
            info["episode_length"] = int(self._lengths[0])
        return self._obs[0].copy(), float(self._reward[0]), terminated, truncated, info

    def expert_action(self):
        """What the expert (expert=) would do now, as an action of action_space."""
        self._batch.expert_actions(self._action)
        if self._batch.action_count:
            return np.int64(self._action[0, 0])
        return self._action[0].copy()

    def render(self):
        """The scene now as an RGB image (numpy uint8, height x width x 3) with
        render_mode="rgb_array"; None without a render mode."""
        if self.render_mode is None:
            return None
        return self._batch.frame(0)

    def close(self):
        pass


class VectorNavEnv(_VectorEnv):
    """num_envs NavEnvs stepped together in C++ on `threads` threads (default: as many as the
    machine has cores, at most num_envs) with the GIL released. Gymnasium's vector conventions
    (metadata["autoreset_mode"] is NEXT_STEP): an environment whose episode ended at a step is
    reset by the next step, which ignores its action and gives its first observation, reward 0
    and neither flag. The step an episode ends gives that episode's last observation, and
    info["episode"] ({"r": return, "l": length, "outcome": code in END_NAMES}, masked by
    info["_episode"]); there is no final_obs or final_info, as there is none in that mode.

    reset(seed=S) seeds environment i with S + i (a list: one seed each); the same seeds give
    the same arrays whatever `threads`. options: {"reset_mask": bools} resets only those,
    {"scene": i} picks scene i of a list. copy=False returns the batch's own arrays, which the
    next call overwrites. Other arguments: NavEnv's.
    """

    def __init__(self, num_envs, scenes=None, *, threads=None, copy=True, model=None,
                 settings=None, neighbours=5, lidar=False, actions="continuous", reward=None,
                 speed=1.0, omega=math.pi, end_on_collision=True, expert=None):
        num_envs = int(num_envs)
        if num_envs < 1:
            raise ValueError("num_envs: at least 1")
        if threads is None:
            threads = min(num_envs, os.cpu_count() or 1)
        self._batch = _batch(scenes, model, settings, neighbours, lidar, actions, reward, speed,
                             omega, end_on_collision, False, expert, num_envs, int(threads))
        self.num_envs = num_envs
        self.threads = int(threads)
        self._copy = copy
        self.single_observation_space, self.single_action_space = _single_spaces(self._batch)
        if HAVE_GYMNASIUM:
            self.observation_space = _batch_space(self.single_observation_space, num_envs)
            self.action_space = _batch_space(self.single_action_space, num_envs)
        else:
            self.observation_space = Box(np.tile(self._batch.low, (num_envs, 1)),
                                         np.tile(self._batch.high, (num_envs, 1)),
                                         dtype=np.float32)
            if self._batch.action_count:
                self.action_space = MultiDiscrete([self._batch.action_count] * num_envs)
            else:
                self.action_space = Box(-1.0, 1.0, shape=(num_envs, 2), dtype=np.float32)
        self.metadata = {"autoreset_mode": _NEXT_STEP, "render_modes": []}
        self.render_mode = None
        self.layout = _layout(self._batch)
        self.robot_model = self._batch.model
        n = num_envs
        self._obs = np.zeros((n, self._batch.size), dtype=np.float32)
        self._actions = np.zeros((n, 1 if self._batch.action_count else 2), dtype=np.float32)
        self._rewards = np.zeros(n, dtype=np.float64)
        self._terminated = np.zeros(n, dtype=bool)
        self._truncated = np.zeros(n, dtype=bool)
        self._ends = np.zeros(n, dtype=np.int8)
        self._returns = np.zeros(n, dtype=np.float64)
        self._lengths = np.zeros(n, dtype=np.int64)
        self._seeded = False
        self._started = False

    def _out(self, array):
        return array.copy() if self._copy else array

    def reset(self, *, seed=None, options=None):
        """Resets every environment (or those of options["reset_mask"]): (obs, info)."""
        if seed is None:
            if not self._seeded:
                seeds = [int(s) for s in self.np_random.integers(2**63, size=self.num_envs)]
                self._batch.seed(seeds)
        else:
            if isinstance(seed, (int, np.integer)):
                super().reset(seed=int(seed))
                seeds = [int(seed) + i for i in range(self.num_envs)]
            else:
                seeds = [int(s) for s in seed]
                if len(seeds) != self.num_envs:
                    raise ValueError(f"seed: one per environment ({self.num_envs})")
            self._batch.seed(seeds)
        self._seeded = True
        options = options or {}
        unknown = set(options) - {"reset_mask", "scene"}
        if unknown:
            raise ValueError(f"options: unknown {sorted(unknown)} (reset_mask, scene)")
        mask = options.get("reset_mask")
        if mask is not None:
            mask = np.ascontiguousarray(mask, dtype=bool)
            if mask.shape != (self.num_envs,):
                raise ValueError(f"reset_mask: {self.num_envs} bools")
        scene = options.get("scene")
        self._batch.reset(self._obs, mask, None if scene is None else int(scene))
        self._started = True
        return self._out(self._obs), {}

    def step(self, actions):
        """One tick of every environment: (obs, rewards, terminated, truncated, info)."""
        if not self._started:
            raise RuntimeError("call reset() first")
        if self._batch.action_count:
            given = np.asarray(actions)
            if given.shape != (self.num_envs,) or not np.issubdtype(given.dtype, np.integer):
                raise ValueError(f"actions: {self.num_envs} action indices; got shape "
                                 f"{given.shape} of {given.dtype}")
            self._actions[:, 0] = given
        else:
            given = np.asarray(actions, dtype=np.float32)
            if given.shape != (self.num_envs, 2):
                raise ValueError(f"actions: shape ({self.num_envs}, 2); got {given.shape}")
            self._actions[:] = given
        self._batch.step(self._actions, self._obs, self._rewards, self._terminated,
                         self._truncated)
        info = {}
        ended = self._terminated | self._truncated
        if ended.any():
            self._batch.episodes(self._ends, self._returns, self._lengths)
            info = {"episode": {"r": np.where(ended, self._returns, 0.0),
                                "l": np.where(ended, self._lengths, 0),
                                "outcome": np.where(ended, self._ends, 0).astype(np.int8)},
                    "_episode": ended}
        return (self._out(self._obs), self._out(self._rewards), self._out(self._terminated),
                self._out(self._truncated), info)

    def expert_actions(self):
        """What the expert (expert=) would do now in each environment, as a batch of actions
        (that of an environment the next step resets is its ended episode's: zero)."""
        expert = np.zeros_like(self._actions)
        self._batch.expert_actions(expert)
        if self._batch.action_count:
            return expert[:, 0].astype(np.int64)
        return expert

    def close(self, **kwargs):
        pass


if HAVE_GYMNASIUM and "dbugsim/CrowdNav-v0" not in gymnasium.registry:
    gymnasium.register(id="dbugsim/CrowdNav-v0", entry_point="dbugsim.gym:NavEnv")
