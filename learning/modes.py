"""The learned-policy modes and the algorithms that train them: one registry, read by
:mod:`learning.train` (``mrta train``), the ``learned`` policy (:mod:`learning.learned`), the
model files (:mod:`learning.run_files`), :mod:`learning.throughput` and the CLI.

A mode (:class:`LearnedMode`) says what a learner of it is: the env it trains on (``make_env``,
a picklable factory), the observation and action sizes a model needs on a given scenario
(``sizes``), the algorithms that train it and the default one, and how the ``learned`` policy
turns the base env's state into its network's input and its output into the base env's actions
(``reset`` and ``act``). An algorithm (:class:`Algorithm`) names its SB3 class, its network
classes (the MLP, and by kind the others ``mrta train --net`` selects: ``set``, the
slot-equivariant networks of :mod:`learning.nets`) and whether it takes action masks.

The built-in modes:

* ``task``: each free robot picks its task (:class:`learning.task_env.TaskChoiceEnv`);
  ``maskable_ppo`` (default) or ``ppo``;
* ``bid``: each robot bids for every task slot in paper 1's auction
  (:class:`learning.bid_env.BidEnv`); ``ppo``;
* ``utility``: each robot gives its work capacity for every task slot, which paper 1's auction
  reads wherever it reads eq. 2 (:class:`learning.utility_env.UtilityEnv`); ``ppo``.

Both also train with ``mappo`` and ``ippo`` on the torchrl backend
(:mod:`learning.torchrl_backend`, ``mrta train --backend torchrl``).

A new mode is one module (its env and its two ``learned`` hooks) and one
:func:`register_mode` call; a new algorithm one :func:`register_algorithm` call.

>>> from learning.modes import get_mode
>>> get_mode("bid").default_algo
'ppo'
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = [
    "Algorithm",
    "LearnedMode",
    "register_algorithm",
    "register_mode",
    "get_algorithm",
    "get_mode",
    "mode_names",
    "algorithm_names",
    "base_rows",
    "MAX_ENVS",
]


@dataclass(frozen=True)
class Algorithm:
    """An algorithm a mode trains with: SB3's (``backend="sb3"``), or the torchrl backend's
    (:mod:`learning.torchrl_backend`; its ``sb3_class`` refuses, its ``policy_class`` is the
    network the ``learned`` policy plays)."""

    name: str
    #: the SB3 algorithm class (imported when called: torch stays unloaded until needed)
    sb3_class: Callable[[], Any]
    #: the network class it trains (``"MlpPolicy"`` or a class), given the algorithm name
    policy_class: Callable[[], Any]
    #: its ``predict`` takes ``action_masks``
    masked: bool = False
    #: the ``rollout_buffer_class`` SB3 sets for it (None: SB3's default for the algorithm)
    rollout_buffer_class: Callable[[], Any] | None = None
    #: the network classes of the other network kinds it trains (``mrta train --net``), by
    #: kind; ``policy_class`` is the ``mlp`` one
    nets: dict[str, Callable[[], Any]] = field(default_factory=dict)

    def policy_for(self, net: str) -> Any:
        """The network class of kind ``net`` (``mlp``, or one of ``nets``); ``ValueError``
        naming the kinds it trains."""
        if net == "mlp":
            return self.policy_class()
        if net not in self.nets:
            raise ValueError(
                f"net={net!r}; algo {self.name!r} trains {', '.join(['mlp', *self.nets])}"
            )
        return self.nets[net]()

    #: the training backend that trains it (``mrta train --backend``): ``sb3`` or ``torchrl``
    backend: str = "sb3"


@dataclass(frozen=True)
class LearnedMode:
    """One learned-policy mode; see the module docstring."""

    name: str
    description: str
    #: ``make_env(scenario, overrides, auction)`` -> the ParallelEnv a learner trains on
    make_env: Callable[[Any, dict[str, Any], dict[str, Any]], Any]
    #: ``sizes(D, K)`` -> (observation size, actions) of a model, on a base env whose
    #: observation vector has D values and K task slots
    sizes: Callable[[int, int], tuple[int, int]]
    #: ``spaces(observation_size, actions)`` -> the network's (observation, action) spaces
    spaces: Callable[[int, int], tuple[Any, Any]]
    #: ``act(policy, env)`` -> the base env's actions (``policy`` a LearnedPolicy, loaded)
    act: Callable[[Any, Any], dict[str, Any]]
    algos: tuple[str, ...]
    default_algo: str
    #: ``reset(policy, env)`` at each episode (e.g. the bid mode's auction), or None
    reset: Callable[[Any, Any], None] | None = None
    #: ``random_actions(env, rng)`` -> a valid random action per agent of the training env
    #: (``learning.throughput`` times the env under them); None: each action space's sample
    random_actions: Callable[[Any, np.random.Generator], dict[str, Any]] | None = None
    #: the mode takes auction parameters (``--auction``)
    takes_auction: bool = False
    #: ``check_auction(auction)`` raises on bad auction parameters (before anything is built)
    check_auction: Callable[[dict[str, Any]], None] | None = None
    #: a scripted teacher can be copied before PPO (``--imitate``)
    imitation: bool = False
    extra: dict[str, Any] = field(default_factory=dict)

    def sample_actions(self, env: Any, rng: np.random.Generator) -> dict[str, Any]:
        """A valid random action per agent of ``env`` (a training env of this mode)."""
        if self.random_actions is not None:
            return self.random_actions(env, rng)
        out = {}
        for a in env.agents:
            space = env.action_space(a)
            space.seed(int(rng.integers(2**31)))
            out[a] = space.sample()
        return out

    def __post_init__(self) -> None:
        if self.default_algo not in self.algos:
            raise ValueError(
                f"mode {self.name!r}: default_algo {self.default_algo!r} is not in algos"
            )


#: the most env copies a learner trains on (``train(envs=...)``, ``mrta train --envs``): each
#: is a worker process
MAX_ENVS = 64

_ALGOS: dict[str, Algorithm] = {}
_MODES: dict[str, LearnedMode] = {}


def register_algorithm(algo: Algorithm, replace: bool = False) -> Algorithm:
    """Add an algorithm (``replace``: overwrite one of that name)."""
    if algo.name in _ALGOS and not replace:
        raise ValueError(f"algorithm {algo.name!r} is already registered")
    _ALGOS[algo.name] = algo
    return algo


def register_mode(mode: LearnedMode, replace: bool = False) -> LearnedMode:
    """Add a mode (``replace``: overwrite one of that name); its algorithms must be registered."""
    unknown = [a for a in mode.algos if a not in _ALGOS]
    if unknown:
        raise ValueError(f"mode {mode.name!r}: unknown algorithms {', '.join(unknown)}")
    if mode.name in _MODES and not replace:
        raise ValueError(f"mode {mode.name!r} is already registered")
    _MODES[mode.name] = mode
    return mode


def unregister_mode(name: str) -> None:
    """Remove a mode (tests register toy modes)."""
    _MODES.pop(name, None)


def mode_names() -> tuple[str, ...]:
    """The registered modes, in registration order."""
    return tuple(_MODES)


def algorithm_names() -> tuple[str, ...]:
    """The registered algorithms, in registration order."""
    return tuple(_ALGOS)


def get_mode(name: str) -> LearnedMode:
    """The mode ``name``; ``ValueError`` naming the allowed ones."""
    if not isinstance(name, str) or name not in _MODES:
        raise ValueError(f"mode={name!r}; allowed: {', '.join(_MODES)}")
    return _MODES[name]


def get_algorithm(name: str) -> Algorithm:
    """The algorithm ``name``; ``ValueError`` naming the allowed ones."""
    if not isinstance(name, str) or name not in _ALGOS:
        raise ValueError(f"algo={name!r}; allowed: {', '.join(_ALGOS)}")
    return _ALGOS[name]


def resolve_algo(mode: str, algo: str | None) -> str:
    """``algo`` checked against what ``mode`` trains with; None: the mode's default."""
    m = get_mode(mode)
    if algo is None:
        return m.default_algo
    get_algorithm(algo)
    if algo not in m.algos:
        raise ValueError(
            f"algo={algo!r} does not train mode={mode!r}; mode {mode!r} trains with "
            f"{', '.join(m.algos)} (default {m.default_algo})"
        )
    return algo


