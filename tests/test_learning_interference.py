"""learning.interference: the fits recover known models, measure() is consistent with eq. 2
and with a hand-run episode, and fit_interference writes a model all-or-nothing."""

import os

import numpy as np
import pandas as pd
import pytest

import mrta_env
from baselines.interference_model import PAPER_TABLE1, load_model, save_model
from learning import interference as li

DISTS = (150.0, 250.0, 350.0)
NS = tuple(range(1, 9))


def wc(d: float) -> float:
    return 2 * 3 / (2 * (2 * 3 + d))  # eq. 2 with C = 2, V = 3, by hand


def synthetic(capacity_of) -> pd.DataFrame:
    """Three seeds per (n, d) whose noise (+e, 0, -e) cancels in the seed mean."""
    rows = []
    for d in DISTS:
        for n in NS:
            pred = n * wc(d)
            cap = capacity_of(n, d, pred)
            for seed, e in zip((0, 1, 2), (1e-4, 0.0, -1e-4), strict=True):
                rows.append({"n": n, "distance": d, "seed": seed, "ticks": 40000,
                             "delivered": (cap + e) * 40000, "capacity": cap + e,
                             "predicted": pred})  # fmt: skip
    return pd.DataFrame(rows)


# I(1) = α + β + γ = 0: one robot delivers exactly eq. 2, so N x one robot = Σ wc
POLY = {150.0: (0.9, -3.0, 2.1), 250.0: (0.5, -1.0, 0.5), 350.0: (0.2, 0.4, -0.6)}


def test_fit_recovers_a_known_quadratic_per_distance():
    def cap(n, d, pred):
        a, b, g = POLY[d]
        return pred - (a * n * n + b * n + g) / 1000.0

    model = li.fit(synthetic(cap))
    assert model.polynomial.distances == list(DISTS)
    for i, d in enumerate(DISTS):
        got = (model.polynomial.alpha[i], model.polynomial.beta[i], model.polynomial.gamma[i])
        np.testing.assert_allclose(got, POLY[d], rtol=0, atol=1e-8)
    stats = model.source["fit"]["polynomial"]["per_distance"]
    assert all(s["rmse"] < 1e-8 and s["r2"] > 0.999999 for s in stats)
    # the model's own I(N) (per tick) agrees with the generating polynomial
    a, b, g = POLY[250.0]
    assert model.interference(5, 250.0) == pytest.approx((a * 25 + b * 5 + g) / 1000, abs=1e-11)


P_EXP = {150.0: (-0.02, 0.35, -4.0), 250.0: (-0.03, 0.5, -5.0), 350.0: (-0.01, 0.2, -4.5)}


def test_exponential_fit_recovers_a_known_p():
    def cap(n, d, pred):
        a, b, g = P_EXP[d]
        return pred if n == 1 else pred * (1 - np.exp(a * n * n + b * n + g))

    model = li.fit(synthetic(cap))
    assert model.exponential is not None
    for i, d in enumerate(DISTS):
        e = model.exponential
        np.testing.assert_allclose((e.alpha[i], e.beta[i], e.gamma[i]), P_EXP[d], atol=1e-6)
    assert model.source["fit"]["exponential"]["max_rel_error"] < 1e-8
    a, b, g = P_EXP[350.0]
    assert model.exponential_factor(4, 350.0) == pytest.approx(1 - np.exp(a * 16 + b * 4 + g))


def test_interference_is_fitted_against_n_times_the_measured_single_robot():
    # one robot beats eq. 2 by 10 %; groups lose 1000 I(N) = 0.3 N^2 + 0.5 N - 0.8 against
    # N x that robot: the fit must find that polynomial, not one biased by the 10 %
    a, b, g = 0.3, 0.5, -0.8

    def cap(n, d, pred):
        return 1.1 * pred - (a * n * n + b * n + g) / 1000.0

    model = li.fit(synthetic(cap))
    for i in range(len(DISTS)):
        got = (model.polynomial.alpha[i], model.polynomial.beta[i], model.polynomial.gamma[i])
        np.testing.assert_allclose(got, (a, b, g), atol=1e-8)
    assert model.interference(1, 250.0) == pytest.approx(0.0, abs=1e-12)


