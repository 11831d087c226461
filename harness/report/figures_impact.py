"""Figures 5-8 of the paper from the sweep's runs (results/runs/<scale>/), both codes on each.

    python -m harness figures fig6 [fig8 fig5 fig7] [--scale study]

writes results/<fig>/<fig>.png, the data behind it as results/<fig>/data.csv (one row per
code, grain and mu_T: mean and standard deviation over the packing seeds run) and
results/<fig>/paper.csv (the paper's stated values marked on it); figs 5 and 7 also write each
snapshot as VTK (results/<fig>/vtk/*.vtu, open in ParaView: Point Gaussian, radius array).
Only runs whose status is ok are used; the others are listed in data.csv's ``excluded`` file.
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np
import pandas as pd

from ..model import paper
from ..studies import sweep
from ..io import atomic_write, out_path, save_figure
from ..slug.build import SCALE_NAMES

STYLE = {"yade": dict(marker="o", ls="-", mfc=None, cube="D"),
         "liggghts": dict(marker="s", ls="--", mfc="none", cube="d"),
         # LIGGGHTS multisphere bodies from its own insertion (mu_T = 1 only)
         "liggghts-ms": dict(marker="^", ls=":", mfc="none", cube="^")}
QUANTITIES = ["IT_over_I0", "IT_z_over_I0", "IT_y_over_I0", "JT_y_over_I0"]


def summaries(cases) -> pd.DataFrame:
    rows = []
    for c in cases:
        s = sweep.cached(c)
        if s is None:
            continue
        rows.append({"code": c.code, "grain": c.grain, "Phi": paper.PHI[c.grain],
                     "alpha": c.alpha, "mu_T": c.mu_T, "seed": c.seed, "status": s["status"],
                     "reason": s.get("reason", ""), "scale": c.scale,
                     "n_grains": s.get("n_grains"), "dt": s.get("dt"),
                     "wall_s": s.get("wall_s"), "code_version": s.get("code_version"),
                     "balance": s.get("momentum_balance_error"),
                     "ms_vf": s.get("multisphere", {}).get("volume_fraction", np.nan),
                     **{q: s.get(q, np.nan) for q in QUANTITIES}})
    df = pd.DataFrame(rows)
    if len(df):
        df["IT_z_minus_y_over_I0"] = df.IT_z_over_I0 - df.IT_y_over_I0
    return df


def aggregate(df: pd.DataFrame) -> pd.DataFrame:
    """mean and sample standard deviation over seeds, per code, grain, alpha and mu_T."""
    ok = df[df.status == "ok"]
    qs = QUANTITIES + ["IT_z_minus_y_over_I0"]
    g = ok.groupby(["code", "grain", "Phi", "alpha", "mu_T"])
    out = g[qs].mean()
    std = g[qs].std(ddof=1).add_suffix("_std")
    out = out.join(std).join(g.size().rename("n_seeds")).join(g.wall_s.mean().rename("wall_s"))
    return out.reset_index()


def out_dir(fig: str, scale: str) -> str:
    """results/<fig>/ for the default scale, results/<fig>/<scale>/ for the others."""
    d = out_path(fig)
    return d if scale == sweep.DEFAULT_SCALE else os.path.join(d, scale)


def _write_data(fig: str, df: pd.DataFrame, agg: pd.DataFrame, scale: str) -> str:
    d = out_dir(fig, scale)
    os.makedirs(d, exist_ok=True)
    atomic_write(os.path.join(d, "data.csv"), agg.to_csv(index=False, float_format="%.6g"))
    atomic_write(os.path.join(d, "runs.csv"), df.to_csv(index=False, float_format="%.6g"))
    bad = df[df.status != "ok"]
    atomic_write(os.path.join(d, "excluded.csv"), bad.to_csv(index=False))
    st = pd.DataFrame(paper.stated(fig))
    atomic_write(os.path.join(d, "paper.csv"), st.to_csv(index=False))
    return d


def _series(ax, agg, code, mu, q, color, label, cube=True):
    a = agg[(agg.code == code) & (agg.mu_T == mu)]
    if not len(a):      # a series the scale's set does not run: no empty legend entry
        return
    rods = a[a.grain != "cube8"].sort_values("Phi")
    st = STYLE[code]
    err = rods.get(q + "_std")
    ax.errorbar(rods.Phi, rods[q], yerr=None if err is None else err.fillna(0), color=color,
                marker=st["marker"], ls=st["ls"], mfc=st["mfc"] or color, capsize=3,
                label=label)
    cu = a[a.grain == "cube8"]
    if cube and len(cu):
        ax.plot(cu.Phi, cu[q], marker=st["cube"], ls="none", color=color,
                mfc=st["mfc"] or color, ms=8)


def _title(df, what):
    n = df.n_grains.dropna()
    ngr = "" if not len(n) else (f"{int(n.min())} grains" if n.min() == n.max() else
                                 f"{int(n.min())}-{int(n.max())} grains")
    sc = ", ".join(sorted(df.scale.unique()))
    note = ("\nan eighth of the paper's slug: I_T/I0 at 45 deg comes out 0.016-0.025 "
            "above the paper scale (report.md, Scale)" if sc == "study" else "")
    ms = ("LIGGGHTS multisphere ^ dotted (own insertion), "
          if (df.code == sweep.MULTISPHERE).any() else "")
    return (f"{what}{note}\n{sc} scale ({ngr}), dt = t_e/10; YADE o solid, LIGGGHTS s dashed "
            f"(same packings), {ms}cube8 at Phi = 1 (diamonds)")


def _legend(ax):
    """below the panel, never over the data"""
    ax.legend(fontsize=6.5, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.14),
              frameon=False)


def _begin(name: str, cases, scale: str):
    """the runs of a momentum figure, their seed means (both written as its data), and a
    figure of two panels"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    df = summaries(cases)
    agg = aggregate(df)
    _write_data(name, df, agg, scale)
    fig, axs = plt.subplots(1, 2, figsize=(11, 6.0))
    return df, agg, fig, axs


