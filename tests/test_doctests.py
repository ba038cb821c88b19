"""The ``>>>`` examples of every module that carries them, and the README's Python snippet.

The module list is checked against the tree (a module that gains examples must be added here);
examples marked ``+SKIP`` are the ones that run experiments or training and are not run.
"""

import contextlib
import doctest
import importlib
import io
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: every module of the four packages whose docstrings hold ``>>>`` examples
MODULES = [
    "mrta_env",
    "mrta_env.actions",
    "mrta_env.config",
    "mrta_env.files",
    "mrta_env.gymnasium_vector",
    "mrta_env.json_input",
    "mrta_env.render",
    "mrta_env.seed_sets",
    "mrta_env.spacing",
    "mrta_env.stats",
    "mrta_env.streams",
    "mrta_env.vector_env",
    "mrta_env.versions",
    "baselines.diversity",
    "baselines.diagnosis",
    "baselines.rollout",
    "learning.curves",
    "learning.modes",
    "learning.randomize",
    "learning.throughput",
    "learning.vec_env",
    "mrta.bench",
    "mrta.compare",
]

#: modules whose examples need an optional extra
NEEDS = {
    "learning.curves": "stable_baselines3",
    "learning.modes": "stable_baselines3",
    "learning.throughput": "stable_baselines3",
    "learning.vec_env": "stable_baselines3",
}


def _modules_with_examples() -> set[str]:
    found = set()
    for package in ("mrta_env", "baselines", "learning", "mrta"):
        for path in (ROOT / package).rglob("*.py"):
            if ">>>" in path.read_text(encoding="utf-8"):
                parts = list(path.relative_to(ROOT).with_suffix("").parts)
                if parts[-1] == "__init__":
                    parts.pop()
                found.add(".".join(parts))
    return found


def test_the_list_holds_every_module_with_examples():
    assert _modules_with_examples() == set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_module_examples_pass(name):
    if name in NEEDS:
        pytest.importorskip(NEEDS[name])
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0


def _readme_snippet() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Use it", 1)[1]
    match = re.search(r"```python\n(.*?)```", section, re.S)
    assert match, "no ```python block under '## Use it' in README.md"
    return match.group(1)


def test_readme_snippet_runs_and_prints_the_deadline_met_rate():
    code = _readme_snippet()
    overrides = '**{"tasks.deadline": 900}'
    assert overrides in code, "the snippet's overrides changed: update this test"
    # the same snippet on a short episode
    code = code.replace(overrides, '**{"tasks.deadline": 900, "world.ticks": 1200}')
    out = io.StringIO()
    namespace: dict = {}
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["env"].agents == []
    assert namespace["env"].unwrapped.world.tick == 1200
    rate = float(out.getvalue().strip())
    assert 0.0 <= rate <= 1.0
    assert rate == namespace["env"].unwrapped.metrics()["deadline_met_rate"]