# --------------------------------------------------------------------------- shared helpers


def base_rows(env: Any) -> tuple[np.ndarray, np.ndarray]:
    """The base env's observation vectors ``(n, D)`` and action masks ``(n, K + 2)`` of every
    robot (dict or flat observations)."""
    base = env.unwrapped
    obs = base.observe()
    n, K = base.n, base.K
    rows, masks = None, np.zeros((n, K + 2), bool)
    for a, o in obs.items():
        i = base.agent_index[a]
        if isinstance(o, dict):
            v, m = o["observation"], o["action_mask"]
        else:
            v, m = o[: -(K + 2)], o[-(K + 2) :]
        if rows is None:
            rows = np.zeros((n, len(v)), np.float32)
        rows[i], masks[i] = v, np.asarray(m) > 0.5
    if rows is None:
        rows = np.zeros((n, 0), np.float32)
    return rows, masks


def _box(size: int, low: float = -np.inf, high: float = np.inf) -> Any:
    import gymnasium

    return gymnasium.spaces.Box(low, high, (size,), dtype=np.float32)


def _discrete(n: int) -> Any:
    import gymnasium

    return gymnasium.spaces.Discrete(n)


# --------------------------------------------------------------------------- task mode


def _task_env(scenario: Any, overrides: dict[str, Any], auction: dict[str, Any]) -> Any:
    from learning.task_env import TaskChoiceEnv

    return TaskChoiceEnv(scenario, **(overrides or {}))


