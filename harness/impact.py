"""Slug impact on a rigid target (the paper's section 3): scene geometry, runs, momenta.

Frame: the slug moves along -z at v0; the target plane passes through the origin with normal
n = (0, cos a, sin a) (a = alpha: 90 deg normal impact, 45 deg inclined). In-plane axes:
x (width) and t = (0, sin a, -cos a), along which the grains flow downhill ("positive y" in the
paper). The target is split at t = 0 into a bottom half (t < 0, "b") and an upper half
(t > 0, "u") for J_T^y (eq. 3.1).

Momenta, normalised by I0 = m_slug v0 and signed as in the paper (I_T^z > 0 along the slug's
travel, I_T^y > 0 in the frictionless inclined case of eq. 3.4):
    I_T^z = -int F_z dt,  I_T^y = -int F_y dt  (F: force of the grains on the target),
    I_T = sqrt(I_T^z^2 + I_T^y^2),  J_T^y = int |F_y^b| + |F_y^u| dt.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
import os
import re

import numpy as np
import pandas as pd

from .grains import body_offsets

# target sizes of the paper: width x length along the slope
TARGET = {"normal": (50e-3, 50e-3), "inclined": (50e-3, 100e-3)}


def frame(alpha_deg: float):
    a = math.radians(alpha_deg)
    n = np.array([0.0, math.cos(a), math.sin(a)])
    t = np.array([0.0, math.sin(a), -math.cos(a)])
    return n, t


def target_size(alpha_deg: float):
    return TARGET["normal"] if abs(alpha_deg - 90.0) < 1e-9 else TARGET["inclined"]


def half_triangles(alpha_deg: float):
    """two triangles per half: {"b": [...], "u": [...]} of 3 vertices each."""
    n, t = frame(alpha_deg)
    W, Lt = target_size(alpha_deg)
    ex = np.array([1.0, 0.0, 0.0])
    out = {}
    for name, (w0, w1) in {"b": (-Lt / 2, 0.0), "u": (0.0, Lt / 2)}.items():
        c = [ex * -W / 2 + t * w0, ex * W / 2 + t * w0, ex * W / 2 + t * w1, ex * -W / 2 + t * w1]
        out[name] = [(c[0], c[1], c[2]), (c[0], c[2], c[3])]
    return out


def write_stl(path: str, tris, normal) -> None:
    lines = ["solid half"]
    for tri in tris:
        lines += [f"facet normal {normal[0]!r} {normal[1]!r} {normal[2]!r}", "outer loop"]
        lines += [f"vertex {float(v[0])!r} {float(v[1])!r} {float(v[2])!r}" for v in tri]
        lines += ["endloop", "endfacet"]
    lines.append("endsolid half")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def place_slug(pos: np.ndarray, radius: float, alpha_deg: float, gap: float) -> np.ndarray:
    """translate the slug along z so that its closest sub-particle is ``gap`` from the plane."""
    n, _ = frame(alpha_deg)
    dist = pos @ n - radius        # signed distance of each surface to the plane
    shift = gap - dist.min()
    return pos + np.array([0.0, 0.0, shift / n[2]])


def target_force(forces: pd.DataFrame) -> np.ndarray:
    """(steps, 3): the force of the grains on the whole target (both halves), per step."""
    return np.column_stack([forces.fbx + forces.fux, forces.fby + forces.fuy,
                            forces.fbz + forces.fuz])


def momenta(forces: pd.DataFrame, dt: float, I0: float) -> dict:
    """transmitted momenta from the per-step forces on the two halves."""
    Ix, Iy, Iz = -target_force(forces).sum(axis=0) * dt
    J = (forces.fby.abs() + forces.fuy.abs()).sum() * dt
    return {"IT_z_over_I0": Iz / I0, "IT_y_over_I0": Iy / I0,
            "IT_over_I0": math.hypot(Iz, Iy) / I0, "JT_y_over_I0": J / I0,
            "IT_x_over_I0": Ix / I0}


LOG_EVERY = (2, 5, 10, 50, 100)


def sampling_errors(forces: pd.DataFrame, dt: float) -> dict:
    """what a coarser force log would have cost: I_T from the instantaneous force sampled every
    k steps (held for k dt), relative to the every-step sum, for each k of LOG_EVERY."""
    _, fy, fz = target_force(forces).T
    exact = math.hypot(fz.sum(), fy.sum()) * dt
    out = {}
    for k in LOG_EVERY:
        I = math.hypot(fz[k - 1::k].sum(), fy[k - 1::k].sum()) * k * dt
        out[str(k)] = abs(I / exact - 1) if exact else float("nan")
    return out


def time_series(forces: pd.DataFrame, dt: float, I0: float, max_rows: int = 1000) -> pd.DataFrame:
    """i_T^z(t), i_T^y(t) normalised, and the forces on the target (the grains' on it, N),
    at most max_rows rows: the momenta are exact at each row, the forces are means over the
    steps since the previous row (the momenta themselves integrate every step)."""
    stride = max(1, int(math.ceil(len(forces) / max_rows)))
    _, fy, fz = target_force(forces).T
    iz, iy = -np.cumsum(fz) * dt / I0, -np.cumsum(fy) * dt / I0
    keep = np.arange(stride - 1, len(forces), stride)
    if len(forces) and keep[-1] != len(forces) - 1:
        keep = np.append(keep, len(forces) - 1)
    edges = np.concatenate([[0], keep + 1])
    mean = lambda a: np.add.reduceat(a, edges[:-1]) / np.diff(edges)  # noqa: E731
    return pd.DataFrame({"t": forces.step.to_numpy()[keep] * dt, "iTz_over_I0": iz[keep],
                         "iTy_over_I0": iy[keep], "Fz": mean(fz), "Fy": mean(fy)})


# ------------------------------------------------------------------------------------------
# running one case
# ------------------------------------------------------------------------------------------
# bump when the scenes (this module's physics, not its output format) change: cached runs in
# results/runs are then run again (harness/sweep.py)
SCENE_VERSION = 2   # 2: the end test is an impulse threshold, not an exactly unloaded target
GAP_OVER_DP = 0.5       # slug starts this far (in d_p) from the target
V_TOL = 0.01            # impact over when no grain approaches faster than V_TOL v0 ...
IMP_TOL = 1e-6          # ... and the target took less than IMP_TOL I0 in a chunk ...
CHUNK_TE = 50.0         # ... of CHUNK_TE contact times (500 steps at the paper's t_e/10): a
                        # physical time, so that the end test, and the tail window below, are
                        # the same at every time step (a fixed step count made them 16x longer
                        # at t_e/5 than at t_e/80)
TAIL_CHUNKS = 10        # cut by the time bound: still a result if the last TAIL_CHUNKS chunks
TAIL_TOL = 1e-3         # took below TAIL_TOL I0 together


def chunk_steps(m) -> int:
    """steps per end-test chunk for the model's time step (CHUNK_TE contact times)"""
    return max(1, int(round(CHUNK_TE / m.dt_over_te)))


# the run watch: a stable run of this dissipative scene never gains kinetic energy; overlaps
# are 10-15% of d_p at 100 m/s, and near the radius the linear law is meaningless; the momentum
# balance closes to 1e-5 I0 (LIGGGHTS) and 1e-15 (YADE) when stable
KE_TOL = 0.01
OVERLAP_TOL = 0.4       # of d_p: 80% of the radius (YADE's facet contact ends at the radius)
BALANCE_TOL = 1e-3
# LIGGGHTS and YADE read their watch every WATCH_TE contact times, not every step (LIGGGHTS'
# reductions over all atoms cost 24-29% of a run, YADE's Python a share of its 13-16%). An energy gain only grows, so a sample sees it; an overlap
# peaks once per contact, so the sample nearest the peak of a contact lasting T sees at least
# cos(pi dt_w / 2T) of it (a half sine): the overlap bound is tightened by that factor, and a
# run that overlapped the target by more than OVERLAP_TOL d_p at any step is still flagged.
WATCH_TE = 0.5


def watch_steps(m) -> int:
    """steps between two readings of the run watch at the model's time step"""
    return max(1, int(round(WATCH_TE / m.dt_over_te)))


def overlap_tol(m, every: int) -> float:
    """the bound on the sampled overlap (in d_p) that keeps OVERLAP_TOL on the true one"""
    T = m.contact_time("target")
    return OVERLAP_TOL * math.cos(min(math.pi / 2, math.pi * every * m.dt / (2 * T)))


def watch_run(code: str, forces: pd.DataFrame, d_p: float, watch: pd.DataFrame = None) -> dict:
    """the instability indicators of one run from its log (``watch``: the sampled watch of
    LIGGGHTS and YADE, else LAMMPS' per-step force log): the largest kinetic energy over the first reading's
    (the atoms' for LIGGGHTS: the same ratio for rigid bodies), and the deepest sub-particle
    overlap with the target over d_p."""
    w = forces if watch is None else watch
    ke = w.ke.to_numpy()
    if code != "yade":
        overlap = max(0.0, -float(w.gapmin.min()))
    else:
        overlap = float(w.overlap.max())
    ke0 = ke[0] if len(ke) and ke[0] > 0 else float("nan")
    return {"ke_max_over_ke0": float(np.max(ke) / ke0) if len(ke) else float("nan"),
            "max_target_overlap_over_dp": overlap / d_p}


def prepare(grain: str, alpha: float, scale: str, model, work: str, packing=None):
    """the packing of the case, moving at v0, placed above the target; files for the code.

    packing: a given packing (e.g. one grain, harness/packing.single_grain) instead of the
    slug of the scale; bonded grains get their connectors (harness/bonds.connect)."""
    from . import bonds, slug
    from .packing import Packing
    if packing is None:
        spec = slug.spec_for(model.shape, scale, model.seed)
        src = slug.get(spec, progress=lambda s: None)
        p = Packing.read(src)
    else:
        p, src = packing, "given"
        ext = np.ptp(p.pos, axis=0) + 2 * p.radius.max()
        spec = GivenSpec(slug_D=float(max(ext[0], ext[1])), slug_L=float(ext[2]),
                         seed=model.seed)
    if model.bonded:
        p = bonds.connect(p)
    r = p.radius[0]
    p.pos = place_slug(p.pos, r, alpha, GAP_OVER_DP * 2 * r)
    p.vel = np.tile([0.0, 0.0, -model.v0], (p.n_sub, 1))
    n, _ = frame(alpha)
    halves = half_triangles(alpha)
    files = {}
    for h, tris in halves.items():
        files[h] = os.path.join(work, f"half_{h}.stl")
        write_stl(files[h], tris, n)
    allv = np.vstack([p.pos] + [np.array(t).reshape(-1, 3) for t in halves.values()])
    box = list(zip(allv.min(axis=0) - 8 * r, allv.max(axis=0) + 8 * r))  # slug and target
    return spec, src, p, files, box


@dataclass(frozen=True)
class GivenSpec:
    """the size of a given packing, where a slug's spec would be"""
    slug_D: float
    slug_L: float
    seed: int

    def key(self):
        return None


MS_STRETCH = 0.25 / 0.16  # multisphere slugs: inserted at volume fraction 0.16, not 0.25


def _prime_at_least(n: int) -> int:
    """LIGGGHTS' random seeds must be primes above 10000."""
    while any(n % k == 0 for k in range(2, int(n ** 0.5) + 1)):
        n += 1
    return n


def multisphere_scene(grain: str, alpha: float, spec, model, work: str, box) -> dict:
    """-var values of in.slug_impact_multisphere: the grain template (exact mass and inertia of
    harness/grains.py) and the insertion cylinder, of the slug's diameter and MS_STRETCH times
    its length, whose lowest rim point is GAP_OVER_DP d_p from the target."""
    from .grains import inertia_tensor
    m = model
    off = body_offsets(grain, m.d_p)
    J = inertia_tensor(off, m.d_p, m.rho_p)
    spheres = " ".join(f"{float(c)!r}" for row in off for c in (*row, m.d_p / 2))
    # three different primes: LIGGGHTS refuses a template, distribution and insertion that
    # share a seed
    s_t = _prime_at_least(10007 + 1000 * spec.seed)
    s_d = _prime_at_least(s_t + 1)
    seed = _prime_at_least(s_d + 1)
    template = os.path.join(work, "template.in")
    with open(template, "w") as f:
        f.write(f"fix pts all particletemplate/multisphere {s_t} atom_type 1 density constant "
                f"{m.rho_p!r} nspheres {len(off)} ntry 1000000 spheres {spheres} type 1 "
                f"mass {m.m_grain!r} inertia_tensor "
                + " ".join(repr(float(J[i, j])) for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))
                + " use_density\n"
                f"fix pdd all particledistribution/discrete {s_d} 1 pts 1.0\n")
    n, _ = frame(alpha)
    R, Lz = spec.slug_D / 2, spec.slug_L * MS_STRETCH
    zs0 = (GAP_OVER_DP * m.d_p + R * n[1]) / n[2]          # rim point (0, -R, zs0) at the gap
    zs1 = zs0 + Lz
    (x0, x1), (y0, y1), (z0, z1) = box
    r = m.d_p / 2
    lo = [min(x0, -R - 8 * r), min(y0, -R - 8 * r), min(z0, zs0 - 8 * r)]
    hi = [max(x1, R + 8 * r), max(y1, R + 8 * r), max(z1, zs1 + 8 * r)]
    top = R * n[1] + zs1 * n[2]                              # farthest rim point from the plane
    return {"template": template, "n_grains": spec.model.n_grains, "seed": seed, "v0": m.v0,
            "rs": R, "zs0": zs0, "zs1": zs1, "stretch": MS_STRETCH,
            "xlo": lo[0], "xhi": hi[0], "ylo": lo[1], "yhi": hi[1], "zlo": lo[2], "zhi": hi[2],
            "t_tail": top / n[2] / m.v0 + 2 * spec.slug_D / m.v0,
            "box": list(zip(lo, hi))}


