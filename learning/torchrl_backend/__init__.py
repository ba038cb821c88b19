"""The TorchRL training backend (``mrta train --backend torchrl``): MAPPO and IPPO with a shared,
masked actor, collection on TorchRL's ``MultiSyncCollector`` (this machine) or ``RayCollector``
(a Ray cluster), the SB3 backend's run folder and model files.

* :mod:`~learning.torchrl_backend.envs`: the mode's env as a TorchRL env (:class:`TeamEnv`);
* :mod:`~learning.torchrl_backend.nets`: the actor (``--net``), the critics, and the network
  the ``learned`` policy plays (plain torch: TorchRL is not needed to play a model);
* :mod:`~learning.torchrl_backend.train`: the collectors, PPO's update, checkpoints, resume.

Nothing here imports TorchRL, tensordict or Ray at import time: they are imported when a run
starts, so the rest of the project does not need them.
"""

from __future__ import annotations

from typing import Any

__all__ = ["train"]


def train(*args: Any, **kwargs: Any) -> Any:
    """:func:`learning.torchrl_backend.train.train` (imported on call)."""
    from learning.torchrl_backend.train import train as run

    return run(*args, **kwargs)