def _task_sizes(D: int, K: int) -> tuple[int, int]:
    from mrta_env.actions import n_actions

    return D + n_actions(K), n_actions(K)  # the observation with the mask appended


def _task_random(env: Any, rng: np.random.Generator) -> dict[str, Any]:
    masks = env.action_masks()
    return {a: int(rng.choice(np.flatnonzero(masks[env.agent_index[a]]))) for a in env.agents}


def _task_act(policy: Any, env: Any) -> dict[str, Any]:
    from learning.task_env import decision_masks
    from mrta_env.actions import KEEP

    base = env.unwrapped
    rows, masks = base_rows(env)
    allowed = decision_masks(masks, base.snapshot())
    x = np.concatenate([rows, masks.astype(np.float32)], axis=1)
    kw = {"action_masks": allowed} if policy.algorithm.masked else {}
    acts = policy.predict(x, **kw)
    out = {}
    for a in env.agents:
        i = base.agent_index[a]
        out[a] = int(acts[i]) if allowed[i, 1:].any() else KEEP
    return out


# --------------------------------------------------------------------------- bid mode


def _bid_env(scenario: Any, overrides: dict[str, Any], auction: dict[str, Any]) -> Any:
    from learning.bid_env import BidEnv

    return BidEnv(scenario, auction=auction, **(overrides or {}))


def _bid_sizes(D: int, K: int) -> tuple[int, int]:
    from learning.bid_env import observation_size

    return observation_size(D, K), K


def _bid_random(env: Any, rng: np.random.Generator) -> dict[str, Any]:
    return {a: rng.uniform(-1, 1, env.K).astype(np.float32) for a in env.agents}


def _check_auction(auction: dict[str, Any]) -> None:
    import baselines

    baselines.make("guerrero_oliver", **auction)


def _bid_reset(policy: Any, env: Any) -> None:
    import baselines

    policy.auction = baselines.make("guerrero_oliver", **policy.meta["auction"])
    policy.auction.reset(env)


