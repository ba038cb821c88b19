"""``mrta bench`` item 7 (the torchrl backend): registered in ``mrta.bench.ITEMS``, skipped
with the reason when torchrl is missing (never counted as met), and its report rows."""

from __future__ import annotations

import sys

import mrta.bench as bench
from mrta.bench import torchrl as item


def test_the_item_is_registered_and_skips_without_torchrl(monkeypatch):
    assert item in bench.ITEMS and bench.ITEM_NAMES["torchrl"] == item.TITLE
    monkeypatch.setitem(sys.modules, "torchrl", None)  # import torchrl raises ImportError
    r = item.run(quick=True, progress=False)
    assert r["meets_target"] is None and "torchrl is not installed" in r["note"]
    met, skipped = bench.overall(["torchrl"], {"torchrl": r})
    assert met is None and "torchrl" in skipped
    assert item.report_rows(r, True) == []


def test_report_rows_judge_both_targets():
    rows = [
        {"what": "collect", "collection": "local", "workers": 1, "frames_per_s": 200.0,
         "ratio_to_raw": 0.5},
        {"what": "collect", "collection": "local", "workers": 2, "frames_per_s": 360.0,
         "ratio_to_raw": 0.9},
        {"what": "collect", "collection": "ray", "workers": 2, "skipped": "ray is not installed"},
    ]  # fmt: skip
    r = {"raw_env_steps_per_s": 400.0, "rows": rows, "scaling_1_to_2": 0.9,
         "training_ratio": 0.45, "meets_scaling": True, "meets_training": False}  # fmt: skip
    out = "\n".join(item.report_rows(r, quick=False))
    assert "| 0.90 | ≥ 0.8 | yes |" in out and "| 0.45 | ≥ 0.5 | **no** |" in out
    assert "skipped (ray is not installed)" in out
