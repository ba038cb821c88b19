"""The Fig. 2-4 analogues of paper 1 and the contact / no-contact decomposition figure."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

from baselines.interference_model import (
    InterferenceModel,
)
from learning.interference.fit import _exp_model, _means
from mrta_env.files import atomic_write

# --------------------------------------------------------------------------- figures


def _colors(k: int):
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    return [cmap(x) for x in np.linspace(0.0, 0.9, k)]


def write_figures(
    df: pd.DataFrame,
    model: InterferenceModel,
    directory: str | Path,
    writer: Callable[[Path, Callable[[str], None]], None] | None = None,
) -> list[Path]:
    """Draw the Fig. 2, 3 and 4 analogues as ``interference_fig{2,3,4}.png`` in ``directory``.

    ``writer(path, write)`` places each file (default: write to a temporary name, rename);
    :func:`fit_interference` passes a staging writer so the figures appear all-or-nothing."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    directory = Path(directory)
    writer = writer or atomic_write
    g = _means(df)
    sd = df.groupby(["distance", "n"])["delivered"].std(ddof=1).fillna(0.0)
    dists = sorted(g["distance"].unique())
    colors = _colors(len(dists))
    ticks = int(df["ticks"].iloc[0]) if "ticks" in df.columns else None
    nfine = np.linspace(1, g["n"].max(), 200)
    paths = []

    def save(fig, name):
        path = directory / name

        def write(tmp: str) -> None:
            fig.savefig(tmp, format="png", dpi=130, bbox_inches="tight")

        try:
            writer(path, write)
        finally:
            plt.close(fig)
        paths.append(path)

    # Fig. 2: total transported weight vs N, prediction dashed
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for d, c in zip(dists, colors, strict=True):
        gd = g[g["distance"] == d]
        t = ticks or 1
        ax.errorbar(
            gd["n"],
            gd["capacity"] * t,
            yerr=[sd.get((d, n), 0.0) for n in gd["n"]],
            color=c,
            marker="o",
            ms=4,
            lw=1.6,
            capsize=2,
            label=f"d = {d:g}",
        )
        ax.plot(gd["n"], gd["predicted"] * t, color=c, ls="--", lw=1.0, alpha=0.8)
    ax.plot([], [], color="gray", ls="--", lw=1.0, label="eq. 2, no interference")
    ax.set_xlabel("number of robots N")
    ax.set_ylabel(f"total transported weight in {ticks} ticks" if ticks else "weight delivered")
    ax.set_title("Fig. 2 analogue: weight delivered by N robots serving one object")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2, loc="upper left")
    save(fig, "interference_fig2.png")

    # Fig. 3: 1000 I(N) with the polynomial fit, crosses = data
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for i, (d, c) in enumerate(zip(dists, colors, strict=True)):
        gd = g[g["distance"] == d]
        a, b, gm = model.polynomial.alpha[i], model.polynomial.beta[i], model.polynomial.gamma[i]
        ax.plot(gd["n"], gd["interference_1000"], "x", color=c, ms=7, mew=1.8)
        ax.plot(
            nfine,
            a * nfine**2 + b * nfine + gm,
            color=c,
            lw=1.4,
            label=f"d = {d:g}: {a:.3f}N² {b:+.3f}N {gm:+.3f}",
        )
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("number of robots N")
    ax.set_ylabel("1000 · I(N)  (weight per 1000 ticks)")
    ax.set_title(
        "Fig. 3 analogue: interference I(N) = N × one robot − measured (×), polynomial fit (eq. 4)",
        fontsize=10.5,
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="upper left")
    save(fig, "interference_fig3.png")

    # Fig. 4: group capacity with the exponential fit (eq. 7), N > 1
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for i, (d, c) in enumerate(zip(dists, colors, strict=True)):
        gd = g[g["distance"] == d]
        ax.plot(gd["n"], 1000 * gd["capacity"], "x", color=c, ms=7, mew=1.8)
        if model.exponential is not None:
            coef = np.array(
                [model.exponential.alpha[i], model.exponential.beta[i], model.exponential.gamma[i]]
            )
            nf = nfine[nfine >= 2]
            s1 = float((gd["individual"] / gd["n"]).iloc[0])  # one robot's capacity
            ax.plot(nf, 1000 * _exp_model(coef, nf, s1 * nf), color=c, lw=1.4, label=f"d = {d:g}")
    err = model.source.get("fit", {}).get("exponential", {}).get("max_rel_error")
    ax.set_xlabel("number of robots N")
    ax.set_ylabel("group capacity (weight per 1000 ticks)")
    title = r"Fig. 4 analogue: group capacity (×), exponential fit $\Sigma wc\,(1 - e^{p(N)})$ for N > 1"
    ax.set_title(title, fontsize=10.5)
    if err is not None:
        ax.text(
            0.98,
            0.03,
            f"max relative error {100 * err:.1f} %",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontsize=9,
        )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2, loc="upper left")
    save(fig, "interference_fig4.png")
    return paths


def write_decomposition_figure(real: pd.DataFrame, ghost: pd.DataFrame, path: str | Path) -> Path:
    """Split the measured gap to eq. 2 into task structure and physical interference.

    ``real`` and ``ghost`` come from :func:`measure` on the same grid, ``ghost`` with
    ``overrides=NO_CONTACT_OVERRIDES``. Left: capacity / eq. 2 for both; right: the physical
    interference ``1000 (capacity_ghost − capacity_real)`` per 1000 ticks."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    gr, gg = _means(real), _means(ghost)
    dists = sorted(gr["distance"].unique())
    colors = _colors(len(dists))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for d, c in zip(dists, colors, strict=True):
        r, h = gr[gr["distance"] == d], gg[gg["distance"] == d]
        ax1.plot(r["n"], r["ratio"], color=c, marker="o", ms=4, lw=1.5, label=f"d = {d:g}")
        ax1.plot(h["n"], h["ratio"], color=c, marker="s", ms=3, lw=1.0, ls="--")
        m = r.merge(h, on="n", suffixes=("", "_ghost"))
        ax2.plot(
            m["n"],
            1000 * (m["capacity_ghost"] - m["capacity"]),
            color=c,
            marker="o",
            ms=4,
            lw=1.5,
            label=f"d = {d:g}",
        )
    ax1.plot([], [], color="gray", ls="--", marker="s", ms=3, label="no contact (ghost robots)")
    ax1.axhline(1.0, color="k", lw=0.6)
    ax1.set_xlabel("number of robots N")
    ax1.set_ylabel("measured capacity / eq. 2 prediction")
    ax1.set_title("with contacts (solid) and without (dashed)", fontsize=10)
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=7.5, ncol=2, loc="lower left")
    ax2.axhline(0.0, color="k", lw=0.6)
    ax2.set_xlabel("number of robots N")
    ax2.set_ylabel("1000 · (capacity without − with contacts)")
    ax2.set_title("physical interference alone (weight per 1000 ticks)", fontsize=10)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7.5, loc="upper left")
    fig.suptitle("Where the gap to eq. 2 comes from: task structure vs physical interference")
    path = Path(path)

    def write(tmp: str) -> None:
        fig.savefig(tmp, format="png", dpi=130, bbox_inches="tight")

    try:
        atomic_write(path, write)
    finally:
        plt.close(fig)
    return path