def _finish(fig, name: str, scale: str, title: str) -> str:
    import matplotlib.pyplot as plt
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    out = os.path.join(out_dir(name, scale), f"{name}.png")
    save_figure(fig, out, dpi=130)
    plt.close(fig)
    return out


def fig6(scale: str, seeds=(1,)) -> str:
    df, agg, fig, axs = _begin("fig6", sweep.fig6_cases(scale, seeds), scale)
    colors = dict(zip(sweep.FIG6_MU, ["C0", "C1", "C2"]))
    for code in sweep.CODES:
        for mu in sweep.FIG6_MU:
            for ax, q in zip(axs, ("IT_over_I0", "JT_y_over_I0")):
                _series(ax, agg, code, mu, q, colors[mu], f"{code} mu_T = {mu:g}")
    for ax, q in zip(axs, ("IT_over_I0", "JT_y_over_I0")):
        _series(ax, agg, sweep.MULTISPHERE, 1.0, q, colors[1.0], "liggghts multisphere mu_T = 1")
    axs[0].axhline(1.0, color="k", lw=0.8, ls=":", label="paper: I_T/I0 ~ 1 for every Phi, mu_T")
    axs[1].plot([1, 2, 3, 4], [0, 0, 0, 0], "k*", ms=10, label="paper: J_T^y = 0 at mu_T = 0")
    axs[0].set_ylabel("I_T / I0")
    axs[1].set_ylabel("J_T^y / I0")
    for ax in axs:
        ax.set_xlabel("aspect ratio Phi")
        ax.set_xticks([1, 2, 3, 4])
        _legend(ax)
    return _finish(fig, "fig6", scale, _title(df, "Fig. 6: normal target (alpha = 90 deg)"))