SNAP_DTBAR = 0.02       # snapshots (figures 5, 7) every 0.02 L/v0; the nearest kept per asked time


def contact_time(alpha: float, v0: float, d_p: float) -> float:
    """the instant of first contact (t = 0 of the paper's normalised time): the slug starts
    GAP_OVER_DP d_p from the plane and closes on it at v0 sin(alpha)."""
    return GAP_OVER_DP * d_p / (v0 * frame(alpha)[0][2])


def read_snapshots(code: str, work: str):
    """{step: DataFrame(grain, x, y, z, vx, vy, vz)} of the snapshot files in ``work``; the
    velocity is the grain's (the mean of its sub-particles' for LIGGGHTS rigid bodies)."""
    out = {}
    for f in os.listdir(work):
        m = re.match(r"snap\.(\d+)\.(dump|csv)$", f)
        if not m:
            continue
        path = os.path.join(work, f)
        if code == "liggghts":
            a = np.loadtxt(path, skiprows=9, ndmin=2)
            df = pd.DataFrame(a[:, 1:], columns=["grain", "x", "y", "z", "vx", "vy", "vz"])
            df["grain"] = df.grain.astype(int) - 1
            for c in ("vx", "vy", "vz"):
                df[c] = df.groupby("grain")[c].transform("mean")
        else:
            df = pd.read_csv(path)
        out[int(m.group(1))] = df
    return out


