"""mrta_env.stats: the paired and unpaired differences, and the one interval formatter; the
summary's paired table against a reference policy."""

import math

import numpy as np
import pandas as pd
import pytest

import mrta.reproduce as rp
from mrta.experiment import load_experiment
from mrta.summary import reference_label, summarize
from mrta_env import stats
from mrta_env.config import ConfigError


def test_the_helpers_have_one_home():
    for name in ("ci95", "diff_ci", "paired_diff_ci", "spearman"):
        assert getattr(rp, name) is getattr(stats, name), name


@pytest.mark.parametrize(
    "args, kwargs, text",
    [
        ((0.79, 0.075), {}, "0.790 ± 0.075"),
        ((1234.5, 56.0), {}, "1234 ± 56"),
        ((8.5, 1.234), {}, "8.5 ± 1.2"),
        ((0.5, 0.0), {}, "0.500 ± 0.000"),  # all equal: decimals from the value
        ((0.052, 0.022), {"scale": 100, "unit": " points", "signed": True}, "+5.2 ± 2.2 points"),
        ((-3.0, 0.5), {"signed": True}, "-3.00 ± 0.50"),
        ((0.912, math.nan), {"scale": 100, "unit": "%"}, "91.20% (n=1)"),
        ((math.nan, 1.0), {}, "–"),
        ((42.0,), {}, "42.00"),
        ((1.23456, None), {"digits": 1}, "1.2"),
    ],
)
def test_fmt_ci(args, kwargs, text):
    assert stats.fmt_ci(*args, **kwargs) == text


def test_paired_differences_see_what_unpaired_ones_cannot():
    rng = np.random.default_rng(0)
    seed_effect = rng.normal(0, 10, 16)  # what both policies share on a seed
    a = 50 + seed_effect + rng.normal(0, 0.5, 16)
    b = 51 + seed_effect + rng.normal(0, 0.5, 16)
    d, h, p = stats.paired_diff_ci(a, b)
    du, hu, pu = stats.diff_ci(a, b)
    assert d == pytest.approx(du) == pytest.approx(float(np.mean(b - a)))
    assert h < hu / 5 and p < 0.05 < pu


# --------------------------------------------------------------------------- summary.md


EXP = {
    "name": "paired",
    "scenario": "deadline",
    "grid": {"tasks.deadline": [900]},
    "policies": [{"name": "greedy_nearest"}, {"name": "random"}],
    "seeds": [1, 2, 3, 4],
}


def _frame(order=None) -> pd.DataFrame:
    """Results rows: random meets 2 more deadlines than greedy_nearest on every seed, whose
    levels vary a lot from seed to seed."""
    base = {1: 10.0, 2: 30.0, 3: 20.0, 4: 40.0}
    rows = []
    for policy, extra, pseed in (("greedy_nearest", 0.0, math.nan), ("random", 2.0, 0.0)):
        for seed, level in base.items():
            gain = extra + (0.5 if seed == 1 and extra else 0.0)
            rows.append({
                "experiment": "paired", "policy": policy, "policy.seed": pseed,
                "tasks.deadline": 900, "seed": seed, "on_time": level + gain,
                "tasks_finished": level + gain + 1,
            })  # fmt: skip
    df = pd.DataFrame(rows)
    return df if order is None else df.iloc[order].reset_index(drop=True)


def _paired_rows(text: str) -> list[list[str]]:
    section = text.split("## Paired differences")[1].split("\n## ")[0]  # up to the next one
    return [
        [c.strip() for c in ln.strip("|").split("|")]
        for ln in section.splitlines()
        if ln.startswith("| 900")
    ]


def test_the_summary_pairs_each_policy_with_the_first_by_seed():
    df = _frame()
    exp = load_experiment(EXP)
    text = summarize(df, exp)
    assert "## Paired differences against `greedy_nearest`, seed by seed" in text
    (row,) = _paired_rows(text)
    head = next(ln for ln in text.split("## Paired")[1].splitlines() if ln.startswith("| tasks"))
    cols = [c.strip() for c in head.strip("|").split("|")]
    assert row[:3] == ["900", "random", "4"]
    a = df[df.policy == "greedy_nearest"]["on_time"].to_numpy()
    b = df[df.policy == "random"]["on_time"].to_numpy()
    d, h, _ = stats.paired_diff_ci(a, b)
    hu = stats.diff_ci(a, b)[1]
    expected = (
        f"{stats.fmt_ci(d, h, signed=True)} [{stats.fmt_ci(hu, digits=stats.decimals(d, h))}]"
    )
    assert row[cols.index("on_time")] == expected
    assert expected.startswith("+2.12 ± 0.40 [") and hu > 10  # the seeds' spread, unpaired
    # the pairing is by seed, not by row order
    shuffled = summarize(_frame(order=[7, 0, 5, 2, 4, 1, 6, 3]), exp)
    assert _paired_rows(shuffled) == [row]


def test_a_reference_key_names_the_reference_policy():
    exp = load_experiment({**EXP, "reference": "random"})
    assert reference_label(_frame(), exp) == "random"
    text = summarize(_frame(), exp)
    assert "## Paired differences against `random`" in text
    (row,) = _paired_rows(text)
    assert row[1] == "greedy_nearest" and row[3].startswith("-2.12 ± 0.40")
    assert load_experiment({**EXP, "reference": 1}).reference_index() == 1


@pytest.mark.parametrize("bad", ["nope", 2, -1])
def test_a_bad_reference_is_refused_naming_the_key(bad):
    with pytest.raises(ConfigError) as err:
        load_experiment({**EXP, "reference": bad})
    assert "reference" in str(err.value) and "greedy_nearest, random" in str(err.value)