def fig8(scale: str, seeds=(1,)) -> str:
    df, agg, fig, axs = _begin("fig8", sweep.fig8_cases(scale, seeds), scale)
    for code in sweep.CODES:
        for q, col in (("IT_over_I0", "C0"), ("IT_z_over_I0", "C3"), ("IT_y_over_I0", "C2")):
            _series(axs[0], agg, code, 1.0, q, col, f"{code} {q.replace('_over_I0', '')}")
        for mu, col in zip(sweep.FIG8_MU, ["C7", "C0", "C1", "C2"]):
            _series(axs[1], agg, code, mu, "IT_z_minus_y_over_I0", col,
                    f"{code} mu_T = {mu:g}")
    _series(axs[0], agg, sweep.MULTISPHERE, 1.0, "IT_over_I0", "C0", "liggghts multisphere IT")
    _series(axs[1], agg, sweep.MULTISPHERE, 1.0, "IT_z_minus_y_over_I0", "C1",
            "liggghts multisphere mu_T = 1")
    for v, txt in ((0.5, "eq. 3.4: I_T^z = I_T^y = 0.5 (mu_T = 0)"),
                   (1 / np.sqrt(2), "eq. 3.4: I_T = 0.707 (mu_T = 0)")):
        axs[0].axhline(v, color="k", lw=0.8, ls=":")
        axs[0].text(2.2, v + 0.005, txt, fontsize=7)
    for s in paper.stated("fig8"):
        if s["mu_T"] == 1.0:
            axs[0].plot(paper.PHI[s["grain"]], s["value"], "k*", ms=12)
    axs[0].plot([], [], "k*", ms=10, label="paper: I_T/I0 = 0.76 (Phi 1), 0.80 (Phi 4)")
    axs[1].axhline(0.0, color="k", lw=0.8, ls=":")
    ratio, _ = paper.CUBE_OVER_SPHERE_FRICTION
    sph = agg[(agg.grain == "sphere") & (agg.mu_T == 1.0)].IT_z_minus_y_over_I0.mean()
    if np.isfinite(sph):
        axs[1].plot(1, ratio * sph, "k*", ms=12,
                    label=f"paper: cube = {ratio:.2f} x sphere (ours, mu_T = 1)")
    axs[0].set_ylabel("I_T / I0,  I_T^z / I0,  I_T^y / I0   (mu_T = 1)")
    axs[1].set_ylabel("(I_T^z - I_T^y) / I0")
    for ax in axs:
        ax.set_xlabel("aspect ratio Phi")
        ax.set_xticks([1, 2, 3, 4])
        _legend(ax)
    return _finish(fig, "fig8", scale, _title(df, "Fig. 8: inclined target (alpha = 45 deg)"))


# ------------------------------------------------------------------------------------------
# flow pictures (Figs. 5 and 7)
# ------------------------------------------------------------------------------------------
def _snapshot_vtu(path: str, snap: pd.DataFrame, radius: float, v0: float) -> None:
    import meshio
    pts = snap[["x", "y", "z"]].to_numpy()
    v = snap[["vx", "vy", "vz"]].to_numpy()
    n = len(pts)
    mesh = meshio.Mesh(pts, [("vertex", np.arange(n).reshape(-1, 1))],
                       point_data={"radius": np.full(n, radius), "grain": snap.grain.to_numpy(),
                                   "velocity": v,
                                   "v_over_v0": np.linalg.norm(v, axis=1) / v0})
    tmp = path + ".tmp.vtu"
    meshio.write(tmp, mesh, binary=True)
    os.replace(tmp, path)


