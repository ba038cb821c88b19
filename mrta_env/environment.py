"""The multi-robot transport env: task choice on a pymunk world with coalitions and deadlines.

| Import             | ``import mrta_env; env = mrta_env.parallel_env()``            |
|--------------------|---------------------------------------------------------------|
| Actions            | Discrete                                                      |
| Parallel API       | Yes (AEC through ``mrta_env.env()``)                          |
| Manual control     | No                                                            |
| Agents             | ``agents = ["robot_0", ..., "robot_{n-1}"]``                  |
| Agents count       | n = sum of ``robots[*].count`` (10 in ``deadline``)           |
| Action shape       | (1,)                                                          |
| Action values      | Discrete(K + 2), K = ``tasks.count``                          |
| Observation shape  | Dict(observation=(D,), action_mask=(K + 2,)) or flat (D + K + 2,) |
| Observation values | observation in [-1, 1] (per-field bounds below), mask in {0, 1} |
| State shape        | <state size>                                                  |

Robots carry objects (tasks) to the depot before deadlines; several robots serving one object
form a coalition, and physical interference between them emerges from the physics. The
allocation layer (the agents) only chooses *which task each robot serves*; the motor-schema
behaviour of :mod:`mrta_env.kernel` does the trips (paper 1, Guerrero & Oliver, *Physical interference impact in
multi-robot task allocation auction methods*, §3).

### Actions

``Discrete(K + 2)`` per robot, with K the number of task slots:

| value   | meaning                                                                   |
|---------|---------------------------------------------------------------------------|
| 0       | keep the current assignment                                               |
| 1 .. K  | serve task slot ``k = value - 1`` (valid if the robot knows it and it has weight left) |
| K + 1   | release: stop serving (idle; exploring when tasks are found by sensing)   |

A robot that changes task or releases while carrying weight delivers it first: no weight is
ever dropped. ``action_mask`` marks the valid values now; the mask handed out (in the
observation, and in ``infos`` for flat observations) is a copy, and the env checks actions
against its own, so editing a returned mask changes nothing. An action is an *integer*: a
Python ``int``, a numpy integer scalar or one-element integer array, or a one-element integer
torch tensor (what SB3, TorchRL and RLlib hand back). A masked or out-of-range integer is a
no-op counted in ``infos[agent]["invalid_action"]``; with ``env.strict_actions: true`` it raises
``ValueError`` naming the agent and the action. Anything that is not an integer (a float such as
``1.5`` or ``2.0``, NaN, a bool, a string, ``None``) is a client bug, not a choice: it always
raises ``ValueError`` naming the agent, the value and the allowed range, and nothing of the step
is applied. Unknown or missing agent keys always raise.

### Observations

``observation: dict`` (default) gives ``{"observation": Box(D,), "action_mask": Box(K+2,)}``;
``observation: flat`` gives one ``Box(D + K + 2,)`` with the mask appended (for SuperSuit/SB3)
and, as PettingZoo's flat envs do, the mask again in ``infos[agent]["action_mask"]`` (int8), where
``TerminateIllegalWrapper``, TorchRL and MaskablePPO look for it.
With K task slots and M = ``env.nearby_robots``, D = <observation size>
(the table is written from the field tables of :mod:`mrta_env.observe`):

<observation table>

Four fields are on fixed scales, so that one policy can play any deadline and team size: the
time to deadline in ticks and the deadline itself over ``DEADLINE_SCALE`` = 2000 ticks, the
team size and the robots without a task over ``TEAM_SCALE`` = 32 robots (clipped; preset
version 2). ``deadline`` (time to deadline / the task's own deadline) reads 1.0 at appearance
whatever the deadline; ``deadline_left`` tells 600 ticks left from 1500.

### Step modes

``env.step_mode: event`` (default) advances the world until some robot needs a decision (it
became free, a task appeared or was seen) or ``env.decision_interval`` ticks passed;
``tick`` advances one tick. ``infos[agent]`` holds ``elapsed_ticks`` (ticks this step),
``needs_decision`` (this robot became free or saw a new task), ``tick`` and
``invalid_action``.

### Rewards

One shared team reward, the same for every agent, from ``env.reward``:

``weight * Δ(weight delivered) + Σ_finished on_time_bonus * priority [met deadline]
- Σ_finished late_penalty * priority * lateness_ratio [missed deadline]
- missed_penalty * Δ(missed) - distance * Δ(total distance travelled)``

``Σ_finished`` runs over the tasks finished during the step. ``Δ(missed)`` counts the tasks
whose deadline passed unfinished during the step (the clock reached ``appear + deadline``
with the task not finished; :meth:`World.deadlines_passed
<mrta_env.world.World.deadlines_passed>`). Each such task is charged ``missed_penalty``
once, in that step, whether it is finished late afterwards or never: the bonus and the late
penalty see finished tasks only, so without it a policy loses nothing by leaving an object
alone. Summed over an episode it is ``missed_penalty`` times the ``missed`` metric. The
default is 0.

### Termination and truncation

Terminated when every task is finished and none respawns (``tasks.respawn: false``).
Truncated at ``world.ticks`` ticks, or after exactly ``max_cycles`` steps when given.

### Arguments

``parallel_env(scenario="deadline", render_mode=None, max_cycles=None, **overrides)``:
``scenario`` is a preset name, a YAML path, a mapping or a :class:`ScenarioConfig`; overrides
are dotted keys, e.g. ``parallel_env("deadline", **{"tasks.deadline": 900})``.

### Versions and registry

Every preset is also a versioned module with ``env``, ``parallel_env`` and ``raw_env``
(``mrta_env.deadline_v2``) and is registered with PettingZoo on import
(``pettingzoo.make("parallel", "mrta/deadline_v2")``); a preset env's ``metadata["name"]`` is
its versioned name, any other scenario's ``mrta_env_v0`` (:mod:`mrta_env.registration`).

### Copies

``copy.deepcopy(env)`` and ``pickle`` give an env that continues exactly like the original
with the same actions, also while robots are in contact: see :meth:`World.__getstate__
<mrta_env.world.World.__getstate__>` (copying re-seats the original's physics too).
"""