def last_whole_chunk(log: str, n_atoms: int):
    """(step, slug momentum) of the last chunk line of a LIGGGHTS/LAMMPS run loop
    (impact_run.in: step atoms vmax lavg px py pz) with every atom still in the box, where the
    momentum balance closes; (0, None) when there is none"""
    chunks = [tuple(map(float, x.split())) for x in re.findall(
        r"^\s*(\d+\s+\d+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+)\s*$", log, re.M)]
    whole = [c for c in chunks if int(c[1]) == n_atoms]
    return (int(whole[-1][0]), np.array(whole[-1][4:7])) if whole else (0, None)


def _run_lammps(p, m, alpha, work, dt, chunk, max_chunks, t_tail, I0, np_, tune):
    """bonded grains in LAMMPS (lammps_decks/in.bonded_impact), in the target's frame (rows of
    R: x, t, n), forces and momenta rotated back"""
    from dataclasses import replace
    from . import codes, mapping
    n, t = frame(alpha)
    R = np.vstack([[1.0, 0.0, 0.0], t, n])
    q = replace(p, pos=p.pos @ R.T, vel=p.vel @ R.T)
    W, Lt = target_size(alpha)
    r = float(p.radius.max())
    # LAMMPS aborts when one sphere of a live bond leaves the box: grains (molecules) outside
    # the keep block are deleted after every chunk, and the box has room for a chunk's flight
    fly = 2.0 * m.v0 * chunk * dt
    keep_lo = np.minimum(q.pos.min(axis=0), [-W / 2, -Lt / 2, 0.0]) - 8 * r
    keep_hi = np.maximum(q.pos.max(axis=0), [W / 2, Lt / 2, 0.0]) + 8 * r
    data = os.path.join(work, "slug.data")
    q.write_lammps_data(data, list(zip(keep_lo - fly, keep_hi + fly)), style="bpm/sphere")
    files = {k: os.path.join(work, k) for k in ("forces.txt", "final.dump", "bonds.dump")}
    args = ["-in", os.path.join(codes.LAMMPS_DECKS, "in.bonded_impact"), "-echo", "none",
            "-log", "none"] + codes.var_args({
                "deck_dir": codes.LAMMPS_DECKS, "data": data, "dt": dt,
                "skin": tune["skin_over_dp"] * 2 * r,
                "ghost_cut": 2 * 2 * r, "hw": W / 2, "hl": Lt / 2, "chunk": chunk,
                **{f"keep_{a}{e}": v[k] for e, v in (("lo", keep_lo), ("hi", keep_hi))
                   for k, a in enumerate("xyz")},
                "max_chunks": max_chunks, "v_tol": V_TOL * m.v0, "imp_tol": IMP_TOL * I0,
                "t_tail": t_tail, "forces": files["forces.txt"], "final": files["final.dump"],
                "bonds_out": files["bonds.dump"], **mapping.lammps_bond_vars(m),
                **mapping.lammps_vars(m)})
    res = codes.run("lammps", args, cwd=work, log_path=os.path.join(work, "log"),
                    timeout=6 * 3600, np=np_)
    forces = pd.read_csv(files["forces.txt"], sep=r"\s+", engine="c")
    for h in ("b", "u"):   # to the lab frame
        cols = [f"f{h}{c}" for c in "xyz"]
        forces[cols] = forces[cols].to_numpy() @ R
    with open(files["final.dump"]) as f:   # every grain may have left the box
        rows = f.read().splitlines()[9:]
    fin = np.array([[float(v) for v in x.split()] for x in rows if x.strip()]).reshape(-1, 5)
    step_b, p_slug = last_whole_chunk(res.log, p.n_sub)
    p_final = p_slug @ R if p_slug is not None else None
    got_v = re.search(r"LAMMPS \(([^)]+)\)", res.log)
    version = "LAMMPS " + (got_v.group(1) if got_v else codes.version("lammps"))
    # the connectors broken during the run (bond_style store/local), as atom-id pairs
    broken = set()
    if os.path.exists(files["bonds.dump"]):
        with open(files["bonds.dump"]) as f:
            for block in f.read().split("ITEM: ENTRIES")[1:]:
                for x in block.splitlines()[1:]:
                    if x.startswith("ITEM"):
                        break
                    a, b = (int(float(v)) - 1 for v in x.split()[:2])
                    broken.add((min(a, b), max(a, b)))
    bond_state = pd.DataFrame({"i": p.bonds[:, 0], "j": p.bonds[:, 1],
                               "breakable": p.bonds[:, 2],
                               "intact": [int((min(i, j), max(i, j)) not in broken)
                                          for i, j, _ in p.bonds]})
    return (forces, fin, p_final, p.n_sub, step_b, "IMPACT OVER" in res.log, version,
            bond_state, res)


