"""The slug: the paper's four-step construction (section 2.3, Fig. 4), built once, cached.

(i)   grains randomly located (the paper: aligned, rods along the slug axis; here randomly
      oriented by default, see BUILD["orientation"]) in a cylinder narrower than the slug and
      longer than it                                                      -> here, in numpy
(ii)  all given 10 m/s towards a capped end, settled under gravity along their motion by
      near-plastic collisions                                             -> LIGGGHTS
(iii) compacted by a piston to a length in the slug's aspect ratio        -> LIGGGHTS
(iv)  hydrostatic affine expansion of the grain centroids, u_i = (H/3) x_i, with H chosen so
      that the grains' outer surfaces span exactly the slug diameter      -> here
The compaction diameter is iterated (the paper: "iterations were required"): if the piston
cannot reach its end position without deep overlaps, the container is widened and the build
starts again from step (i).

Why LIGGGHTS: the construction is the most expensive run of the study (tens of thousands of
steps of the whole slug), and LIGGGHTS was 10x faster than YADE on the same slug
(docs/code-facts.md); its ``fix rigid`` reads bodies from a data file written by harness/slug/packing.py.

Construction-only settings (``BUILD``) are recorded in the packing's provenance. The contact
law is the paper's with two changes that only affect how fast the pack forms: a softer spring
(BUILD["Kn_factor"]), which allows a 10x larger step, and near-plastic collisions
(BUILD["e"]); the container is frictionless so that it does not hold the pack up.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..run import codes
from ..model import mapping
from ..model.grains import body_offsets
from ..io import RESULTS, json_fault, keep_aside, write_json
from .packing import STORED, Packing, sidecar_path, stem
from ..model.params import GRAIN_SHAPES, Model, ParameterError, make_model
from .geometry import (BuildError, expanded, extents, max_overlap, order_parameter,
                            random_placed, rigid_fit, scale_for_diameter, separate)

REPO = codes.REPO
CACHE = os.path.join(REPO, ".cache", "packings")          # every build, by key (not committed)
COMMITTED = os.path.join(RESULTS, "packings")   # <scale>/<grain>_seed<N>.grains.csv.gz (+ .json)

# slug sizes at D = 600 um; the aspect ratio stays the paper's 50 / 12.7
SCALES = {
    "smoke": (4.0e-3, 4.0e-3 * 50 / 12.7),     # ~440 grains, seconds: CI
    "study": (6.35e-3, 25e-3),                 # half the paper's size, ~1750 grains
    "paper": (12.7e-3, 50e-3),                 # ~14,000 grains
}
SCALE_NAMES = tuple(SCALES)

BUILD = {
    "v_settle": 10.0,       # m/s, step (ii) (paper)
    "orientation": "random",  # step (i): "aligned" as in the paper, or "random" (default, ours):
                            # aligned grains keep a memory of it (rods: S = 0.31, see report)
    "g": 1000.0,            # m/s^2 along the motion: the paper settles under gravity; 100 g
                            # brings a grain bounced off the pile at 2 m/s back in 4 ms, not 0.4 s
    "Kn_factor": 0.01,      # construction spring / Kn: 10x larger step, overlaps < 2% d_p
    "e": 0.2,               # near-plastic collisions during the build
    "mu_p": 0.6,            # grain-grain friction of the paper
    "mu_wall": 0.0,         # frictionless container
    "dt_over_te": 0.1,      # of the construction contact's t_e
    "vf_initial": 0.12,     # step (i) volume fraction
    "v_piston": 1.0,        # m/s, the compaction itself
    "v_piston_fast": 10.0,  # m/s, down to a sub-particle above the settled pile
    "ke_settle": 1e-4,      # step (ii) over: kinetic energy below this fraction of the initial
    "ke_stop": 1e-7,        # at rest after step (iii): below this fraction of the initial
    "release_te": 1000,     # then gravity off for this many construction contact times (the
                            # column's elastic wave crosses 70 grains in ~30 t_e)
    "max_overlap": 0.02,    # of d_p, after the release; deeper: the piston squeezed a jam
}
# step (iii) target volume fraction of the compacted pack, per shape (first try); lowered by
# VF_STEP on each jam
VF_COMPACT = {"sphere": 0.53, "rod2": 0.50, "rod3": 0.47, "rod4": 0.44, "cube8": 0.36}
VF_STEP = 0.03
MAX_TRIES = 6
LENGTH_TOL = 0.004   # slug length after expansion, relative (the issue: 0.5%); the diameter is exact
VF_PUSH = 0.005      # the piston compacts this much beyond the density the pack settled at


# bump when the construction algorithm in this file changes: cached packings are rebuilt
BUILD_VERSION = 3   # 2: overlaps left by the expansion are separated (slug_geometry.separate)
                    # 3: gravity released after the relaxation (the jam test sees the piston)


@dataclass(frozen=True)
class SlugSpec:
    grain: str
    slug_D: float
    slug_L: float
    seed: int
    volume_fraction: float = 0.25

    @property
    def model(self) -> Model:
        return make_model(grain=self.grain, slug_D=self.slug_D, slug_L=self.slug_L,
                          seed=self.seed, volume_fraction=self.volume_fraction)

    def key(self) -> str:
        """hash of everything that determines the packing (of the build decks, their
        commands: codes.scene_text)."""
        decks = "".join(codes.scene_text(os.path.join(codes.LIGGGHTS_DECKS, f)) for f in (
            "in.slug_build", "contact_law.in", "integrate_sphere.in", "integrate_rigid.in"))
        blob = json.dumps({"spec": self.__dict__, "build": BUILD, "vf": VF_COMPACT,
                           "iteration": [VF_STEP, MAX_TRIES, LENGTH_TOL, VF_PUSH],
                           "version": BUILD_VERSION}, sort_keys=True)
        return hashlib.sha1((blob + decks).encode()).hexdigest()[:16]


def spec_for(grain: str, scale: str = "smoke", seed: int = 1, slug_D: Optional[float] = None,
             slug_L: Optional[float] = None) -> SlugSpec:
    if grain not in GRAIN_SHAPES:
        raise ParameterError(f"grain shape {grain!r} is unknown; allowed: {', '.join(GRAIN_SHAPES)}")
    if scale not in SCALES:
        raise ParameterError(f"scale {scale!r} is unknown; allowed: {', '.join(SCALES)}")
    D, L = SCALES[scale]
    spec = SlugSpec(grain, slug_D or D, slug_L or L, int(seed))
    m = spec.model  # validates
    for name, v in (("slug_D", spec.slug_D), ("slug_L", spec.slug_L)):
        if v < 5 * m.D:  # the compaction container must hold several grains across
            raise ParameterError(f"parameter {name} = {v} m is too small for grains of "
                                 f"D = {m.D} m; allowed range [{5 * m.D:.4g}, inf) m (5 D)")
    return spec


# --------------------------------------------------------------------------------------------
# steps (ii)-(iii): the LIGGGHTS build (step (i), the random placement, and the geometry of
# steps (iv) and the checks: harness/slug/geometry.py)
# --------------------------------------------------------------------------------------------
def build_model(m: Model) -> Model:
    """the construction contact law (BUILD) for this grain."""
    return make_model(grain=m.grain, Kn=m.Kn * BUILD["Kn_factor"], e=BUILD["e"],
                      mu_p=BUILD["mu_p"], mu_T=BUILD["mu_wall"],
                      dt_over_te=BUILD["dt_over_te"], options={"target_damping": "same_e"})


def _piston_stl(path: str, z: float, half: float) -> None:
    """a square plate at height z, normal +z, in ASCII STL."""
    a, b, c, d = (-half, -half), (half, -half), (half, half), (-half, half)
    facets = ""
    for tri in ((a, b, c), (a, c, d)):
        facets += "facet normal 0 0 1\nouter loop\n" + "".join(
            f"vertex {float(x)!r} {float(y)!r} {float(z)!r}\n" for x, y in tri) + "endloop\nendfacet\n"
    with open(path, "w") as f:
        f.write("solid piston\n" + facets + "endsolid piston\n")


def compaction_container(m: Model, n: int, vf_c: float, D: float, L: float):
    """radius and length of the step (iii) pack such that, after the hydrostatic expansion by s,
    the grains' outer surfaces span D x L: a grain lying flat against the wall or the cap has
    its centre a = its smallest half-extent in (d_p/2 for spheres and rods, d_p for cubes), and
    that part does not expand, so s (R_c - a) + a = D/2 and s (L_c - 2a) + 2a = L."""
    a = float((np.abs(body_offsets(m.grain, m.d_p)).max(axis=0) + m.d_p / 2).min())
    vol = n * m.grain_volume

    def length(R_c):
        s = (D / 2 - a) / (R_c - a)
        return (L - 2 * a) / s + 2 * a

    lo, hi = 2 * a, D / 2
    for _ in range(100):  # volume fraction falls as R_c grows
        R_c = 0.5 * (lo + hi)
        if vol / (math.pi * R_c**2 * length(R_c)) > vf_c:
            lo = R_c
        else:
            hi = R_c
    return R_c, length(R_c)


def run_build(m: Model, subs: np.ndarray, R_c: float, L_c: float, work: str):
    """steps (ii)-(iii) in LIGGGHTS from the step (i) sub-particle positions ``subs`` (n, k, 3);
    returns the sub-particle positions (N, 3), their grain ids and the wall time."""
    bm = build_model(m)
    n = len(subs)
    pos = subs.reshape(-1, 3)
    grain = np.repeat(np.arange(n), subs.shape[1])
    vel = np.tile([0.0, 0.0, -BUILD["v_settle"]], (len(pos), 1))
    p = Packing(grain=grain, pos=pos, radius=np.full(len(pos), m.d_p / 2), vel=vel,
                density=m.rho_p, shape=m.grain)
    z0 = pos[:, 2].max() + m.d_p   # the piston closes the top from the start
    data = os.path.join(work, "step_i.data")
    p.write_lammps_data(data, [(-1.5 * R_c, 1.5 * R_c), (-1.5 * R_c, 1.5 * R_c),
                               (-2 * m.d_p, 2 * z0)], style="hybrid granular molecular",
                        ntypes=2)
    stl = os.path.join(work, "piston.stl")
    _piston_stl(stl, z0, 1.05 * R_c)
    dt = bm.dt
    ke0 = n * 0.5 * m.m_grain * BUILD["v_settle"] ** 2
    out = os.path.join(work, "built.dump")
    vars_ = {"deck_dir": codes.LIGGGHTS_DECKS, "data": data,
             "integrator": "sphere" if m.n_sub == 1 else "rigid", "radius": R_c,
             "dt": dt, "skin": 0.3 * m.d_p, "v_settle": BUILD["v_settle"],
             "g": BUILD["g"], "piston_stl": stl, "v_piston": BUILD["v_piston"],
             "piston_z0": z0, "piston_z1": L_c, "piston_gap": m.d_p,
             "v_fast": BUILD["v_piston_fast"], "ke_settle": BUILD["ke_settle"] * ke0,
             "ke_stop": BUILD["ke_stop"] * ke0,
             "release_steps": int(round(BUILD["release_te"] / BUILD["dt_over_te"])),
             "chunk": 2000, "max_chunks": 100,
             "thermo_every": 2000, "out": out, **mapping.liggghts_vars(bm)}
    args = ["-in", os.path.join(codes.LIGGGHTS_DECKS, "in.slug_build"), "-echo", "none",
            "-log", "none"]
    args += codes.var_args(vars_)
    t0 = time.perf_counter()
    res = codes.run("liggghts", args, cwd=work, log_path=os.path.join(work, "build.log"),
                    timeout=6 * 3600)
    for flag in ("NOT SETTLED", "NOT AT REST"):
        if flag in res.log:
            raise codes.CodeError("liggghts", f"slug build: {flag.lower()} (kinetic energy never "
                                  "fell below its threshold)", res.log)
    rows = np.loadtxt(out, skiprows=9, ndmin=2)
    rows = rows[np.argsort(rows[:, 0])]
    return rows[:, 2:5], rows[:, 1].astype(int) - 1, time.perf_counter() - t0


# --------------------------------------------------------------------------------------------
# step (iv) and the checks
# --------------------------------------------------------------------------------------------
def try_inputs(spec: SlugSpec, vf_c: float, L_adj: float = 0.0):
    """a try's compaction container (radius, length: for volume fraction vf_c, L_adj longer)
    and its grains at random in the taller initial cylinder (steps i, ii)"""
    m, n = spec.model, spec.model.n_grains
    R_c, L_c = compaction_container(m, n, vf_c, spec.slug_D, spec.slug_L)
    L_i = n * m.grain_volume / (BUILD["vf_initial"] * math.pi * R_c**2)
    rng = np.random.default_rng(spec.seed)
    return R_c, L_c + L_adj, random_placed(m, n, R_c, L_i, rng, BUILD["orientation"])


def journal_path(spec: SlugSpec) -> str:
    """the tries a build has finished so far (a paper-scale try takes hours): a killed build
    resumes after its last finished try. A try is deterministic (seeded placement, one
    LIGGGHTS process), so the resumed build is the one an unbroken build makes."""
    return os.path.join(CACHE, spec.key() + ".tries.json")


def _resume(spec: SlugSpec):
    """(vf_c, L_adj, history) after the journal's last try; the first try's inputs if none."""
    side, _ = json_fault(journal_path(spec))
    if side is None or side.get("key") != spec.key():
        return VF_COMPACT[spec.grain], 0.0, []
    return side["vf_c"], side["L_adj"], side["history"]


def build(spec: SlugSpec, progress=print) -> Packing:
    """the four steps, iterated on the compaction diameter until the piston reaches its end."""
    m = spec.model
    n = m.n_grains
    vf_c, L_adj, history = _resume(spec)
    t_start = time.perf_counter() - sum(h["liggghts_wall_s"] for h in history)
    if history:
        progress(f"pack {spec.grain}: {len(history)} tries finished before, resuming")

    def journal():
        os.makedirs(CACHE, exist_ok=True)
        write_json(journal_path(spec), {"key": spec.key(), "vf_c": vf_c, "L_adj": L_adj,
                                        "history": history})

    for attempt in range(len(history) + 1, MAX_TRIES + 1):
        R_c, L_c, subs0 = try_inputs(spec, vf_c, L_adj)
        D_c = 2 * R_c
        progress(f"pack {spec.grain}: try {attempt}, {n} grains, compaction to "
                 f"{1e3 * D_c:.2f} x {1e3 * L_c:.2f} mm (vf {vf_c:.2f})")
        with tempfile.TemporaryDirectory(prefix="pack-") as work:
            pos, grain, wall = run_build(m, subs0, R_c, L_c, work)
        ov = max_overlap(pos, grain, m.d_p)
        top = pos[:, 2].max() + m.d_p / 2
        vf_pack = n * m.grain_volume / (math.pi * R_c**2 * top)
        history.append({"try": attempt, "vf_compact": vf_c, "D_c": D_c, "L_c": L_c,
                        "pack_top": top, "vf_pack": vf_pack, "max_overlap_compacted": ov,
                        "liggghts_wall_s": wall})
        progress(f"pack {spec.grain}: compacted in {wall:.0f} s, deepest overlap "
                 f"{100 * ov:.2f}% of d_p")
        if ov > BUILD["max_overlap"]:   # jammed: a wider container, a looser pack
            vf_c -= VF_STEP
            L_adj = 0.0
            journal()
            continue
        cents, quats = rigid_fit(m, pos, grain)
        s = scale_for_diameter(m, cents, quats, spec.slug_D)
        final = expanded(m, cents, quats, s)
        L_e = extents(final, m.d_p / 2)[1]
        history[-1]["slug_length_expanded"] = L_e
        if abs(L_e / spec.slug_L - 1) <= LENGTH_TOL:
            break
        progress(f"pack {spec.grain}: expanded length {1e3 * L_e:.3f} mm, target "
                 f"{1e3 * spec.slug_L:.3f} mm")
        if top < L_c - m.d_p / 20:
            # the pack settled denser than vf_c, below the piston's end: size the next
            # container for the density reached, plus a little, so the piston does the rest
            vf_c = vf_pack * (1.0 + VF_PUSH)
            L_adj = 0.0
        else:  # the piston set the length: move its end by the length still missing
            L_adj += (spec.slug_L - L_e) / s
        journal()
    else:
        raise BuildError(f"no packing in {MAX_TRIES} tries: {history}")
    if os.path.exists(journal_path(spec)):   # its tries go into the packing's metadata
        os.remove(journal_path(spec))
    return finish(spec, m, s * cents, quats, s, history, time.perf_counter() - t_start)


def finish(spec: SlugSpec, m: Model, cents, quats, s, history, build_wall_s) -> Packing:
    """after the expansion: separate what still overlaps, put the slug's front face at z = 0,
    measure it and record how it was made."""
    cents, sweeps, moved = separate(m, cents, quats)
    final = expanded(m, cents, quats, 1.0)
    shift = np.array([0.0, 0.0, m.d_p / 2 - final[:, 2].min()])  # slug front face at z = 0
    final += shift
    cents = cents + shift
    n = len(cents)
    D_e, L_e = extents(final, m.d_p / 2)
    vf = n * m.grain_volume / (math.pi / 4 * D_e**2 * L_e)
    gidx = np.repeat(np.arange(n), m.n_sub)
    meta = {
        "seed": spec.seed, "grain": spec.grain, "scale_D_target": spec.slug_D,
        "scale_L_target": spec.slug_L, "slug_diameter": D_e, "slug_length": L_e,
        "volume_fraction": vf, "volume_fraction_target": spec.volume_fraction,
        "hydrostatic_scale": s, "H": 3 * (s - 1), "d_p": m.d_p,
        "max_overlap_over_d_p": max_overlap(final, gidx, m.d_p),
        "separation_sweeps": sweeps, "separation_max_shift_over_d_p": moved / m.d_p,
        "order_parameter_S": order_parameter(m, quats),
        "build": dict(BUILD), "tries": history, "build_wall_s": build_wall_s,
        "code": "LIGGGHTS", "code_version": codes.version("liggghts"),
        "key": spec.key(),
    }
    return Packing(grain=gidx, pos=final, radius=np.full(len(final), m.d_p / 2),
                   vel=np.zeros_like(final), density=m.rho_p, shape=spec.grain, meta=meta,
                   centroids=cents, quats=quats)


def export(src: str, out: str) -> None:
    """copy a cached packing to ``out`` with every code's own file beside it: the LIGGGHTS
    (hybrid granular molecular) and LAMMPS (hybrid sphere molecular) data files, and a VTU of
    the sub-particles (radius, grain id) for ParaView."""
    import meshio
    pk = Packing.read(src)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    pk.write(out)
    box = pk.box(margin=3 * pk.radius.max())
    pk.write_lammps_data(out + ".liggghts.data", box, style="hybrid granular molecular",
                         ntypes=2)
    pk.write_lammps_data(out + ".lammps.data", box, style="hybrid sphere molecular", ntypes=1)
    mesh = meshio.Mesh(pk.pos, [("vertex", np.arange(pk.n_sub)[:, None])],
                       point_data={"radius": pk.radius, "grain": pk.grain.astype(float)})
    tmp = out + ".part.vtu"
    mesh.write(tmp)
    os.replace(tmp, out + ".vtu")


def committed_path(spec: SlugSpec, scale: str) -> str:
    return os.path.join(COMMITTED, scale, f"{spec.grain}_seed{spec.seed}{STORED}")


def cache_path(spec: SlugSpec) -> str:
    return os.path.join(CACHE, spec.key(), "packing" + STORED)


def find(spec: SlugSpec) -> Optional[str]:
    """an existing packing for spec: the cache, or a committed one built with the same key.
    One that does not read whole (Packing.fault) is named, kept aside and not found: it is
    built again."""
    path = cache_path(spec)
    if os.path.exists(sidecar_path(path)):
        bad = Packing.fault(path)
        if not bad:
            return path
        keep_aside(os.path.dirname(path), f"{os.path.basename(bad[0])}: {bad[1]}")
    for scale, (D, L) in SCALES.items():
        c = committed_path(spec, scale)
        if (D, L) == (spec.slug_D, spec.slug_L) and os.path.exists(sidecar_path(c)):
            side, why = json_fault(sidecar_path(c))
            if side is not None and side.get("key") != spec.key():
                continue
            bad = (sidecar_path(c), why) if side is None else Packing.fault(c)
            if not bad:
                return c
            keep_aside(bad[0], bad[1], also=[c, sidecar_path(c), stem(c) + ".residual.npz"])
    return None


def get(spec: SlugSpec, progress=print) -> str:
    """path of the packing for spec, building (and caching) it if needed."""
    found = find(spec)
    if found:
        return found
    path = cache_path(spec)
    pk = build(spec, progress)
    final_dir = os.path.dirname(path)
    tmpdir = final_dir + ".building"   # written whole, then renamed: a killed build leaves no
    shutil.rmtree(tmpdir, ignore_errors=True)   # half-written packing in the cache
    os.makedirs(tmpdir)
    pk.store(os.path.join(tmpdir, "packing"))
    shutil.rmtree(final_dir, ignore_errors=True)
    os.replace(tmpdir, final_dir)
    return path
