"""``make packing-figures``: a section through each slug (like the paper's Fig. 4d) and, for
rods, the distribution of axis angles against the isotropic one -> results/packings/."""
from __future__ import annotations

import json
import os
import sys

import numpy as np

from ..slug import build as slug
from ..model.grains import quat_to_matrix
from ..io import out_path, save_figure, write_json
from ..slug.packing import Packing
from ..model.params import GRAIN_SHAPES
from ..slug.build import SCALE_NAMES



def section(p: Packing, ax, title: str) -> None:
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    r = p.radius[0]
    cut = np.abs(p.pos[:, 1]) < r          # spheres cut by the plane y = 0
    rr = np.sqrt(np.maximum(r * r - p.pos[cut, 1] ** 2, 0.0))
    rng = np.random.default_rng(0)
    colours = rng.random(p.n_grains)[p.grain[cut]]
    pc = PatchCollection([Circle((x * 1e3, z * 1e3), s * 1e3) for (x, z), s in
                          zip(p.pos[cut][:, [0, 2]], rr)], cmap="tab20", linewidths=0)
    pc.set_array(colours)
    ax.add_collection(pc)
    R, L = p.meta["slug_diameter"] / 2 * 1e3, p.meta["slug_length"] * 1e3
    ax.plot([-R, R, R, -R, -R], [0, 0, L, L, 0], "k-", lw=0.6)
    ax.set_xlim(-1.1 * R, 1.1 * R)
    ax.set_ylim(-0.02 * L, 1.02 * L)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("x (mm)")


def main(scale: str = "paper") -> int:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(out_path("packings"), exist_ok=True)
    found = []
    for g in GRAIN_SHAPES:
        spec = slug.spec_for(g, scale, 1)
        path = slug.find(spec)
        if path is None:
            print(f"packing-figures: no {scale} packing of {g} yet (python -m harness pack "
                  f"--grain {g} --scale {scale} ...), skipped", file=sys.stderr)
            continue
        found.append((g, Packing.read(path)))
    if not found:
        print("packing-figures: nothing to draw", file=sys.stderr)
        return 1
    fig, axes = plt.subplots(1, len(found), figsize=(2.0 * len(found), 6.5), squeeze=False)
    summary = {}
    for ax, (g, p) in zip(axes[0], found):
        m = p.meta
        section(p, ax, f"{g}\n{p.n_grains} grains, vf {m['volume_fraction']:.4f}\n"
                       f"{1e3 * m['slug_diameter']:.2f} x {1e3 * m['slug_length']:.2f} mm")
        summary[g] = {k: m.get(k) for k in ("n_grains", "volume_fraction", "slug_diameter",
                                           "slug_length", "order_parameter_S",
                                           "max_overlap_over_d_p", "build_wall_s",
                                           "hydrostatic_scale")}
        summary[g].update(n_grains=p.n_grains, n_subparticles=p.n_sub, tries=len(m["tries"]))
    axes[0][0].set_ylabel("z (mm)")
    fig.suptitle(f"Sections y = 0 through the {scale}-scale slugs (colour: grain)", fontsize=9)
    fig.tight_layout()
    save_figure(fig, out_path("packings", f"sections_{scale}.png"), dpi=150)
    plt.close(fig)
    rods = [(g, p) for g, p in found if g.startswith("rod")]
    if rods:
        fig, ax = plt.subplots(figsize=(4.5, 3.2))
        bins = np.linspace(0, 1, 11)
        for g, p in rods:
            c = np.abs(np.stack([quat_to_matrix(q)[:, 0] for q in p.quats])[:, 2])
            h, _ = np.histogram(c, bins=bins, density=True)
            ax.stairs(h, bins, label=f"{g}: S = {p.meta['order_parameter_S']:.3f}")
        ax.axhline(1.0, color="k", ls="--", lw=0.8, label="isotropic (S = 0)")
        ax.set_xlabel("|cos| of the rod axis with the slug axis")
        ax.set_ylabel("probability density")
        ax.legend(fontsize=7)
        fig.tight_layout()
        save_figure(fig, out_path("packings", f"rod_orientations_{scale}.png"), dpi=150)
        plt.close(fig)
    write_json(out_path("packings", f"summary_{scale}.json"), summary)
    write_table()
    print(json.dumps(summary, indent=1))
    return 0


def write_table() -> None:
    """results/packings/README.md: one row per packing summarised so far, every scale."""
    from ..io import atomic_write
    rows = ["# Slug packings", "",
            "Built by `make packings` / `python -m harness pack` (harness/slug/build.py, the paper's "
            "four steps); regenerated table: `make packing-figures`. Targets: volume fraction "
            "0.25, the scale's diameter and length, all within 0.5%. S: order parameter of the "
            "rod axes against the slug axis (1 aligned, 0 isotropic, -1/2 perpendicular).", "",
            "| scale | grain | grains | sub-particles | volume fraction | D (mm) | L (mm) | S "
            "| deepest overlap / d_p | tries | build wall time (s) |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for scale in SCALE_NAMES:
        path = out_path("packings", f"summary_{scale}.json")
        if not os.path.exists(path):
            continue
        for g, s in json.load(open(path)).items():
            S = "-" if s["order_parameter_S"] is None else f"{s['order_parameter_S']:+.3f}"
            rows.append(f"| {scale} | {g} | {s['n_grains']} | {s['n_subparticles']} | "
                        f"{s['volume_fraction']:.4f} | {1e3 * s['slug_diameter']:.3f} | "
                        f"{1e3 * s['slug_length']:.3f} | {S} | {s['max_overlap_over_d_p']:.1e} | "
                        f"{s['tries']} | {s['build_wall_s']:.0f} |")
    rows += ["", "Figures: `sections_<scale>.png` (a cut y = 0 through each slug, like the "
             "paper's Fig. 4d), `rod_orientations_<scale>.png` (|cos| of the rod axes against "
             "the isotropic distribution)."]
    atomic_write(out_path("packings", "README.md"), "\n".join(rows) + "\n")


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
