"""Run every snippet of docs/integrations.md whose libraries are installed (skip the others):
the docs' code is what users copy, so it is what the tests run."""

import importlib
import re
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[1] / "docs" / "integrations.md"
_SNIPPET = re.compile(
    r"<!-- snippet: (?P<name>\w+) \| requires: (?P<requires>[\w., ]+) -->\s*```python\n"
    r"(?P<code>.*?)```",
    re.DOTALL,
)


def _snippets() -> dict[str, tuple[list[str], str]]:
    return {
        m["name"]: ([r.strip() for r in m["requires"].split(",")], m["code"])
        for m in _SNIPPET.finditer(DOC.read_text())
    }


def test_the_doc_has_every_stack():
    assert set(_snippets()) == {"sb3", "maskable_ppo", "torchrl", "rllib", "plain_torch"}


@pytest.mark.parametrize("name", sorted(_snippets()))
def test_snippet_runs(name):
    requires, code = _snippets()[name]
    for module in requires:
        try:
            importlib.import_module(module)
        except ImportError as exc:  # not installed, or a dependency of it is missing
            pytest.skip(f"{module} cannot be imported: {exc}")
    namespace: dict = {"__name__": f"integrations_{name}"}
    exec(compile(code, f"{DOC.name}:{name}", "exec"), namespace)