def _bid_act(policy: Any, env: Any) -> dict[str, Any]:
    from learning.bid_env import bid_observations

    rows, _ = base_rows(env)
    x = bid_observations(rows, policy.auction, env.unwrapped.snapshot())
    bids = policy.predict(x)
    return policy.auction.act(env, bids=np.clip(np.asarray(bids, float), -1.0, 1.0))


# --------------------------------------------------------------------------- utility mode


def _utility_env(scenario: Any, overrides: dict[str, Any], auction: dict[str, Any]) -> Any:
    from learning.utility_env import UtilityEnv

    return UtilityEnv(scenario, auction=auction, **(overrides or {}))


def _utility_reset(policy: Any, env: Any) -> None:
    from learning.utility_env import LearnedCapacityAuction

    policy.auction = LearnedCapacityAuction(**policy.meta["auction"])
    policy.auction.reset(env)


def _utility_act(policy: Any, env: Any) -> dict[str, Any]:
    from learning.utility_env import capacity_of, utility_observations

    rows, _ = base_rows(env)
    x = utility_observations(rows, policy.auction, env.unwrapped.snapshot())
    return policy.auction.act_with(env, capacity_of(policy.predict(x)))


# --------------------------------------------------------------------------- the built-ins


def _ppo() -> Any:
    from stable_baselines3 import PPO

    return PPO


def _maskable_ppo() -> Any:
    from sb3_contrib import MaskablePPO

    return MaskablePPO


def _masked_mlp() -> Any:
    from learning.policies import MaskedMlpPolicy

    return MaskedMlpPolicy


def _mlp() -> Any:
    from stable_baselines3.common.policies import ActorCriticPolicy

    return ActorCriticPolicy


def _set() -> Any:
    from learning.policies import SetPolicy

    return SetPolicy


def _masked_set() -> Any:
    from learning.policies import MaskedSetPolicy

    return MaskedSetPolicy


def _torchrl_only() -> Any:
    raise ValueError("this algorithm trains on the torchrl backend (mrta train --backend torchrl)")


def _torchrl_actor() -> Any:
    from learning.torchrl_backend.nets import ActorPolicy

    return ActorPolicy


register_algorithm(Algorithm("ppo", _ppo, _mlp, nets={"set": _set}))
register_algorithm(
    Algorithm("maskable_ppo", _maskable_ppo, _masked_mlp, masked=True, nets={"set": _masked_set})
)
# the torchrl backend's (learning.torchrl_backend): a shared actor, masked in task mode, with a
# centralised critic on env.state() (mappo) or one on each robot's observation (ippo)
for _name in ("mappo", "ippo"):
    register_algorithm(Algorithm(_name, _torchrl_only, _torchrl_actor, masked=True,
                                 backend="torchrl"))  # fmt: skip
register_mode(
    LearnedMode(
        "bid", "bid in paper 1's auction", _bid_env, _bid_sizes,
        lambda size, actions: (_box(size), _box(actions, -1.0, 1.0)), _bid_act,
        algos=("ppo", "mappo", "ippo"), default_algo="ppo", reset=_bid_reset,
        random_actions=_bid_random,
        takes_auction=True, check_auction=_check_auction,
    )
)  # fmt: skip
register_mode(
    LearnedMode(
        "task", "choose a task per robot", _task_env, _task_sizes,
        lambda size, actions: (_box(size), _discrete(actions)), _task_act,
        algos=("maskable_ppo", "ppo", "mappo", "ippo"), default_algo="maskable_ppo",
        random_actions=_task_random,
        imitation=True,
    )
)  # fmt: skip
register_mode(
    LearnedMode(
        "utility", "learn the work capacity paper 1's auction reads", _utility_env, _bid_sizes,
        lambda size, actions: (_box(size), _box(actions, -1.0, 1.0)), _utility_act,
        algos=("ppo",), default_algo="ppo", reset=_utility_reset, random_actions=_bid_random,
        takes_auction=True, check_auction=_check_auction,
    )
)  # fmt: skip