def test_exponential_fit_on_the_capacity_handles_robots_that_beat_eq2():
    # ratios above 1 at N = 2, 3 make log(1 - ratio) undefined there; the capacity fit still
    # works and reports its (non-zero) error honestly
    n = np.arange(2, 9, dtype=float)
    pred = n * wc(150.0)
    ratio = np.array([1.05, 1.02, 0.97, 0.93, 0.90, 0.86, 0.83])
    r = li.fit_exponential(n, ratio * pred, pred)
    assert r["method"] in ("capacity", "minimax")
    assert r["points_with_ratio_ge_1"] == 2
    assert all(np.isfinite([r["alpha"], r["beta"], r["gamma"]]))
    assert 0.04 < r["max_rel_error"] < 0.1  # eq. 7 cannot exceed Σ wc: >= 1 - 1/1.05 at N = 2


def test_distance_model_picks_the_generating_form():
    d = np.array([138, 184, 247, 282, 329, 359, 399], float)
    table = {"alpha": 500 * d**-1.3, "beta": 5 * np.exp(-0.01 * d), "gamma": 0.3 - 0.002 * d}
    dm = li.fit_distance_model(d, table)
    assert dm["alpha"]["best"] == "power"
    assert dm["alpha"]["forms"]["power"]["b"] == pytest.approx(-1.3, rel=1e-6)
    assert dm["beta"]["best"] == "exponential"
    assert dm["beta"]["forms"]["exponential"]["b"] == pytest.approx(-0.01, rel=1e-6)
    assert dm["gamma"]["best"] == "linear"
    assert dm["gamma"]["forms"]["linear"]["b"] == pytest.approx(-0.002, rel=1e-6)


def test_measure_tiny_grid_is_consistent_with_eq2_and_a_hand_run_episode():
    df = li.measure(ns=(1, 3), distances=(200,), seeds=(0,), ticks=3000, workers=1, progress=False)
    assert list(df.columns) == li.COLUMNS
    assert list(df["n"]) == [1, 3] and set(df["distance"]) == {200.0} and set(df["ticks"]) == {3000}
    cfg = mrta_env.config.load_scenario("interference")
    w, r = cfg.world, cfg.robots[0].radius
    # eq. 2 on the distance driven between loading and unloading (the two stops taken off)
    driven = 200 - (w.depot.radius + r + w.reach) - (cfg.tasks.size + r + w.reach)
    for _, row in df.iterrows():
        by_hand = row["n"] * 6 / (2 * (6 + driven))
        assert row["predicted"] == pytest.approx(by_hand, rel=1e-12)
        assert row["predicted_delivered"] == pytest.approx(by_hand * 3000, rel=1e-12)
        assert row["capacity"] == pytest.approx(row["delivered"] / 3000, rel=1e-12)
        assert row["interference"] == pytest.approx(by_hand - row["delivered"] / 3000, abs=1e-15)
        assert row["interference_1000"] == pytest.approx(1000 * row["interference"], rel=1e-12)
        assert row["ratio"] == pytest.approx(row["capacity"] / by_hand, rel=1e-12)
        assert row["delivered"] > 0 and row["delivered"] == int(row["delivered"])
    # the same episode run by hand, every robot always serving the one object
    env = mrta_env.parallel_env(
        "interference", **{"robots.0.count": 3, "tasks.spawn.distance": 200, "world.ticks": 3000}
    )
    env.reset(seed=0)
    while env.agents:
        env.step({a: 1 for a in env.agents})
    assert df["delivered"].iloc[1] == env.unwrapped.metrics()["weight_delivered"]


def test_measure_in_a_process_pool_matches_in_process():
    kw = dict(ns=(2, 1), distances=(300, 150), seeds=(1,), ticks=800, progress=False)
    one = li.measure(workers=1, **kw)
    two = li.measure(workers=2, **kw)
    pd.testing.assert_frame_equal(one, two)
    assert list(zip(one["n"], one["distance"], strict=True)) == [
        (1, 150.0), (1, 300.0), (2, 150.0), (2, 300.0)
    ]  # fmt: skip