def flow(fig: str, scale: str) -> str:
    """rows: scene x code, columns: the normalised times; a slab |x| < 2 D through the slug
    axis, seen along x, sub-particles coloured by their grain's |v|/v0."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import EllipseCollection
    from ..run import scene
    cases = sweep.FIGURE_CASES[fig](scale)
    d = out_dir(fig, scale)
    os.makedirs(os.path.join(d, "vtk"), exist_ok=True)
    rows = [(c, sweep.cached(c)) for c in cases]
    rows = [(c, s) for c, s in rows if s and s["status"] == "ok" and s.get("snapshots")]
    if not rows:
        raise SystemExit(f"{fig}: no finished runs with snapshots at {scale} scale "
                         f"(make {fig} runs them)")
    scenes = list(dict.fromkeys((c.grain, c.mu_T) for c, _ in rows))
    order = [(g, mu, code) for g, mu in scenes for code in sweep.CODES]
    found = {(c.grain, c.mu_T, c.code): (c, s) for c, s in rows}
    order = [k for k in order if k in found]
    nt = len(sweep.SNAP_TBAR)
    fig_, axs = plt.subplots(len(order), nt, figsize=(2.6 * nt, 2.5 * len(order)),
                             squeeze=False)
    sm = plt.cm.ScalarMappable(cmap="jet", norm=plt.Normalize(0, 1))
    index = []
    top = max(float(pd.read_csv(os.path.join(c.out_dir, s["snapshots"][0]["file"])).z.max())
              for c, s in found.values())
    for i, key in enumerate(order):
        c, s = found[key]
        v0 = s["parameters"]["values"]["v0"]
        r = s["parameters"]["derived"]["d_p"] / 2
        D = s["parameters"]["values"]["D"]
        n, t = scene.frame(c.alpha)
        for j, snap_meta in enumerate(s["snapshots"]):
            snap = pd.read_csv(os.path.join(c.out_dir, snap_meta["file"]))
            vtu = os.path.join(d, "vtk", f"{c.name}_tbar{snap_meta['tbar_asked']:.2f}.vtu")
            _snapshot_vtu(vtu, snap, r, v0)
            index.append({"code": c.code, "grain": c.grain, "mu_T": c.mu_T, "alpha": c.alpha,
                          "tbar": snap_meta["tbar"], "vtu": os.path.relpath(vtu, d)})
            sl = snap[snap.x.abs() < 2 * D]
            vmag = np.linalg.norm(sl[["vx", "vy", "vz"]].to_numpy(), axis=1) / v0
            ax = axs[i, j]
            ec = EllipseCollection(np.full(len(sl), 2e3 * r), np.full(len(sl), 2e3 * r),
                                   np.zeros(len(sl)), units="xy",
                                   offsets=np.column_stack([1e3 * sl.y, 1e3 * sl.z]),
                                   offset_transform=ax.transData, cmap="jet",
                                   norm=sm.norm)
            ec.set_array(vmag)
            ax.add_collection(ec)
            # the target: its trace in the y-z plane
            W, Lt = scene.target_size(c.alpha)
            ends = np.array([t * -Lt / 2, t * Lt / 2]) * 1e3
            ax.plot(ends[:, 1], ends[:, 2], "k-", lw=2)
            ax.set_xlim(-25, 25)
            # the whole slug in view (the paper's is 50 mm long)
            ax.set_ylim(-20, max(30.0, 1e3 * top + 2.0))
            ax.set_aspect("equal")
            ax.tick_params(labelsize=6)
            ax.set_title(f"t v0/L = {snap_meta['tbar']:.2f}", fontsize=7)
            if j == 0:
                ax.set_ylabel(f"{c.code}\n{c.grain}, mu_T = {c.mu_T:g}\nz (mm)", fontsize=7)
    fig_.colorbar(sm, ax=axs, shrink=0.6, label="|v| / v0 (grain)")
    letter = "5" if fig == "fig5" else "7"
    s0 = rows[0][1]
    fig_.suptitle(f"Fig. {letter}: slab |x| < 2 D through the slug axis, y (mm) across; "
                  f"{scale} scale ({s0['n_grains']} grains), alpha = {rows[0][0].alpha:g} deg",
                  fontsize=9)
    out = os.path.join(d, f"{fig}.png")
    save_figure(fig_, out, dpi=110, palette=False)   # |v|/v0 as a continuous colour map
    plt.close(fig_)
    atomic_write(os.path.join(d, "snapshots.csv"), pd.DataFrame(index).to_csv(index=False))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("figures", nargs="+", choices=("fig5", "fig6", "fig7", "fig8"))
    ap.add_argument("--scale", default=sweep.DEFAULT_SCALE, choices=SCALE_NAMES)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1])
    args = ap.parse_args(argv)
    for f in args.figures:
        if f in ("fig5", "fig7"):
            out = flow(f, args.scale)
        else:
            out = {"fig6": fig6, "fig8": fig8}[f](args.scale, tuple(args.seeds))
        print(f"{f}: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
