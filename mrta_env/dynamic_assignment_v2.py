"""The ``dynamic_assignment`` preset, version 2: ``env``, ``parallel_env``, ``raw_env``."""

from mrta_env.versioned import preset_api

env, parallel_env, raw_env = preset_api("dynamic_assignment")
__all__ = ["env", "parallel_env", "raw_env"]
