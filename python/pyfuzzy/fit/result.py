"""``FitResult``: fitted tables, what the samples reached, and the comparison with Table 2."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from .._native import Engine, FuzzyController, PaperFis

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

__all__ = ["FitResult", "compare_tables"]

E_LABELS = ["BN", "SN", "Z", "SP", "BP"]
D_LABELS = ["FL", "L", "CL", "CR", "R", "FR"]


def compare_tables(
    fitted: Any, reference: Any, mask: Any = None, zero_tol: float = 1e-9
) -> dict[str, Any]:
    """How close a fitted (5, 6) table is to a reference (both in the same unit, or both
    dimensionless; the comparison is scale-free): over the cells of ``mask`` (default all),
    ``sign_agreement`` (fraction of the reference's non-zero cells whose fitted value has
    the same sign), ``sign_cells`` (5, 6: +1 agree, -1 disagree, 0 not compared),
    ``correlation`` (Pearson over the cells) and ``cells`` compared."""
    f = np.asarray(fitted, dtype=np.float64).reshape(5, 6)
    r = np.asarray(reference, dtype=np.float64).reshape(5, 6)
    m = np.ones((5, 6), dtype=bool) if mask is None else np.asarray(mask, dtype=bool).reshape(5, 6)
    nz = m & (np.abs(r) > zero_tol)
    agree = np.sign(f) == np.sign(r)
    sign_cells = np.where(nz, np.where(agree, 1, -1), 0)
    n = int(nz.sum())
    corr = float("nan")
    if m.sum() >= 2:
        a, b = f[m], r[m]
        if a.std() > 0 and b.std() > 0:
            corr = float(np.corrcoef(a, b)[0, 1])
    return {
        "sign_agreement": float(agree[nz].mean()) if n else float("nan"),
        "sign_cells": sign_cells,
        "correlation": corr,
        "cells": int(m.sum()),
    }


@dataclass
class FitResult:
    """What :func:`pyfuzzy.fit_rule_base` returns.

    * ``tables`` (2, 5, 6), N m: per joint the torque each rule commands (``K`` times the
      consequent); rows BN..BP of ``e_f``, columns FL..FR of ``d``.
    * ``consequents`` (2, 5, 6): the dimensionless tables the controller runs (``tables / K``).
    * ``visited`` (2, 5, 6) bool: the cells some sample fired (the others are the prior's);
      ``mass`` the summed firing strength per cell.
    * ``residuals``: per joint the label minus the fitted prediction per sample (N m);
      ``rms`` (2,) their RMS.
    * ``controller``: a FuzzyController running the fitted tables (the scene arm is not
      known here: the paper's; use ``config`` in scenarios); ``config``: that controller as
      a ``[controller]`` dict; ``gains``: the student's gains.
    * ``skipped``: (scene name, error) of the runs the teacher could not make.
    * ``rounds``: per fitting round (0 = the teacher's runs, then DAgger) the sample counts,
      RMS residuals and how many runs reached their goal.
    """

    tables: FloatArray
    visited: BoolArray
    mass: FloatArray
    residuals: list[FloatArray]
    gains: dict[str, Any]
    config: dict[str, Any]
    rounds: list[dict[str, Any]] = field(default_factory=list)
    antisymmetric: bool = False
    skipped: list[tuple[str, str]] = field(default_factory=list)

    @property
    def consequents(self) -> FloatArray:
        return np.asarray(self.config["table"], dtype=np.float64)

    @property
    def rms(self) -> FloatArray:
        return np.array([np.sqrt(np.mean(r**2)) if r.size else np.nan for r in self.residuals])

    @property
    def unvisited(self) -> list[list[tuple[str, str]]]:
        """Per joint the (e label, d label) of the cells no sample fired."""
        return [
            [(E_LABELS[i], D_LABELS[j]) for i, j in np.argwhere(~self.visited[k])]
            for k in range(2)
        ]

    @property
    def controller(self) -> FuzzyController:
        cfg = {k: v for k, v in self.config.items() if k != "kind"}
        return FuzzyController(**cfg)

    def engines(self) -> list[Engine]:
        """Per joint the fitted rule base as a general ``Engine`` (FLL / FIS text, code
        export: ``Engine.to_fll``, ``to_fis``, ``export_rust``, ``export_c``)."""
        out = []
        for j in range(2):
            E, Dm, Df = (np.broadcast_to(np.asarray(self.gains[k], dtype=float), (2,))[j] for k in ("E", "Dm", "Df"))
            out.append(Engine.paper(float(E), float(Dm), float(Df), table=self.consequents[j]))
        return out

    def rule_bases(self) -> list[PaperFis]:
        return list(self.controller.rule_bases)

    def compare(self, reference: Any = None, visited_only: bool = True) -> list[dict[str, Any]]:
        """Per joint :func:`compare_tables` of the consequents against ``reference``
        (dimensionless, (5, 6) or (2, 5, 6); default Table 2), over the visited cells."""
        from .rule_base import TABLE_2

        ref = np.broadcast_to(np.asarray(TABLE_2 if reference is None else reference, dtype=float), (2, 5, 6))
        return [
            compare_tables(self.consequents[j], ref[j], self.visited[j] if visited_only else None)
            for j in range(2)
        ]

    def plot(self, path: str | os.PathLike[str] | None = None, title: str | None = None) -> Any:
        """Side-by-side heat maps per joint: the fitted consequents and Table 2 (same colour
        scale per joint; unvisited cells hatched, values printed). Saved to ``path`` when
        given; returns the matplotlib Figure."""
        import matplotlib

        if path is not None:
            matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        from .rule_base import TABLE_2

        fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), constrained_layout=True)
        cmp = self.compare()
        for j in range(2):
            fitted = self.consequents[j]
            vmax = float(max(np.abs(fitted).max(), np.abs(TABLE_2).max(), 1e-9))
            for col, (tab, name) in enumerate(((fitted, "fitted"), (TABLE_2, "Table 2"))):
                ax = axes[j, col]
                im = ax.imshow(tab, cmap="coolwarm", vmin=-vmax, vmax=vmax)
                for (r, c), v in np.ndenumerate(tab):
                    ax.text(c, r, f"{v:.2f}", ha="center", va="center", fontsize=8)
                    if col == 0 and not self.visited[j][r, c]:
                        ax.add_patch(
                            matplotlib.patches.Rectangle(
                                (c - 0.5, r - 0.5), 1, 1, fill=False, hatch="//", lw=0
                            )
                        )
                ax.set_xticks(range(6), D_LABELS)
                ax.set_yticks(range(5), E_LABELS)
                ax.set_xlabel("d")
                ax.set_ylabel("e_f = q - q_d")
                extra = ""
                if col == 0:
                    c = cmp[j]
                    extra = f"\nsign agreement {c['sign_agreement']:.2f}, r = {c['correlation']:.2f}"
                ax.set_title(f"joint {j + 1}: {name} (consequent){extra}", fontsize=9)
            fig.colorbar(im, ax=axes[j, :].tolist(), shrink=0.8)
        if title:
            fig.suptitle(title)
        if path is not None:
            fig.savefig(path, dpi=120)
        return fig

    def summary(self) -> dict[str, Any]:
        """A JSON-friendly summary: consequents, visited cells, RMS, comparison with Table 2."""
        return {
            "consequents": self.consequents.tolist(),
            "tables_Nm": self.tables.tolist(),
            "visited": self.visited.tolist(),
            "unvisited": self.unvisited,
            "rms_Nm": self.rms.tolist(),
            "rounds": self.rounds,
            "antisymmetric": self.antisymmetric,
            "skipped": self.skipped,
            "vs_table2": [
                {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in c.items()}
                for c in self.compare()
            ],
        }