def test_measure_refuses_a_bad_grid():
    with pytest.raises(ValueError, match="ns"):
        li.measure(ns=(0, 1), distances=(200,), seeds=(0,), ticks=10, workers=1, progress=False)
    with pytest.raises(ValueError, match="distances"):
        li.measure(ns=(1,), distances=(-5,), seeds=(0,), ticks=10, workers=1, progress=False)


TINY = dict(ns=(1, 2, 3, 4), distances=(150, 250, 350), seeds=(0,), ticks=1500, workers=1)


def test_fit_interference_writes_a_model_that_reads_back_equal(tmp_path):
    out = tmp_path / "models" / "m.yaml"
    figs = tmp_path / "figs"
    table = tmp_path / "m.csv"
    model = li.fit_interference(out, figures_dir=figs, table_path=table, progress=False, **TINY)
    assert load_model(out) == model
    assert {p.name for p in tmp_path.iterdir()} == {"models", "figs", "m.csv"}
    assert os.listdir(out.parent) == ["m.yaml"]  # no temporary file left beside it
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # readable like any file, not 0600
    src = model.source
    assert src["scenario"] == "interference" and src["seeds"] == [0] and src["ticks"] == 1500
    assert src["command"] == (
        f"mrta fit-interference --out {out} --ns 1-4 --distances 150,250,350 --seeds 0 "
        f"--ticks 1500 --workers 1 --figures-dir {figs} --table {table}"
    )
    assert len(src["date"]) == 10 and "distance_model" in src and "measurements" in src
    assert model.polynomial.distances == [150.0, 250.0, 350.0]
    df = pd.read_csv(table)
    assert list(df.columns) == li.COLUMNS and len(df) == 12
    assert sorted(p.name for p in figs.iterdir()) == [
        "interference_fig2.png", "interference_fig3.png", "interference_fig4.png"
    ]  # fmt: skip
    assert all((figs / p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in os.listdir(figs))
    # the seed means stored in the model are the CSV's, and refitting them gives the same model
    means = li.measurements_frame(load_model(out))
    np.testing.assert_allclose(
        means["delivered"], df.groupby(["n", "distance"])["delivered"].mean().to_numpy()
    )
    refit = li.fit(means)
    np.testing.assert_allclose(refit.polynomial.alpha, model.polynomial.alpha, rtol=1e-9)
    assert li.markdown_report(None, model) == li.markdown_report(df, model)


@pytest.mark.parametrize("failure", ["rename", "writer"])
def test_fit_interference_leaves_nothing_half_written_on_failure(tmp_path, monkeypatch, failure):
    out = tmp_path / "m.yaml"
    save_model(PAPER_TABLE1, out)  # an older model must survive untouched
    before = out.read_text()
    figs = tmp_path / "figs"
    table = tmp_path / "m.csv"

    def boom(*args, **kwargs):
        raise OSError("disk full")

    if failure == "rename":  # the real writer writes its temporary file, the rename fails
        monkeypatch.setattr(os, "replace", boom)
    else:
        monkeypatch.setattr(li.pipeline, "save_model", boom)
    with pytest.raises(OSError, match="disk full"):
        li.fit_interference(out, figures_dir=figs, table_path=table, progress=False, **TINY)
    monkeypatch.undo()
    assert out.read_text() == before
    assert {p.name for p in tmp_path.iterdir()} - {"figs"} == {"m.yaml"}  # no CSV, no temp file
    assert not figs.exists() or list(figs.iterdir()) == []  # no figure, no temp file


def test_cli_helpers():
    assert li.parse_int_list("1-8") == list(range(1, 9))
    assert li.parse_int_list("0, 2,5-6") == [0, 2, 5, 6]
    with pytest.raises(ValueError, match="expected integers"):
        li.parse_int_list("a-b")
    assert li.command_line() == (
        "mrta fit-interference --out configs/models/interference_default.yaml --ns 1-8 "
        "--distances 138,184,247,282,329,359,399 --seeds 0-2 --ticks 40000 --workers 2"
    )
