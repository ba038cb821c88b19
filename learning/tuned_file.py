"""The schema of a tuned-parameters file (``OUT/tuned.yaml`` of ``mrta tune``, shipped as
``learning/models/tuned/*.tuned.yaml``) and its bounded, validated reader.

:func:`read_tuned` reads the file within :func:`mrta_env.yaml_input.read_yaml`'s limits and
validates it with :class:`TunedFile`: the scenario schema's rules for numbers (finite or null,
booleans are not numbers), seeds in range, and the policy's parameters (``params``) checked
against the policy's own declaration (:func:`baselines.check_params`), so a file whose
parameters the policy would refuse is refused on reading, naming ``params.<parameter>``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field, model_validator

from mrta_env.config_errors import ConfigError, FieldErrors, validate
from mrta_env.schema import Flag, Real, StrictModel, Whole
from mrta_env.yaml_input import read_yaml

__all__ = ["TUNED_FORMAT", "TunedFile", "Summary", "Heldout", "read_tuned"]

#: the format written by ``mrta tune`` (``learning.tune.RESULT_FORMAT``)
TUNED_FORMAT = "mrta-tuned/1"

_Name = Annotated[str, Field(min_length=1, max_length=200)]
_Text = Annotated[str, Field(max_length=10_000)]
_Seed = Annotated[Whole, Field(ge=0, le=2**63 - 1)]
_Count = Annotated[Whole, Field(ge=0, le=10**9)]
_Value = Real | None  # a statistic: finite, or null where it was not finite when written


class Summary(StrictModel):
    """Mean and 95% half-width of one metric over the held-out seeds."""

    mean: _Value
    ci95: _Value


class Difference(Summary):
    """Tuned minus default objective, paired by seed."""

    paired: Flag = True


class Heldout(StrictModel):
    """The held-out evaluation: tuned and default parameters, and their difference."""

    tuned: Annotated[dict[_Name, Summary], Field(max_length=100)]
    default: Annotated[dict[_Name, Summary], Field(max_length=100)]
    difference: Difference


def _sampled(value: Any) -> Any:
    """A sampled value: a finite number, or a categorical choice (true/false or a word)."""
    if isinstance(value, bool):
        return value
    if isinstance(value, str):
        if not value or len(value) > 200:
            raise ValueError("a categorical choice is a word of 1 to 200 characters")
        return value
    if not isinstance(value, int | float) or not math.isfinite(float(value)):
        raise ValueError(
            "must be a finite number (not nan or inf), or a categorical choice (true/false, a word)"
        )
    return float(value)


_Sampled = Annotated[Any, BeforeValidator(_sampled)]


class TunedFile(StrictModel):
    """One ``tuned.yaml`` (see the module docstring)."""

    format: Literal["mrta-tuned/1"]
    policy: _Name
    space: _Name
    spec: _Text
    params: Annotated[dict[_Name, Any], Field(max_length=100)]
    default_spec: _Text
    study: _Text
    storage: _Text
    trial: _Count
    train_seeds: Annotated[list[_Seed], Field(min_length=1, max_length=10_000)]
    train_value: _Value
    objective: _Text
    scenario: _Text
    overrides: Annotated[dict[_Name, Any], Field(max_length=1000)] = {}
    values: Annotated[dict[_Name, _Sampled], Field(max_length=1000)]
    """The best trial's sampled values: numbers, or the choices of categorical parameters."""
    trials_finished: _Count
    heldout_seeds: Annotated[list[_Seed], Field(min_length=1, max_length=10_000)]
    heldout: Heldout
    command: _Text = ""
    date: Annotated[str, Field(max_length=40)] = ""
    versions: Annotated[dict[_Name, _Name], Field(max_length=100)] = {}

    @model_validator(mode="after")
    def _policy_params(self) -> TunedFile:
        import baselines

        try:
            baselines.check_params(self.policy, self.params)
        except ConfigError as exc:
            prefix = f"{self.policy}."
            raise FieldErrors(
                [
                    (
                        "policy" if key == "name" else "params." + key.removeprefix(prefix),
                        value,
                        why,
                    )
                    for key, value, why in exc.errors
                ]
            ) from None
        return self


def read_tuned(path: str | Path) -> TunedFile:
    """Read and validate a tuned-parameters file; a bad file raises one :class:`ConfigError`
    naming each key, its value and what is allowed."""
    data = read_yaml(Path(path), "tuned parameters")
    return validate(TunedFile, data, f"tuned parameters {path}")