from __future__ import annotations

import reprlib
from typing import Annotated, Any

import gymnasium
import numpy as np
from gymnasium.utils import seeding
from pettingzoo import AECEnv, ParallelEnv
from pettingzoo.utils import wrappers
from pydantic import Field

try:
    from pettingzoo.utils import AgentSelector
except ImportError:  # PettingZoo < 1.25 names the class agent_selector
    from pettingzoo.utils import agent_selector as AgentSelector

from mrta_env import observe as ob
from mrta_env.config import ScenarioConfig, load_scenario
from mrta_env.config_errors import validate
from mrta_env.registration import env_name
from mrta_env.schema import StrictModel, Whole
from mrta_env.snapshot import Snapshot, take_snapshot
from mrta_env.streams import EpisodeStreams, seed_from
from mrta_env.world import World

__all__ = ["AgentKeyError", "MRTAAECEnv", "MRTAParallelEnv", "parallel_env", "raw_env", "env"]

# the docstring's observation table and sizes come from the field tables of mrta_env.observe
# (the state size's coefficients read off ob.state_dim, which is linear in n and K)
_STATE_CONST = ob.state_dim(0, 0)
__doc__ = (
    __doc__.replace("<observation table>", ob.docstring_table())
    .replace("<observation size>", ob.dim_formula())
    .replace(
        "<state size>        ",
        f"(n * {ob.state_dim(1, 0) - _STATE_CONST} + K * {ob.state_dim(0, 1) - _STATE_CONST}"
        f" + {_STATE_CONST},)",
    )
)