def validate_case(code: str, grain: str, alpha: float, m) -> None:
    """every check a case passes before any code runs (ParameterError names what is wrong)"""
    from . import mapping
    from .params import ParameterError
    if m.grain != grain:
        # the model's sub-particle size, mass and time step are the grain's (section 2.1)
        raise ParameterError(f"parameter grain: the model is for {m.grain!r}, the case for "
                             f"{grain!r} (make_model(grain=...))")
    if code == "liggghts-ms" and grain == "sphere":
        raise ParameterError("parameter grain: sphere is not allowed with code liggghts-ms "
                             "(multisphere bodies are for rods and cubes; allowed: rod2, rod3, "
                             "rod4, cube8)")
    if m.bonded and code not in ("yade", "lammps"):
        raise ParameterError(f"parameter grain: {grain} (connectors) runs with code yade or "
                             f"lammps, not {code} (LIGGGHTS-PUBLIC has no breakable bond)")
    if code == "lammps" and not m.bonded:
        raise ParameterError(f"code lammps runs the bonded grains (rod3-bonded, cube8-bonded ...),"
                             f" not {grain}: the rigid grains' second code is liggghts")
    if abs(m.alpha - alpha) > 1e-12:   # the summary's parameters must describe the scene
        raise ParameterError(f"parameter alpha: the model has {m.alpha:g} deg, the case "
                             f"{alpha:g} deg (make_model(alpha=...))")
    if code == "yade":
        mapping.yade_values(m)
        if m.bonded:
            mapping.yade_bond_values(m)
    elif code == "lammps":
        mapping.lammps_bond_vars(m)


