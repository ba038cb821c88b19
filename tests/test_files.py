"""``mrta_env.files``: atomic and staged writes, leftover temporary files, output checks."""

from __future__ import annotations

from pathlib import Path

import pytest

from mrta_env.files import (
    OutputError,
    StagedWrites,
    atomic_write,
    atomic_write_text,
    check_output_path,
    remove_temp_files,
)


def test_a_failed_atomic_write_keeps_the_old_file_and_leaves_no_temp(tmp_path):
    path = tmp_path / "model.yaml"
    atomic_write_text(path, "old")

    def broken(tmp: str) -> None:
        Path(tmp).write_text("half")
        raise OSError(27, "File too large")

    with pytest.raises(OSError, match="File too large"):
        atomic_write(path, broken)
    assert path.read_text() == "old" and sorted(tmp_path.iterdir()) == [path]


def test_staged_writes_are_all_or_nothing(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "sub" / "b.png"
    with pytest.raises(RuntimeError), StagedWrites() as stage:
        stage(a, lambda tmp: Path(tmp).write_text("a"))
        raise RuntimeError("the second file failed")
    assert list(tmp_path.rglob("*")) == []
    with StagedWrites() as stage:
        stage(a, lambda tmp: Path(tmp).write_text("a"))
        stage(b, lambda tmp: Path(tmp).write_text("b"))
        assert not a.exists() and not b.exists()  # nothing in place before the commit
    assert a.read_text() == "a" and b.read_text() == "b"


def test_remove_temp_files_takes_only_the_writers_leftovers(tmp_path):
    left = tmp_path / ".lateness.png.tmp-ab12cd_9.png"
    keep = [tmp_path / ".hidden", tmp_path / "figure.png", tmp_path / ".x.tmp-short.png"]
    for p in [left, *keep]:
        p.write_text("x")
    assert remove_temp_files(tmp_path) == [left]
    assert sorted(tmp_path.iterdir()) == sorted(keep)
    assert remove_temp_files(tmp_path / "missing") == []


def test_check_output_path(tmp_path):
    (tmp_path / "file").write_text("x")
    assert check_output_path(tmp_path / "new" / "deeper" / "m.yaml", suffixes=(".yaml",))
    assert check_output_path(tmp_path / "run", kind="folder") == tmp_path / "run"
    with pytest.raises(OutputError, match="--out .*: is a folder"):
        check_output_path(tmp_path)
    with pytest.raises(OutputError, match="must end in .yaml"):
        check_output_path(tmp_path / "m.txt", suffixes=(".yaml",))
    with pytest.raises(OutputError, match="is not a folder"):
        check_output_path(tmp_path / "file" / "m.yaml")
    with pytest.raises(OutputError, match="--table .*exists and is not a folder"):
        check_output_path(tmp_path / "file", "--table", kind="folder")
    with pytest.raises(OutputError, match="not a regular file"):
        check_output_path("/dev/null")