#: the largest seed ``reset`` takes (as an experiment's seeds)
MAX_SEED = 2**63 - 1


class _Arguments(StrictModel):
    """The env's own arguments, with the scenario schema's rules: integers (numpy integers
    accepted), not booleans, in range."""

    max_cycles: Annotated[
        Annotated[Whole, Field(ge=1, le=10**12)] | None,
        Field(description="an integer 1 .. 1e12 (env steps), or None (no limit)"),
    ] = None
    seed: Annotated[
        Annotated[Whole, Field(ge=0, le=MAX_SEED)] | None,
        Field(description="an integer 0 .. 2**63-1, or None (a fresh random seed)"),
    ] = None


class AgentKeyError(KeyError, ValueError):
    """An action dict or a space query named an agent that does not exist, or left one out."""

    def __str__(self) -> str:
        return str(self.args[0])


class MRTAParallelEnv(ParallelEnv):
    """PettingZoo ParallelEnv of the transport (or visit) world; see the module docstring."""

    metadata = {
        "name": "mrta_env_v0",
        "render_modes": ["human", "rgb_array"],
        "render_fps": 30,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        scenario: str | ScenarioConfig | dict = "deadline",
        render_mode: str | None = None,
        max_cycles: int | None = None,
        **overrides: Any,
    ):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode={render_mode!r} is not supported; use one of "
                f"{self.metadata['render_modes']} or None"
            )
        if max_cycles is not None:
            max_cycles = validate(_Arguments, {"max_cycles": max_cycles}, "env argument").max_cycles
        self.config: ScenarioConfig = load_scenario(scenario, overrides)
        self.metadata = {**type(self).metadata, "name": env_name(scenario)}
        self.render_mode = render_mode
        self.max_cycles = max_cycles
        cfg = self.config
        self.n = cfg.n_robots
        self.K = cfg.tasks.count
        self.M = cfg.env.nearby_robots
        self.possible_agents = [f"robot_{i}" for i in range(self.n)]
        self.agent_index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents: list[str] = []
        self._obs_dim = ob.obs_dim(self.K, self.M)
        self._build_spaces()
        self.observation_spaces = dict.fromkeys(self.possible_agents, self._obs_space)
        self.action_spaces = dict.fromkeys(self.possible_agents, self._act_space)
        self._mask = np.zeros((self.n, self.K + 2), np.int8)  # private: step() checks it
        self._public_mask = self._mask  # the copy handed out this step
        self._flat = cfg.env.observation == "flat"
        self._event = cfg.env.step_mode == "event"
        self.np_random, self._np_random_seed = seeding.np_random(None)
        #: the seed of the current episode: ``reset(seed=s)`` makes it ``s``; a reset without
        #: a seed draws the next one from :attr:`np_random`. Every random stream of the
        #: episode (:mod:`mrta_env.streams`) derives from it, a policy's own included.
        self.episode_seed: int | None = None
        self.world: World | None = None
        self._renderer = None
        self._cap_max = max(g.load_capacity for g in cfg.robots)
        self._speed_max = max(g.speed for g in cfg.robots)
        # read once (the config is frozen): a step reads them every time
        self._rw = cfg.env.reward
        self._strict = cfg.env.strict_actions
        self._interval = cfg.env.decision_interval if self._event else 1
        self._ticks = cfg.world.ticks

    # ------------------------------------------------------------------ spaces

    def _build_spaces(self) -> None:
        K, M = self.K, self.M
        low, high = ob.bounds(K, M)
        obs_box = gymnasium.spaces.Box(low, high, dtype=np.float32)
        mask_box = gymnasium.spaces.Box(0, 1, (K + 2,), dtype=np.int8)
        if self.config.env.observation == "flat":
            self._obs_space: gymnasium.Space = gymnasium.spaces.Box(
                np.concatenate([low, np.zeros(K + 2, np.float32)]),
                np.concatenate([high, np.ones(K + 2, np.float32)]),
                dtype=np.float32,
            )
        else:
            self._obs_space = gymnasium.spaces.Dict(
                {"observation": obs_box, "action_mask": mask_box}
            )
        self._act_space = gymnasium.spaces.Discrete(K + 2)
        s_low, s_high = ob.state_bounds(self.n, K)
        self.state_space = gymnasium.spaces.Box(s_low, s_high, dtype=np.float32)

    def observation_space(self, agent: str) -> gymnasium.Space:
        self._check_agent(agent)
        return self._obs_space

    def action_space(self, agent: str) -> gymnasium.Space:
        self._check_agent(agent)
        return self._act_space

    def _check_agent(self, agent: str) -> int:
        try:
            return self.agent_index[agent]
        except (KeyError, TypeError):
            raise AgentKeyError(
                f"unknown agent {agent!r}; agents are robot_0 .. robot_{self.n - 1}"
            ) from None

    # ------------------------------------------------------------------ core API

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            if type(seed) is not int:  # numpy integers become ints; booleans are refused
                seed = validate(_Arguments, {"seed": seed}, "reset argument").seed
            elif not 0 <= seed <= MAX_SEED:
                validate(_Arguments, {"seed": seed}, "reset argument")
            self.np_random, self._np_random_seed = seeding.np_random(seed)
            self.episode_seed = int(self._np_random_seed)
        else:  # the next episode of the generator (fixed by the last seed given)
            self.episode_seed = seed_from(self.np_random)
        self.world = World(self.config, EpisodeStreams(self.episode_seed))
        self.agents = list(self.possible_agents)
        self._cycles = 0
        self._delivered = 0
        self._n_records = 0
        self._reward_tick = 0  # the tick the last reward was counted to
        self._distance = 0.0
        needs = self.world.take_decision_flags()
        obs = self._observations()
        infos = self._infos(needs, 0, [0] * self.n)
        if self.render_mode == "human":
            self.render()
        return obs, infos

    def step(self, actions: dict[str, Any]):
        if self.world is None or not self.agents:
            raise RuntimeError("step() called before reset() or after the episode ended")
        world = self.world
        if not isinstance(actions, dict):
            raise TypeError(f"actions must be a dict agent -> action, got {type(actions).__name__}")
        index = self.agent_index
        # every agent lives until the episode ends, so the live agents are all of them
        if len(self.agents) != self.n or actions.keys() != index.keys():
            self._check_keys(actions)
        mask = self._mask  # the env's own, never the copy handed out (the world has not moved)
        invalid = [0] * self.n
        K = self.K
        robots: list[int] = []  # validated first, applied after: all or nothing
        slots: list[int] = []
        for agent, action in actions.items():
            if type(action) is int:
                if action == 0:
                    continue  # keep: the common case
                a = action
            else:
                a = _as_int(action)
                if a is None:
                    i = index[agent]
                    raise ValueError(
                        f"invalid action {reprlib.repr(action)} ({type(action).__name__}) for "
                        f"agent {agent!r}: it is not an integer; actions are integers in "
                        f"0..{K + 1} (int, numpy or torch integer scalar; valid now: "
                        f"{reprlib.repr(np.flatnonzero(mask[i]).tolist())}); nothing was applied"
                    )
            i = index[agent]
            if not (0 <= a < K + 2) or not mask[i, a]:
                if self._strict:
                    why = f"is outside 0..{K + 1}" if not (0 <= a < K + 2) else "is masked now"
                    raise ValueError(
                        f"invalid action {reprlib.repr(action)} for agent {agent!r}: it {why} "
                        f"(valid now: {reprlib.repr(np.flatnonzero(mask[i]).tolist())}); "
                        "nothing was applied"
                    )
                invalid[i] = 1
                continue
            if a != 0:
                robots.append(i)
                slots.append(a - 1 if a <= K else -1)  # K + 1: release
        if robots:
            world._assign_many(np.array(robots, dtype=np.int64), np.array(slots, dtype=np.int64))
            world.record_coalitions()
        elapsed = world.run(self._interval, stop_on_event=self._event)
        if world.had_event:
            world.record_coalitions()
        self._cycles += 1
        obs = self._observations()
        reward = self._reward()
        needs = world.take_decision_flags()
        terminated = world.done
        truncated = world.tick >= self._ticks or (
            self.max_cycles is not None and self._cycles >= self.max_cycles
        )
        infos = self._infos(needs, elapsed, invalid)
        agents = self.agents
        rewards = dict.fromkeys(agents, reward)
        terms = dict.fromkeys(agents, terminated)
        truncs = dict.fromkeys(agents, bool(truncated and not terminated))
        if terminated or truncated:
            self.agents = []
        if self.render_mode == "human":
            self.render()
        return obs, rewards, terms, truncs, infos

    def _check_keys(self, actions: dict[str, Any]) -> None:
        """Raise :class:`AgentKeyError` for unknown agents in ``actions``, then for live
        agents missing from it."""
        unknown = [a for a in actions if a not in self.agent_index or a not in self.agents]
        if unknown:
            raise AgentKeyError(
                f"unknown agent key(s) {unknown!r} in actions; live agents are robot_0 .. "
                f"robot_{self.n - 1}"
            )
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise AgentKeyError(
                f"actions are missing for agent(s) {missing!r}; every live agent acts"
            )

    def _reward(self) -> float:
        """The team reward of the step just run (the weight delivered as the last
        observations counted it)."""
        r = self._rw
        world = self.world
        assert world is not None, "reset() first"
        delivered = self._delivered_now
        total = r.weight * (delivered - self._delivered)
        if r.distance:  # else 0 * Δ(distance) = 0 exactly: the distance is not summed
            dist = world.total_distance()
            total -= r.distance * (dist - self._distance)
            self._distance = dist
        if r.missed_penalty:
            total -= r.missed_penalty * len(world.deadlines_passed(self._reward_tick))
        self._reward_tick = world.tick
        records = world.task_records
        if len(records) > self._n_records:
            for rec in records[self._n_records :]:
                ratio = rec.lateness_ratio
                if ratio is None:
                    continue
                if ratio <= 0:
                    total += r.on_time_bonus * rec.priority
                else:
                    total -= r.late_penalty * rec.priority * ratio
            self._n_records = len(records)
        self._delivered = delivered
        return float(total)

    # ------------------------------------------------------------------ observations

    def _observations(self) -> dict[str, Any]:
        world = self.world
        assert world is not None, "observations before reset()"
        obs, mask, self._delivered_now = world.observations(self.M)
        self._mask = mask  # private: step() validates against it
        mask = self._public_mask = mask.copy()  # handed out: clients may edit it
        # the live agents are every agent (rows in order) or, after the end, none
        if self._flat:
            flat = np.concatenate([obs, mask.astype(np.float32)], axis=1)
            return dict(zip(self.agents, flat, strict=False))
        rows = zip(self.agents, obs, mask, strict=False)
        return {a: {"observation": o, "action_mask": m} for a, o, m in rows}

    def _infos(self, needs: np.ndarray, elapsed: int, invalid: list[int]) -> dict[str, dict]:
        tick = self.world.tick
        elapsed = int(elapsed)
        infos = {
            a: {"elapsed_ticks": elapsed, "needs_decision": nd, "invalid_action": bad, "tick": tick}
            for a, nd, bad in zip(self.agents, needs.tolist(), invalid, strict=False)
        }
        if self._flat:  # PettingZoo's place for a flat env's mask
            for info, m in zip(infos.values(), self._public_mask, strict=False):
                info["action_mask"] = m
        return infos

    def state(self) -> np.ndarray:
        """Global state for centralised critics: per robot (x/W, y/H, load/C, status/4,
        (assignment+1)/K, speed/max) and per slot (active, x/W, y/H, remaining fraction,
        time to deadline / deadline, time to deadline in ticks / 2000, priority/5,
        coalition/n), then tick/ticks (:data:`mrta_env.observe.STATE_TASK`)."""
        if self.world is None:
            raise RuntimeError("state() called before reset()")
        return self.world.state_vector(self._speed_max)

    # ------------------------------------------------------------------ extras

    def snapshot(self) -> Snapshot:
        """A typed, read-only view of the world now (for scripted policies)."""
        if self.world is None:
            raise RuntimeError("snapshot() called before reset()")
        return take_snapshot(self.world)

    def observe(self) -> dict[str, Any]:
        """The observations of the live agents now: what the last ``reset``/``step`` returned
        (for policies that act on observations through the ``act(env)`` interface)."""
        if self.world is None:
            raise RuntimeError("observe() called before reset()")
        return self._observations()

    def metrics(self) -> dict[str, float]:
        """The episode's metrics so far (see :func:`mrta_env.records.episode_metrics`)."""
        if self.world is None:
            raise RuntimeError("metrics() called before reset()")
        return self.world.metrics()

    def render(self):
        if self.render_mode is None:
            gymnasium.logger.warn("render() called without a render_mode; nothing to draw")
            return None
        if self.world is None:
            raise RuntimeError("render() called before reset()")
        from mrta_env.render import Renderer

        if self._renderer is None:
            self._renderer = Renderer(self.config.world.arena)
        snap = self.snapshot()
        if self.render_mode == "human":
            self._renderer.show(snap, self.metadata["render_fps"])
            return None
        return self._renderer.frame(snap)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        state["_renderer"] = None
        return state


