"""Packaging: the wheel lists every package and ships every file of configs/, the core
install needs no application library, and shipped files resolve through one function.
(.ci/wheel_check.sh builds and installs the real wheel.)"""

from __future__ import annotations

import fnmatch
import subprocess
import sys
from pathlib import Path

import pytest
import tomllib

import mrta.__main__ as entry
from mrta_env import shipped
from mrta_env.config import ConfigError, preset_names

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
SETUPTOOLS = PYPROJECT["tool"]["setuptools"]


def test_every_package_of_the_tree_is_in_the_wheel():
    found = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for top in ("mrta_env", "baselines", "learning", "mrta")
        for p in (ROOT / top).rglob("__init__.py")
    }
    listed = set(SETUPTOOLS["packages"])
    assert found | {"mrta_env.configs"} == listed


def test_every_shipped_file_is_package_data():
    assert SETUPTOOLS["package-dir"]["mrta_env.configs"] == "configs"
    globs = SETUPTOOLS["package-data"]["mrta_env.configs"]
    files = [p.relative_to(ROOT / "configs").as_posix() for p in (ROOT / "configs").rglob("*")]
    files = [f for f in files if (ROOT / "configs" / f).is_file()]
    assert files
    missed = [f for f in files if not any(fnmatch.fnmatch(f, g) for g in globs)]
    assert not missed, f"not shipped in the wheel: {missed}"


def test_shipped_files_resolve_in_one_place():
    assert shipped.is_source_checkout()  # the tests run on the checkout
    assert shipped.CONFIG_DIR == ROOT / "configs"
    assert preset_names() == shipped.shipped_names("scenarios")
    for kind in shipped.KINDS:
        names = shipped.shipped_names(kind)
        assert names, kind
        assert all(shipped.shipped_file(kind, n).is_file() for n in names)
    with pytest.raises(ValueError, match="allowed"):
        shipped.shipped_file("figures", "x")


def test_the_default_model_is_written_where_the_auction_reads_it(monkeypatch):
    from baselines.guerrero_oliver import DEFAULT_MODEL_PATH

    target = shipped.default_output("models", "interference_default", "--out")
    assert target == DEFAULT_MODEL_PATH and target.is_file()
    # an installed wheel: the shipped model is never rewritten, --out is required
    monkeypatch.setattr(shipped, "CONFIG_DIR", Path("/site-packages/mrta_env/configs"))
    assert not shipped.is_source_checkout()
    with pytest.raises(ConfigError) as info:
        shipped.default_output("models", "interference_default", "--out")
    (key, _, why), *_ = info.value.errors
    assert key == "--out" and "required" in why


CLI_ONLY = ("typer", "rich", "tqdm", "pandas", "matplotlib", "imageio")


def test_core_dependencies_hold_no_application_library():
    core = " ".join(PYPROJECT["project"]["dependencies"])
    extras = PYPROJECT["project"]["optional-dependencies"]
    for lib in CLI_ONLY:
        assert lib not in core
        assert any(dep.startswith(lib) for dep in extras["cli"]), lib
    assert "cli" in extras["all"][0]
    assert set(entry.CLI_MODULES) == set(CLI_ONLY)


def test_the_env_and_the_baselines_import_no_application_library():
    code = (
        "import sys, mrta_env, baselines\n"
        "env = mrta_env.parallel_env('deadline', **{'world.ticks': 50})\n"
        "env.reset(seed=0)\n"
        "import baselines.interference_model\n"
        f"print(sorted(m for m in {CLI_ONLY!r} if m in sys.modules))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    ).stdout
    assert out.strip() == "[]"


def test_the_command_names_the_missing_extra(monkeypatch, capsys):
    real = entry.importlib.util.find_spec
    monkeypatch.setattr(
        entry.importlib.util, "find_spec", lambda m: None if m == "rich" else real(m)
    )
    with pytest.raises(SystemExit) as info:
        entry.main()
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "cli" in err and "rich" in err and "pip install" in err
