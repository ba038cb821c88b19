"""Run every snippet of docs/integrations.md whose libraries are installed (skip the others):
the docs' code is what users copy, so it is what the tests run.

The snippets of the libraries that pin versions of their own (RLlib, Tianshou) are files,
docs/snippets/NAME.py, run by .ci/integrations.sh in a venv each; the doc shows each file's text
verbatim, which the tests check here."""

import importlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "integrations.md"
SNIPPETS = ROOT / "docs" / "snippets"
CI_SCRIPT = ROOT / ".ci" / "integrations.sh"
_SNIPPET = re.compile(
    r"<!-- snippet: (?P<name>\w+) \| requires: (?P<requires>[\w., ]+)"
    r"(?: \| file: (?P<file>[\w./]+))? -->\s*```python\n"
    r"(?P<code>.*?)```",
    re.DOTALL,
)


def _snippets() -> dict[str, tuple[list[str], str, str | None]]:
    return {
        m["name"]: ([r.strip() for r in m["requires"].split(",")], m["code"], m["file"])
        for m in _SNIPPET.finditer(DOC.read_text())
    }


def test_the_doc_has_every_stack():
    assert set(_snippets()) == {
        "sb3",
        "maskable_ppo",
        "supersuit_sb3",
        "supersuit_maskable_ppo",
        "torchrl",
        "rllib",
        "tianshou",
        "plain_torch",
    }


def test_the_snippet_files_are_the_docs_code():
    files = {name: file for name, (_, _, file) in _snippets().items() if file}
    assert set(files.values()) == {f"docs/snippets/{p.name}" for p in SNIPPETS.glob("*.py")}, (
        "every docs/snippets file is shown in docs/integrations.md, and only those"
    )
    for name, file in files.items():
        assert _snippets()[name][1] == (ROOT / file).read_text(), (
            f"the {name!r} code block of docs/integrations.md differs from {file}"
        )


def test_ci_runs_every_snippet_file():
    script = CI_SCRIPT.read_text()
    for path in SNIPPETS.glob("*.py"):
        assert re.search(rf"^integration {path.stem} ", script, re.MULTILINE), (
            f"{CI_SCRIPT.name} does not run {path.name}"
        )
    assert re.search(r"^\S* ?bash \.ci/integrations\.sh$", (ROOT / ".ci" / "run").read_text(), re.M)


@pytest.mark.parametrize("name", sorted(_snippets()))
def test_snippet_runs(name):
    requires, code, file = _snippets()[name]
    for module in requires:
        try:
            importlib.import_module(module)
        except ImportError as exc:  # not installed, or a dependency of it is missing
            pytest.skip(f"{module} cannot be imported: {exc}")
    namespace: dict = {"__name__": f"integrations_{name}"}
    exec(compile(code, file or f"{DOC.name}:{name}", "exec"), namespace)