def _as_int(action: Any) -> int | None:
    """The integer an action stands for, or None if it is not an integer: ``int``, numpy integer
    scalars, one-element integer numpy arrays (0-d included) and one-element integer torch
    tensors (recognised by their dtype, without importing torch). Bools are not actions."""
    if isinstance(action, (bool, np.bool_, np.timedelta64)):
        return None  # numpy's timedelta64 is a signed integer type, but a duration
    if isinstance(action, (int, np.integer)):
        return int(action)
    if isinstance(action, np.ndarray):
        if action.size == 1 and action.dtype.kind in "iu":  # not "m" (timedelta64)
            return int(action.reshape(()))
        return None
    dtype = getattr(action, "dtype", None)
    if (
        hasattr(dtype, "is_floating_point")  # a torch dtype
        and not dtype.is_floating_point
        and not dtype.is_complex
        and str(dtype) != "torch.bool"
        and action.numel() == 1
    ):
        return int(action.item())
    return None


def parallel_env(
    scenario: str | ScenarioConfig | dict = "deadline",
    render_mode: str | None = None,
    max_cycles: int | None = None,
    **overrides: Any,
) -> MRTAParallelEnv:
    """The ParallelEnv; see the module docstring for spaces, rewards and arguments."""
    return MRTAParallelEnv(scenario, render_mode=render_mode, max_cycles=max_cycles, **overrides)


