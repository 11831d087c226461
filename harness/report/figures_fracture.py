"""Figs. 9, 11, 12 and A1 as the paper draws them, from a fracture table (harness/studies/fracture.py
makes the tables): eps_f in % on a log axis, psi in %, one colour per vbar0, the brittle and
elastic limits at the ends, the rigid lines labelled with their v0, the paper's values marked."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..studies.fracture import A1_KB_BAR, EPS_F, RIGID_REF_V0, VBAR0, v0_of
from ..model.measured_limits import plastic_psi_biased_at
from ..model.params import BONDED_DT_OVER_TE
from ..model.specs import READING_DEFAULTS
from ..run.codes import CONNECTOR_NAMES, NAMES
from ..io import save_figure


def who(df: pd.DataFrame) -> pd.Series:
    """the series of each row: its code, "lammps plugin" for the plugin's elastic connectors
    (bpm/rotational is LAMMPS' elastic and brittle default; the plugin its only plastic one)"""
    plug = (df.code == "lammps") & (df.connector == "plugin") & (df.failure != "plastic")
    return df.code.where(~plug, "lammps plugin")


def reading_of(df: pd.DataFrame) -> dict:
    """the non-default readings of a figure's plastic rows (a table from before the readings
    had their columns: the defaults)"""
    out = {}
    pl = df[df.failure == "plastic"]
    for col, default in READING_DEFAULTS.items():
        vals = set(pl[col].dropna()) - {""} if col in pl else set()
        if len(vals) > 1:
            raise ValueError(f"a figure's table mixes readings: {col} = {sorted(vals)}")
        if vals and vals != {default}:
            out[col] = vals.pop()
    return out


PLASTIC_NAME = {"yade": CONNECTOR_NAMES["yade"], "lammps": CONNECTOR_NAMES["plugin"]}   # plastic
# the legend's words for a psi drawn open: biased by its step (measured_limits.
# plastic_psi_biased_at; results/experiments/step_gap)
LATE_FAILURES = {"yade": "open: YADE's psi, with the failures its moment law adds after the "
                         "impact (biased up; experiments/step_gap)"}


def _rigid_codes(r: pd.DataFrame) -> str:
    """the codes a rigid line is the mean of (those that ran)"""
    return ", ".join(NAMES.get(c, c) for c in sorted(set(r.code)))


def plot_eps_f(df: pd.DataFrame, shape: str, quantity: str, path: str, title: str) -> None:
    """I_T/I0 and psi (or (I_T^z - I_T^y)/I0) against eps_f as the paper draws them: eps_f in %
    on a log axis, psi in %, one colour per vbar0, the brittle and elastic limits at the ends,
    the rigid line of each vbar0 labelled with its v0 and the paper's rigid reference at
    100 m/s, the paper's stated values marked"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..model import paper
    ok = df[(df.status == "ok") & (df.grain.str.startswith(shape))]
    ok = ok.assign(who=who(ok), seed=ok["seed"].fillna(1) if "seed" in ok else 1)
    spread, ok = ok[ok.seed != 1], ok[ok.seed == 1]     # the curves are packing 1's
    panels = [quantity] + (["psi"] if quantity == "IT_over_I0" else [])
    fig, axes = plt.subplots(1, len(panels), figsize=(5.6 * len(panels), 5.4), squeeze=False)
    rd = reading_of(ok)
    colours = dict(zip(VBAR0, ("tab:blue", "tab:orange", "tab:red")))
    pct = 100.0                                  # eps_f and psi in %
    lo, hi = pct * min(EPS_F) / 3, pct * max(EPS_F) * 3
    for ax, q in zip(axes[0], panels):
        f = pct if q == "psi" else 1.0
        for vb, v0 in ((vb, v0_of(shape, vb, {"bond_failure": "plastic", **rd})) for vb in VBAR0):
            col = colours[vb]
            at = ok[np.isclose(ok.v0, v0)]
            for code, mk, ls in (("yade", "o", "-"), ("lammps", "D", "--")):
                pl = at[(at.failure == "plastic") & (at.code == code)].sort_values("eps_f")
                if len(pl):
                    # YADE's psi: open, it holds the failures its moment law adds after the
                    # impact (results/experiments/step_gap); its I_T/I0 is a result
                    late = q == "psi" and all(plastic_psi_biased_at(code, x)
                                              for x in pl.dt_over_te)
                    ax.plot(pct * pl.eps_f, f * pl[q], mk + ls, color=col, ms=5,
                            mfc="none" if late else col,
                            label=f"vbar0 = {vb:g} ({v0:.1f} m/s), {PLASTIC_NAME[code]} plastic")
                    if late:
                        ax.plot([], [], mk, color="0.35", mfc="none", ms=5,
                                label=LATE_FAILURES[code])
            for code, mk in (("yade", "s"), ("lammps", "^"), ("lammps plugin", "<"),
                             ("liggghts", "v")):
                for fail, x in (("brittle", lo), ("elastic", hi)):
                    d = at[(at.failure == fail) & (at.who == code)]
                    if len(d):
                        # one legend entry per code: the two limits differ by their side
                        ax.plot([x] * len(d), f * d[q], mk, color=col, mfc="none", ms=8,
                                label=f"{code} limits: brittle (left), elastic (right)")
            sp = spread[np.isclose(spread.v0, v0) & (spread.failure == "plastic")]
            for code, g in sp.groupby("code"):     # x the plugin's, + YADE's
                ax.plot(pct * g.eps_f, f * g[q], "+" if code == "yade" else "x", color=col,
                        ms=7, label=f"{PLASTIC_NAME[code]} plastic, packings 2 and 3 "
                                    "(seed spread)")
            r = at[at.failure == "rigid"]
            if q != "psi" and len(r):
                ax.axhline(r[q].mean(), color=col, ls=":", lw=1,
                           label=f"rigid grains at {v0:.1f} m/s ({_rigid_codes(r)})")
        r = ok[(ok.failure == "rigid") & np.isclose(ok.v0, RIGID_REF_V0)]
        if q != "psi" and len(r):   # the paper's own rigid line
            ax.axhline(r[q].mean(), color="k", ls="-.", lw=1,
                       label=f"rigid grains at {RIGID_REF_V0:g} m/s, the paper's reference "
                             f"({_rigid_codes(r)})")
        for sh, qq, vb, e, v, what in paper.FRACTURE_MARKS:
            if sh == shape and qq == q:
                ax.plot(pct * e, f * v, "*", color=colours.get(vb, "k"), mec="k", ms=14,
                        label=what)
        ax.set_xscale("log")
        ax.set_xlim(lo / 1.5, hi * 1.5)
        if q == "psi":   # the paper's 0-100% (a curve all at 0 is then read as 0, not noise)
            ax.set_ylim(-4, 104)
        ax.set_xlabel("eps_f (%)   (brittle limit left, elastic right)")
        ax.set_ylabel({"IT_over_I0": "I_T / I_0", "psi": "psi (%)",
                       "IT_z_minus_y_over_I0": "(I_T^z - I_T^y) / I_0"}[q])
        ax.grid(alpha=0.3, which="both")
        notes = paper.FRACTURE_STATEMENTS.get((shape, q), ())
        if notes:   # the paper's trends, under the panel
            ax.text(0.0, -0.17, "\n".join(notes), transform=ax.transAxes, fontsize=6.5,
                    va="top", color="0.25")
    handles = {}
    for ax in axes[0]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    ncol = 3 if len(panels) > 1 else 2
    rows = -(-len(handles) // ncol)
    legend_h = 0.15 + 0.13 * rows                 # inches: below the panels, never over data
    width = 5.6 * len(panels) if len(panels) > 1 else 7.2
    fig.set_size_inches(width, 4.6 + legend_h)
    fig.legend(handles.values(), handles.keys(), fontsize=6.5, loc="lower center",
               ncol=ncol, frameon=False)
    n = ok.n_grains.dropna()
    sep = "\n" if len(panels) == 1 else " "     # one panel: the title on two lines
    if rd:   # a reading other than the figures' default, named in the title
        title += " under " + ", ".join(f"{k} = {v}" for k, v in rd.items())
    fig.suptitle(f"{title} ({ok.scale.iloc[0] if len(ok) else ''} scale,{sep}"
                 f"{int(n.iloc[0]) if len(n) else 0} grains, 45 deg, mu_T = 1, dt = t_e/"
                 f"{1 / BONDED_DT_OVER_TE:.0f}; the paper's statements below)", fontsize=9)
    fig.tight_layout(rect=(0, (legend_h + 0.35) / (4.6 + legend_h), 1, 1))
    save_figure(fig, path, dpi=130)
    plt.close(fig)


def plot_a1(df: pd.DataFrame, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = df[df.status == "ok"]
    ok = ok.assign(who=who(ok))
    fig, ax = plt.subplots(figsize=(7.6, 4.2))
    for kb, col in zip(A1_KB_BAR, ("tab:blue", "tab:green", "tab:red")):
        for code, mk, ls in (("yade", "o", "-"), ("lammps", "^", "--"),
                             ("lammps plugin", "x", ":")):
            d = ok[(ok.failure == "elastic") & np.isclose(ok.Kb_bar, kb) & (ok.who == code)]
            if len(d):          # no empty series
                d = d.sort_values("dp_over_db")
                ax.plot(d.dp_over_db, d.IT_z_minus_y_over_I0, mk + ls, color=col, mfc="none",
                        label=f"Kb_bar = {kb:g}, "
                        f"{ {'lammps': 'lammps bpm/rotational'}.get(code, code)}")
    r = ok[ok.failure == "rigid"]
    if len(r):
        ax.axhline(r.IT_z_minus_y_over_I0.mean(), color="k", ls=":", label="rigid grains")
    ax.set_xscale("log")
    ax.set_xlabel("d_p / d_b")
    ax.set_ylabel("(I_T^z - I_T^y) / I_0")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))   # off the data
    n = ok.n_grains.dropna()
    ax.set_title("Fig. A1: elastic connectors, rods Phi = 3, v0/sqrt(Kn/(d_p rho_p)) = 0.13\n"
                 f"({ok.scale.iloc[0] if len(ok) else ''} scale, "
                 f"{int(n.iloc[0]) if len(n) else 0} grains, 45 deg, mu_T = 1)", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)