def fracture_summary(p, bond_state: pd.DataFrame) -> dict:
    """psi, the fraction of fragmented grains (section 4.2: a rod with at least one connector
    failed, a cube with all four beams failed; both are 'the grain is in more than one piece'),
    from the connectors' state at the end of the run (rows in packing.bonds order)."""
    from . import bonds
    if len(bond_state) != len(p.bonds) or not (
            (bond_state[["i", "j"]].to_numpy() == p.bonds[:, :2]).all()):
        raise ValueError("the code's bond state does not list the packing's connectors in order")
    intact = bond_state.intact.to_numpy().astype(bool)
    pieces = bonds.fragment_counts(p, intact)
    out = {"n_bonds_initial": int(len(p.bonds)),
           "n_bonds_breakable": int(p.bonds[:, 2].sum()),
           "n_bonds_broken": int((~intact).sum()),
           "psi": float((pieces > 1).mean()),
           "fragments_per_grain": {str(k): int(v) for k, v in
                                   zip(*np.unique(pieces, return_counts=True))}}
    if "u_p_over_L" in bond_state:
        live = bond_state[intact & (bond_state.breakable == 1)]
        out["max_plastic_rotation"] = float(live.theta_p.max()) if len(live) else 0.0
    return out


# execution settings that change how fast a code finds its contacts, not what it computes
# (make bench, "tune": the speed each buys and the momenta against the seed spread); not
# part of a result's key. LIGGGHTS/LAMMPS: neighbour skin and bin size in d_p; YADE: the
# collider's verletDist (negative: a fraction of the smallest radius; YADE's default -0.5).
TUNING = {"skin_over_dp": (0.3, 0.02, 2.0), "binsize_over_dp": (2.6, 0.5, 10.0),
          "verlet_dist": (-0.5, -2.0, -0.02)}


def tuning_values(tuning=None) -> dict:
    """the execution settings with the defaults filled in; unknown names and values outside
    their range are refused before anything runs"""
    from .params import ParameterError
    out = {k: v[0] for k, v in TUNING.items()}
    for k, v in (tuning or {}).items():
        if k not in TUNING:
            raise ParameterError(f"tuning {k!r}: allowed {', '.join(TUNING)}")
        lo, hi = TUNING[k][1:]
        if not lo <= float(v) <= hi:
            raise ParameterError(f"tuning {k} = {v}: outside the allowed range [{lo}, {hi}]")
        out[k] = float(v)
    return out


def run_case(code: str, grain: str, alpha: float, scale: str, model, out_dir: str,
             max_time_over_L: float = 4.0, snap_tbar=(), extra=None, packing=None,
             np=None, tuning=None, yade_wrapper=None) -> dict:
    """run one impact; write out_dir/summary.json and out_dir/forces.csv (and, for each
    normalised time in snap_tbar, out_dir/snap_<tbar>.csv); return the summary. A code that
    crashes gives a summary with status 'failed', the reason and the tail of its log.
    np: MPI ranks (LIGGGHTS, LAMMPS) or threads (YADE); default $DEM_NP or 1.
    yade_wrapper: experiments only (harness/experiments.py): a script in yade_scripts/ that
    changes the scene for this run and then runs it (recorded in the summary)."""
    from . import codes
    from .io import write_json
    np_ = codes.ranks(np)     # refused before anything runs
    tune = tuning_values(tuning)
    if tuning:
        extra = {**(extra or {}), "tuning": tune}
    if yade_wrapper:
        if code != "yade" or tune["verlet_dist"] != TUNING["verlet_dist"][0]:
            raise ValueError("yade_wrapper: YADE runs only, without tuning")
        extra = {**(extra or {}), "yade_wrapper": yade_wrapper}
    try:
        return _run_case(code, grain, alpha, scale, model, out_dir, max_time_over_L,
                         snap_tbar, extra, packing, np_, tune, yade_wrapper)
    except codes.CodeError as exc:
        status, reason = "failed", str(exc).splitlines()[0]
        if code == "lammps" and re.search(r"Bond atoms \d+ \d+ missing", exc.log_tail or ""):
            # the box leaves a sphere a chunk's flight at 2 v0: one that outran it gained
            # energy, and LAMMPS aborts on a live bond whose sphere is gone
            status, reason = "unstable", ("a bonded sphere left the box within one chunk, "
                                          "faster than 2 v0 (LAMMPS aborted: bond atoms "
                                          "missing): the run blew up")
        s = {"code": code, "grain": grain, "alpha_deg": alpha, "scale": scale,
             "seed": model.seed, "parameters": model.record(), "status": status,
             "reason": reason, "log_tail": exc.log_tail, **(extra or {})}
        os.makedirs(out_dir, exist_ok=True)
        write_json(os.path.join(out_dir, "summary.json"), s)
        return s