class MRTAAECEnv(AECEnv):
    """The AEC env: :class:`MRTAParallelEnv` played in turns, as PettingZoo's
    ``parallel_to_aec`` does it (every live agent acts in order; the parallel step runs after
    the last one), but as a raw env of its own: its ``unwrapped`` is itself, so AEC wrappers
    that edit the raw env's turn state (``TerminateIllegalWrapper`` writes
    ``env.unwrapped.terminations``) edit this env. The parallel env's public attributes and
    methods (``snapshot()``, ``metrics()``, ``config``, ``world``, ``agent_index``, ...) read
    through; the parallel env itself is :attr:`parallel_env`."""

    def __init__(self, parallel: MRTAParallelEnv):
        super().__init__()
        self.env = parallel
        self.metadata = {**parallel.metadata, "is_parallelizable": True}
        self.render_mode = parallel.render_mode
        self.possible_agents = parallel.possible_agents
        self.observation_spaces = parallel.observation_spaces
        self.action_spaces = parallel.action_spaces
        self.state_space = parallel.state_space
        self.agents = []

    @property
    def parallel_env(self) -> MRTAParallelEnv:
        """The wrapped :class:`MRTAParallelEnv`."""
        return self.env

    def observation_space(self, agent: str) -> gymnasium.Space:
        return self.env.observation_space(agent)

    def action_space(self, agent: str) -> gymnasium.Space:
        return self.env.action_space(agent)

    def reset(self, seed: int | None = None, options: dict | None = None) -> None:
        self._observations, self.infos = self.env.reset(seed=seed, options=options)
        self.agents = list(self.env.agents)
        self._actions: dict[str, Any] = {}
        self._agent_selector = AgentSelector(self.agents)
        self.agent_selection = self._agent_selector.reset()
        self.rewards = dict.fromkeys(self.agents, 0.0)
        self._cumulative_rewards = dict.fromkeys(self.agents, 0.0)
        self.terminations = dict.fromkeys(self.agents, False)
        self.truncations = dict.fromkeys(self.agents, False)

    def observe(self, agent: str) -> Any:
        return self._observations[agent]

    def step(self, action: Any) -> None:
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            self._actions.pop(agent, None)
            self._was_dead_step(action)
            return
        self._actions[agent] = action
        if not self._agent_selector.is_last():
            if self._agent_selector.is_first():
                self._clear_rewards()
            self.agent_selection = self._agent_selector.next()
            return
        obs, rewards, terms, truncs, infos = self.env.step(self._actions)
        self._actions = {}
        self._observations = dict(obs)
        self.rewards = dict(rewards)
        self._cumulative_rewards = dict(rewards)
        self.terminations = dict(terms)
        self.truncations = dict(truncs)
        self.infos = dict(infos)
        if self.env.agents:
            self._agent_selector = AgentSelector(self.env.agents)
            self.agent_selection = self._agent_selector.reset()
        self._deads_step_first()

    def state(self) -> np.ndarray:
        return self.env.state()

    def render(self):
        return self.env.render()

    def close(self) -> None:
        self.env.close()

    def snapshot(self) -> Snapshot:
        """The parallel env's :meth:`~MRTAParallelEnv.snapshot`."""
        return self.env.snapshot()

    def metrics(self) -> dict[str, float]:
        """The parallel env's :meth:`~MRTAParallelEnv.metrics`."""
        return self.env.metrics()

    def __getattr__(self, name: str) -> Any:
        # only reached for names the AEC env lacks; never for dunders or before ``env`` is set
        # (pickle probes ``__setstate__`` on an empty instance)
        if name.startswith("__") or name == "env":
            raise AttributeError(name)
        return getattr(self.env, name)


def raw_env(
    scenario: str | ScenarioConfig | dict = "deadline",
    render_mode: str | None = None,
    max_cycles: int | None = None,
    **overrides: Any,
) -> MRTAAECEnv:
    """The AEC env (:class:`MRTAAECEnv`) without the order-enforcing wrappers."""
    return MRTAAECEnv(parallel_env(scenario, render_mode, max_cycles, **overrides))


def env(
    scenario: str | ScenarioConfig | dict = "deadline",
    render_mode: str | None = None,
    max_cycles: int | None = None,
    **overrides: Any,
) -> AECEnv:
    """The AEC env (not a ParallelEnv) with PettingZoo's standard wrappers (order enforcing,
    bounds checks)."""
    e = raw_env(scenario, render_mode, max_cycles, **overrides)
    e = wrappers.AssertOutOfBoundsWrapper(e)
    return wrappers.OrderEnforcingWrapper(e)