_TIMER = re.compile(r"^(\w+)\s+time \(%\) = (\S+)", re.M)


def liggghts_timers(log: str) -> dict:
    """LIGGGHTS' own breakdown of its loop time (the table after each run command), summed
    over the chunks: seconds in the pair forces, neighbour lists, communication, output and
    "Other" (LIGGGHTS 3.8 has no Modify line: the fixes, i.e. rigid bodies, walls and the
    averaging, count there); {} when the log has none"""
    out = {}
    for name, sec in _TIMER.findall(log):
        out[name] = out.get(name, 0.0) + float(sec)
    return out


def _run_case(code, grain, alpha, scale, model, out_dir, max_time_over_L, snap_tbar, extra,
              packing=None, np_=1, tune=None, yade_wrapper=None):
    tune = tune or tuning_values()
    import tempfile
    import time
    from . import codes, mapping
    from .io import atomic_write, write_gz, write_json
    t_case = time.perf_counter()
    m = model
    validate_case(code, grain, alpha, m)
    with tempfile.TemporaryDirectory(prefix=f"impact-{code}-") as work:
        spec, src, p, stl, box = prepare(grain, alpha, scale, m, work, packing)
        n, _ = frame(alpha)
        I0 = float(p.masses.sum()) * m.v0
        dt = m.dt
        W, Lt = target_size(alpha)
        # a bound, not the end (the codes end the run when nothing approaches the target)
        t_max = max_time_over_L * (spec.slug_L + Lt / 2) / m.v0
        chunk = chunk_steps(m)
        max_chunks = int(math.ceil(t_max / (dt * chunk)))
        # the slug's tail reaches the target plane by then (its far end, at v0)
        t_tail = float((p.pos @ n).max() / n[2] / m.v0 + 2 * spec.slug_D / m.v0)
        t_c = contact_time(alpha, m.v0, 2 * p.radius[0])
        timers = {}     # the code's own breakdown of its time, where it prints one
        watch_log, watch_every = None, 1   # the watch file, read every few steps (not LAMMPS)
        snap_every = int(round(SNAP_DTBAR * spec.slug_L / m.v0 / dt)) if snap_tbar else 0
        # YADE writes only the steps of LIGGGHTS' dumps nearest the times asked for
        snap_steps = sorted({snap_every * int(round((t_c + tb * spec.slug_L / m.v0) / dt
                                                    / snap_every)) for tb in snap_tbar})
        t0 = time.perf_counter()
        if code in ("liggghts", "liggghts-ms"):
            ms = code == "liggghts-ms"
            forces_path = os.path.join(work, "forces.txt")
            watch_path = os.path.join(work, "watch.txt")
            watch_every = watch_steps(m)
            final = os.path.join(work, "final.dump")
            if ms:
                scene = multisphere_scene(grain, alpha, spec, m, work, box)
                box, t_tail = scene.pop("box"), scene["t_tail"]
                deck, integrator = "in.slug_impact_multisphere", "multisphere"
            else:
                scene = {"data": os.path.join(work, "slug.data"), "t_tail": t_tail}
                p.write_lammps_data(scene["data"], box, style="hybrid granular molecular", ntypes=2)
                deck = "in.slug_impact"
                integrator = "sphere" if p.n_sub == p.n_grains else "rigid"
            args = ["-in", os.path.join(codes.LIGGGHTS_DECKS, deck), "-echo", "none",
                    "-log", "none"] + codes.var_args({
                        "deck_dir": codes.LIGGGHTS_DECKS, "integrator": integrator,
                        "half_b": stl["b"], "half_u": stl["u"], "dt": dt,
                        "skin": tune["skin_over_dp"] * 2 * p.radius[0],
                        "binsize": tune["binsize_over_dp"] * 2 * p.radius[0],
                        "chunk": chunk, "max_chunks": max_chunks, "nx": n[0], "ny": n[1],
                        "nz": n[2], "v_tol": V_TOL * m.v0, "hw": W / 2, "hl": Lt / 2,
                        "imp_tol": IMP_TOL * I0, "snap_every": snap_every, "snap_dir": work,
                        "forces": forces_path, "watch": watch_path,
                        "watch_every": watch_every, "final": final, **scene,
                        **mapping.liggghts_vars(m)})
            # multisphere: its own insertion, which MPI would change (docs/code-facts.md): one rank
            res = codes.run("liggghts", args, cwd=work, log_path=os.path.join(work, "log"),
                            timeout=6 * 3600, np=1 if ms else np_)
            n_atoms, scale_p = p.n_sub, 1.0
            if ms:
                # what the insertion made: the slug's mass and I0 follow from the grain count
                got = re.search(r"INSERTED (\S+) ATOMS, MASS (\S+)", res.log)
                n_atoms = int(float(got.group(1))) if got else 0
                n_ins = n_atoms // (p.n_sub // p.n_grains)
                I0 = n_ins * m.m_grain * m.v0
                # every atom of a multisphere body carries the same mass, so the atoms'
                # mean velocity is the bodies' and mass(all) vcm(all) scales to the momentum
                scale_p = n_ins * m.m_grain / float(got.group(2)) if got else float("nan")
                ms_info = {"grains_wanted": spec.model.n_grains, "grains_inserted": n_ins,
                           "insertion_stretch": MS_STRETCH,
                           "volume_fraction": spec.volume_fraction * n_ins / spec.model.n_grains
                           / MS_STRETCH}
            forces = pd.read_csv(forces_path, sep=" ", engine="c")  # fix print: single spaces
            watch_log = pd.read_csv(watch_path, sep=" ", engine="c")
            fin = np.loadtxt(final, skiprows=9, ndmin=2)
            n_final = len(fin)
            # the balance closes at the last chunk with every grain still in the box
            step_b, p_slug = last_whole_chunk(res.log, n_atoms)
            p_final = scale_p * p_slug if p_slug is not None else None
            finished = "IMPACT OVER" in res.log
            # the run's own banner (probing the executable again costs 0.4 s a run)
            got_v = re.search(r"\(Version ([^,)]+)", res.log)
            version = got_v.group(1) if got_v else codes.version("liggghts")
            timers = liggghts_timers(res.log)
        elif code == "yade":
            pk = os.path.join(work, "slug.csv")
            p.write(pk)
            halves = os.path.join(work, "halves.txt")
            with open(halves, "w") as f:
                for h, tris in half_triangles(alpha).items():
                    for tri in tris:
                        f.write(h + " " + " ".join(repr(float(c)) for v in tri for c in v) + "\n")
            v = mapping.yade_values(m)
            script = "slug_impact.py"
            if m.bonded:   # every sub-particle a sphere, connectors between them
                script = "bonded_impact.py"
                p.write(pk)  # with FILE.bonds.csv
                v.update(mapping.yade_bond_values(m), bonds=pk + ".bonds.csv")
            watch_every = watch_steps(m)
            row = {"description": "case", "packing": pk, "halves": halves, **v, "vz": -m.v0,
                   "nx": n[0], "ny": n[1], "nz": n[2], "vTol": V_TOL * m.v0, "hw": W / 2,
                   "hl": Lt / 2, "tTail": t_tail, "impTol": IMP_TOL * I0, "dt": dt,
                   "chunk": chunk, "maxChunks": max_chunks, "outdir": work,
                   "watchEvery": watch_every,
                   "snapSteps": ":".join(map(str, snap_steps)) or "none"}
            table = os.path.join(work, "case.table")
            with open(table, "w") as f:
                f.write(" ".join(row) + "\n" + " ".join(
                    str(x) if isinstance(x, str) else repr(float(x)) for x in row.values()) + "\n")
            scene = [os.path.join(codes.YADE_SCRIPTS, script), table]
            if tune["verlet_dist"] != TUNING["verlet_dist"][0]:   # the bench's tuning only
                scene = [os.path.join(codes.YADE_SCRIPTS, "tuned.py"),
                         f"verletDist={tune['verlet_dist']!r}"] + scene
            if yade_wrapper:                                      # experiments only
                scene = [os.path.join(codes.YADE_SCRIPTS, yade_wrapper)] + scene
            res = codes.run("yade", ["-n", "-x"] + scene, cwd=work,
                            log_path=os.path.join(work, "log"), timeout=6 * 3600, np=np_)
            if m.bonded:
                bond_state = pd.read_csv(os.path.join(work, "case.bonds.csv"))
            forces = pd.read_csv(os.path.join(work, "case.forces.csv"))
            watch_log = pd.read_csv(os.path.join(work, "case.watch.csv"))
            fin = pd.read_csv(os.path.join(work, "case.final.csv"))
            p_final = (fin[["vx", "vy", "vz"]].to_numpy() * fin[["mass"]].to_numpy()).sum(axis=0)
            n_atoms = n_final = p.n_sub  # YADE loses nothing: there is no box
            step_b = int(forces.step.max())
            finished = "IMPACT OVER" in res.log
            version = codes.version("yade")
        elif code == "lammps":
            forces, fin, p_final, n_atoms, step_b, finished, version, bond_state, res = \
                _run_lammps(p, m, alpha, work, dt, chunk, max_chunks, t_tail, I0, np_, tune)
            n_final = len(fin)
        else:
            raise ValueError(f"code {code!r}: allowed yade, liggghts, liggghts-ms, lammps")
        wall = time.perf_counter() - t0
        snaps = read_snapshots(code, work) if snap_every else {}
        log_tail = "\n".join(res.log.strip().splitlines()[-15:])
    mom = momenta(forces, dt, I0)
    p_initial = np.array([0.0, 0.0, -I0])
    # momentum balance: the target's impulse up to step_b is minus the slug's momentum change
    # (step_b: the end, or the last check with every grain in the box)
    F_all = target_force(forces)
    F = F_all[forces.step.to_numpy() <= step_b]
    impulse = F.sum(axis=0) * dt
    if code != "yade" and len(F):
        # velocity Verlet: full-step velocities carry only half of the last step's force
        # (YADE's leap-frog velocities are half-step ones and carry all of it)
        impulse -= 0.5 * F[-1] * dt
    balance = float(np.linalg.norm(impulse + (p_final - p_initial))) / I0 \
        if p_final is not None else float("nan")
    watch = watch_run(code, forces, m.d_p, watch_log)
    tol_overlap = OVERLAP_TOL if watch_log is None else overlap_tol(m, watch_every)
    # a run cut by the time bound still counts when the transmitted momentum has stopped
    # changing: grains rebounding into the incoming slug keep touching the target with small
    # impulses for a long time at study scale and beyond (measured: 0.3% of I0 over 1.2 ms)
    last = forces.step.to_numpy() > forces.step.max() - TAIL_CHUNKS * chunk
    tail_I = float(np.linalg.norm(F_all[last].sum(axis=0))) * dt / I0
    tail = {"converged": bool(tail_I <= TAIL_TOL), "impulse_over_I0": tail_I}
    status, reason = "ok", ""
    if not (np.all(np.isfinite(forces.to_numpy())) and
            (watch_log is None or np.all(np.isfinite(watch_log.to_numpy())))):
        status, reason = "unstable", "NaN in the target force or the kinetic energy"
    elif watch["ke_max_over_ke0"] > 1 + KE_TOL:
        status, reason = "unstable", (f"kinetic energy rose to {watch['ke_max_over_ke0']:.4f} "
                                      f"of its initial value (allowed 1 + {KE_TOL:g})")
    elif watch["max_target_overlap_over_dp"] > tol_overlap:
        status, reason = "unstable", (f"a sub-particle overlapped the target by "
                                      f"{watch['max_target_overlap_over_dp']:.2f} d_p (allowed "
                                      f"{tol_overlap:.3g} d_p: the linear law means nothing "
                                      f"beyond {OVERLAP_TOL:g} d_p)")
    elif not finished and not tail["converged"]:
        status, reason = "failed", (f"the impact did not end within the time bound and the "
                                    f"target took {tail['impulse_over_I0']:.1e} I0 over its last "
                                    f"{TAIL_CHUNKS} chunks (a result needs below {TAIL_TOL:g})")
    elif not balance <= BALANCE_TOL:
        status, reason = "unstable", (f"target impulse and slug momentum change differ by "
                                      f"{balance:.2e} I0 (allowed {BALANCE_TOL:g})")
    summary = {
        "code": code, "code_version": version, "grain": grain, "alpha_deg": alpha,
        "scale": scale, "parameters": m.record(), "seed": spec.seed, "packing": src,
        "packing_key": spec.key(), "dt": dt, "dt_over_te": m.dt_over_te,
        "steps": int(forces.step.max()), "n_grains": n_atoms // (p.n_sub // p.n_grains),
        "n_subparticles": n_atoms,
        "I0": I0, "t_contact": t_c, "wall_s": wall, "cpu_s": res.cpu_s,
        **({"code_timers_s": timers} if timers else {}),
        "ranks": 1 if code == "liggghts-ms" else np_,
        "max_rss_mb": res.max_rss_mb, "scene_version": SCENE_VERSION,
        "end_test": {"v_tol_over_v0": V_TOL, "impulse_tol_over_I0": IMP_TOL,
                     "chunk_steps": chunk, "t_tail": t_tail,
                     "ended_by": "the end test" if finished else
                     "the time bound, momentum converged" if tail["converged"] else
                     "the time bound", "last_chunks_impulse_over_I0": tail_I}, "status": status, "reason": reason,
        "momentum_balance_error": balance, "momentum_balance_step": step_b, **watch,
        "watch": {"every_steps": watch_every, "overlap_tol_over_dp": tol_overlap},
        "IT_error_if_logged_every_k_steps": sampling_errors(forces, dt),
        "subparticles_left_box": n_atoms - n_final, **mom, **(extra or {}),
    }
    if m.bonded:
        summary.update(fracture_summary(p, bond_state))
    if code == "liggghts-ms":
        summary.update(packing=f"LIGGGHTS fix insert/pack, seed {scene['seed']}",
                       packing_key=None, multisphere=ms_info)
    if status != "ok" or yade_wrapper:     # a wrapper reports at the log's end (timed.py)
        summary["log_tail"] = log_tail
    os.makedirs(out_dir, exist_ok=True)
    if snaps:
        t_ref = spec.slug_L / m.v0
        steps = np.array(sorted(snaps))
        tbars = (steps * dt - t_c) / t_ref
        summary["snapshots"] = []
        for want in snap_tbar:
            k = int(np.argmin(np.abs(tbars - want)))
            name = f"snap_{want:.2f}.csv.gz"
            df = snaps[steps[k]]
            df.insert(0, "tbar", tbars[k])
            write_gz(os.path.join(out_dir, name), df.to_csv(index=False, float_format="%.6g"))
            summary["snapshots"].append({"tbar_asked": want, "tbar": float(tbars[k]),
                                         "step": int(steps[k]), "file": name})
    atomic_write(os.path.join(out_dir, "forces.csv"),
                 time_series(forces, dt, I0).to_csv(index=False))
    # the cost outside the solver: packing I/O, templating, parsing, writing (benchmarks)
    summary["solver_s"] = res.wall_s
    summary["harness_s"] = time.perf_counter() - t_case - res.wall_s
    write_json(os.path.join(out_dir, "summary.json"), summary)
    return summary
