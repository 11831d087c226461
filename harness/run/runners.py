"""One runner per code: each takes the same prepared scene (:class:`Setup`), launches its code
on it and returns the same record (:class:`Run`): the per-step forces on the two halves, the
sampled watch, the slug's final momentum where the balance closes, and the provenance."""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field, replace
from typing import Optional

import numpy as np
import pandas as pd

from . import codes, plugin
from ..model import mapping, vec
from . import energy
from .scene import (MS_STRETCH, frame, half_triangles, multisphere_scene, target_rows,
                    target_size)
from .watch import watch_steps

V_TOL = 0.01            # impact over when no grain approaches faster than V_TOL v0 ...
IMP_TOL = 1e-6          # ... and the target took less than IMP_TOL I0 in a chunk ...
TIMEOUT_S = 6 * 3600
# execution settings that change how fast a code finds its contacts, not what it computes
# (make bench, "tune": the speed each buys and the momenta against the seed spread); not
# part of a result's key. LIGGGHTS/LAMMPS: neighbour skin and bin size in d_p; YADE: the
# collider's verletDist (negative: a fraction of the smallest radius; YADE's default -0.5).
TUNING = {"skin_over_dp": (0.3, 0.02, 2.0), "binsize_over_dp": (2.6, 0.5, 10.0),
          "verlet_dist": (-0.5, -2.0, -0.02)}


# settings adopted per code and grain where make bench measured a gain with I_T/I0 moved less
# than the seed spread (results/bench/watch_cut_paper.csv: LIGGGHTS' paper-scale cubes with
# skin 0.5 d_p; docs/throughput.md); like every setting here, not part of a result's key
SHAPE_TUNING = {("liggghts", "cube8"): {"skin_over_dp": 0.5}}


def global_tuning() -> dict:
    """the settings before any per-grain choice (the benchmark's reference)"""
    return {k: v[0] for k, v in TUNING.items()}


def tuning_values(tuning=None, code=None, grain=None) -> dict:
    """the execution settings: the defaults, the code and grain's adopted ones
    (SHAPE_TUNING), then those given; unknown names and values outside their range are
    refused before anything runs"""
    from ..model.params import ParameterError
    out = {**global_tuning(), **SHAPE_TUNING.get((code, grain), {})}
    for k, v in (tuning or {}).items():
        if k not in TUNING:
            raise ParameterError(f"tuning {k!r}: allowed {', '.join(TUNING)}")
        lo, hi = TUNING[k][1:]
        if not lo <= float(v) <= hi:
            raise ParameterError(f"tuning {k} = {v}: outside the allowed range [{lo}, {hi}]")
        out[k] = float(v)
    return out


@dataclass
class Setup:
    """a case ready to run: the placed packing, its target files and the run's bounds"""
    code: str
    grain: str
    alpha: float
    m: object                 # params.Model
    spec: object              # slug.SlugSpec (or scene.GivenSpec)
    p: object                 # packing.Packing, placed and moving
    stl: dict                 # the halves' STL files
    box: list
    work: str
    I0: float
    chunk: int
    max_chunks: int
    t_tail: float
    snap_every: int
    snap_steps: list
    np_: int
    tune: dict
    yade_wrapper: Optional[str] = None
    mapped: Optional[dict] = None   # the model in the code's terms (impact.validate_case)


@dataclass
class Run:
    """what every runner returns"""
    forces: pd.DataFrame              # step, fbx .. fuz: each half's force, every step
    watch: Optional[pd.DataFrame]     # step, ke, gapmin | overlap (None: in forces)
    watch_every: int
    p_final: Optional[np.ndarray]     # the slug's momentum at step_b (None: unknown)
    step_b: int                       # where the momentum balance closes
    n_atoms: int                      # sub-particles run
    n_final: int                      # ... still in the box at the end
    finished: bool                    # ended by the end test
    version: str
    res: codes.RunResult
    I0: float
    t_tail: float
    timers: dict = field(default_factory=dict)
    bond_state: Optional[pd.DataFrame] = None
    summary: dict = field(default_factory=dict)   # fields of the code's own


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


def last_whole_chunk(log: str, n_atoms: int):
    """(step, slug momentum) of the last chunk line of a LIGGGHTS/LAMMPS run loop
    (impact_run.in: step atoms vmax lavg px py pz) with every atom still in the box, where the
    momentum balance closes; (0, None) when there is none"""
    chunks = [tuple(map(float, x.split())) for x in re.findall(   # bonded: numbonds after
        r"^\s*(\d+\s+\d+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+)(?:\s+\d+)?\s*$", log, re.M)]
    whole = [c for c in chunks if int(c[1]) == n_atoms]
    return (int(whole[-1][0]), np.array(whole[-1][4:7])) if whole else (0, None)


def run_liggghts(s: Setup) -> Run:
    """rigid grains (fix rigid from the shared packing) or LIGGGHTS' own multisphere bodies
    (liggghts-ms, from its own insertion) in liggghts_decks/; bonded grains in the fork"""
    if s.m.bonded:
        return run_liggghts_bonded(s)
    m, p, work = s.m, s.p, s.work
    ms = s.code == "liggghts-ms"
    n, _ = frame(s.alpha)
    W, Lt = target_size(s.alpha)
    files = {k: os.path.join(work, k) for k in ("forces.txt", "watch.txt", "final.dump")}
    every = watch_steps(m)
    if ms:
        scene = multisphere_scene(s.grain, s.alpha, s.spec, m, work, s.box)
        scene.pop("box")
        deck, integrator = "in.slug_impact_multisphere", "multisphere"
    else:
        scene = {"data": os.path.join(work, "slug.data"), "t_tail": s.t_tail}
        p.write_lammps_data(scene["data"], s.box, style="hybrid granular molecular", ntypes=2)
        deck = "in.slug_impact"
        integrator = "sphere" if p.n_sub == p.n_grains else "rigid"
    args = ["-in", os.path.join(codes.LIGGGHTS_DECKS, deck), "-echo", "none",
            "-log", "none"] + codes.var_args({
                "deck_dir": codes.LIGGGHTS_DECKS, "integrator": integrator,
                "half_b": s.stl["b"], "half_u": s.stl["u"], "dt": m.dt,
                "skin": s.tune["skin_over_dp"] * 2 * p.radius[0],
                "binsize": s.tune["binsize_over_dp"] * 2 * p.radius[0],
                "chunk": s.chunk, "max_chunks": s.max_chunks, "nx": n[0], "ny": n[1],
                "nz": n[2], "v_tol": V_TOL * m.v0, "hw": W / 2, "hl": Lt / 2,
                "imp_tol": IMP_TOL * s.I0, "snap_every": s.snap_every, "snap_dir": work,
                "forces": files["forces.txt"], "watch": files["watch.txt"],
                "watch_every": every, "final": files["final.dump"], **scene,
                **s.mapped["contact"]})
    # multisphere: its own insertion, which MPI would change (docs/code-facts.md): one rank
    res = codes.run("liggghts", args, cwd=work, log_path=os.path.join(work, "log"),
                    timeout=TIMEOUT_S, np=1 if ms else s.np_)
    n_atoms, scale_p, I0, extra = p.n_sub, 1.0, s.I0, {}
    if ms:
        # what the insertion made: the slug's mass and I0 follow from the grain count
        got = re.search(r"INSERTED (\S+) ATOMS, MASS (\S+)", res.log)
        n_atoms = int(float(got.group(1))) if got else 0
        n_ins = n_atoms // (p.n_sub // p.n_grains)
        I0 = n_ins * m.m_grain * m.v0
        # every atom of a multisphere body carries the same mass, so the atoms' mean
        # velocity is the bodies' and mass(all) vcm(all) scales to the momentum
        scale_p = n_ins * m.m_grain / float(got.group(2)) if got else float("nan")
        extra = {"packing": f"LIGGGHTS fix insert/pack, seed {scene['seed']}",
                 "packing_key": None,
                 "multisphere": {"grains_wanted": s.spec.model.n_grains, "grains_inserted": n_ins,
                                 "insertion_stretch": MS_STRETCH,
                                 "volume_fraction": s.spec.volume_fraction * n_ins
                                 / s.spec.model.n_grains / MS_STRETCH}}
    forces = pd.read_csv(files["forces.txt"], sep=" ", engine="c")  # fix print: single spaces
    watch = pd.read_csv(files["watch.txt"], sep=" ", engine="c")
    fin = np.loadtxt(files["final.dump"], skiprows=9, ndmin=2)
    # the balance closes at the last chunk with every grain still in the box
    step_b, p_slug = last_whole_chunk(res.log, n_atoms)
    # the run's own banner (probing the executable again costs 0.4 s a run)
    got_v = re.search(r"\(Version ([^,)]+)", res.log)
    return Run(forces=forces, watch=watch, watch_every=every,
               p_final=scale_p * p_slug if p_slug is not None else None, step_b=step_b,
               n_atoms=n_atoms, n_final=len(fin), finished="IMPACT OVER" in res.log,
               version=got_v.group(1) if got_v else codes.version("liggghts"), res=res,
               I0=I0, t_tail=scene["t_tail"], timers=liggghts_timers(res.log), summary=extra)


def run_liggghts_bonded(s: Setup) -> Run:
    """bonded grains in LIGGGHTS_Flexible_Fibers (liggghts_decks/in.bonded_impact): the shared
    packing's sub-particles as free spheres and its connectors as bond_style gran bonds, on
    the rigid scenes' mesh halves"""
    m, p, work = s.m, s.p, s.work
    n, _ = frame(s.alpha)
    W, Lt = target_size(s.alpha)
    r = float(p.radius.max())
    # grains that leave the keep block (the rigid scenes' box) are deleted after every chunk;
    # the box holds a chunk's flight at 2 v0 beyond it (a sphere near a face loses its bonds)
    keep = np.array(s.box)
    fly = 2.0 * m.v0 * s.chunk * m.dt
    data = os.path.join(work, "slug.data")
    p.write_lammps_data(data, [(lo - fly, hi + fly) for lo, hi in keep],
                        style="hybrid granular bond/gran", ntypes=2)
    files = {k: os.path.join(work, k) for k in ("forces.txt", "watch.txt", "final.dump",
                                                "bonds.dump", "escaped.dump")}
    every = watch_steps(m)
    args = ["-in", os.path.join(codes.LIGGGHTS_DECKS, "in.bonded_impact"), "-echo", "none",
            "-log", "none"] + codes.var_args({
                "deck_dir": codes.LIGGGHTS_DECKS, "data": data, "dt": m.dt,
                "skin": s.tune["skin_over_dp"] * 2 * r, "ghost_cut": 2 * 2 * r,
                "half_b": s.stl["b"], "half_u": s.stl["u"],
                "nx": n[0], "ny": n[1], "nz": n[2], "hw": W / 2, "hl": Lt / 2,
                **{f"keep_{a}{e}": keep[k][j] for j, e in enumerate(("lo", "hi"))
                   for k, a in enumerate("xyz")},
                "chunk": s.chunk, "max_chunks": s.max_chunks, "v_tol": V_TOL * m.v0,
                "imp_tol": IMP_TOL * s.I0, "t_tail": s.t_tail, "forces": files["forces.txt"],
                "watch": files["watch.txt"], "watch_every": every, "final": files["final.dump"],
                "bonds_out": files["bonds.dump"], "escaped": files["escaped.dump"],
                "budget": 1, **s.mapped["bond"], **s.mapped["contact"]})
    res = codes.run(codes.LIGGGHTS_FF, args, cwd=work, log_path=os.path.join(work, "log"),
                    timeout=TIMEOUT_S, np=s.np_)
    forces = pd.read_csv(files["forces.txt"], sep=" ", engine="c")
    watch = pd.read_csv(files["watch.txt"], sep=" ", engine="c")
    fin = np.loadtxt(files["final.dump"], skiprows=9, ndmin=2)
    step_b, p_slug = last_whole_chunk(res.log, p.n_sub)
    got_v = re.search(r"\(Version ([^,)]+)", res.log)
    return Run(forces=forces, watch=watch, watch_every=every, p_final=p_slug, step_b=step_b,
               n_atoms=p.n_sub, n_final=len(fin), finished="IMPACT OVER" in res.log,
               version=got_v.group(1) if got_v else codes.version(codes.LIGGGHTS_FF),
               res=res, I0=s.I0, t_tail=s.t_tail, timers=liggghts_timers(res.log),
               bond_state=liggghts_bond_state(p, files["bonds.dump"], files["escaped.dump"]),
               # bond_gran's one shear spring (mapping.liggghts_bond_vars), whatever bond_shear
               summary={"liggghts_deck": "in.bonded_impact", "bond_shear_run": "parallel_bond",
                        "energy_budget": energy.from_liggghts_log(res.log)})


def liggghts_bond_state(p, bonds_path: str, escaped_path: str) -> pd.DataFrame:
    """each connector's state when its grain left the box, or at the end: intact where the
    chunk's bond dump (id1 id2 broken-flag) lists it unbroken at the step its grain was
    deleted (the escape dump: the spheres outside the keep block; a grain goes whole), else at
    the last dump. A broken bond leaves the lists at the next re-neighbouring, so a missing
    one is broken too."""
    listed = {step: {(min(int(a), int(b)) - 1, max(int(a), int(b)) - 1)
                     for a, b, broken in rows if broken == 0}
              for step, rows in codes.dump_blocks(bonds_path)}
    if not listed:
        raise ValueError(f"{bonds_path}: no bond dump was written")
    last = max(listed)
    gone = {}   # grain -> the step it was deleted
    for step, rows in codes.dump_blocks(escaped_path):
        for (a,) in rows:
            gone.setdefault(int(p.grain[int(a) - 1]), step)
    when = [gone.get(int(p.grain[i]), last) for i in p.bonds[:, 0]]
    intact = [int((min(i, j), max(i, j)) in listed.get(w, ())) for (i, j, _), w in
              zip(p.bonds, when)]
    return pd.DataFrame({"i": p.bonds[:, 0], "j": p.bonds[:, 1], "breakable": p.bonds[:, 2],
                         "intact": intact})


def run_yade(s: Setup) -> Run:
    """rigid grains as clumps (yade_scripts/slug_impact.py) or bonded sub-particles
    (yade_scripts/bonded_impact.py), from a parameter table"""
    m, p, work = s.m, s.p, s.work
    n, _ = frame(s.alpha)
    W, Lt = target_size(s.alpha)
    pk = os.path.join(work, "slug.csv")
    p.write(pk)                      # with FILE.bonds.csv for bonded grains
    halves = os.path.join(work, "halves.txt")
    with open(halves, "w") as f:
        for h, tris in half_triangles(s.alpha).items():
            for tri in tris:
                f.write(h + " " + " ".join(repr(float(c)) for v in tri for c in v) + "\n")
    v = dict(s.mapped["contact"])
    script = "slug_impact.py"
    if m.bonded:   # every sub-particle a sphere, connectors between them
        script = "bonded_impact.py"
        v.update(s.mapped["bond"], bonds=pk + ".bonds.csv")
    every = watch_steps(m)
    row = {"description": "case", "packing": pk, "halves": halves, **v, "vz": -m.v0,
           "nx": n[0], "ny": n[1], "nz": n[2], "vTol": V_TOL * m.v0, "hw": W / 2,
           "hl": Lt / 2, "tTail": s.t_tail, "impTol": IMP_TOL * s.I0, "dt": m.dt,
           "chunk": s.chunk, "maxChunks": s.max_chunks, "outdir": work, "watchEvery": every,
           "snapSteps": ":".join(map(str, s.snap_steps)) or "none"}
    table = os.path.join(work, "case.table")
    with open(table, "w") as f:
        f.write(" ".join(row) + "\n" + " ".join(
            str(x) if isinstance(x, str) else repr(float(x)) for x in row.values()) + "\n")
    scene = [os.path.join(codes.YADE_SCRIPTS, script), table]
    if s.tune["verlet_dist"] != TUNING["verlet_dist"][0]:   # the bench's tuning only
        scene = [os.path.join(codes.YADE_SCRIPTS, "tuned.py"),
                 f"verletDist={s.tune['verlet_dist']!r}"] + scene
    if s.yade_wrapper:                                               # experiments only
        scene = [os.path.join(codes.YADE_SCRIPTS, s.yade_wrapper)] + scene
    res = codes.run("yade", ["-n", "-x"] + scene, cwd=work,
                    log_path=os.path.join(work, "log"), timeout=TIMEOUT_S, np=s.np_)
    forces = pd.read_csv(os.path.join(work, "case.forces.csv"))
    fin = pd.read_csv(os.path.join(work, "case.final.csv"))
    return Run(forces=forces, watch=pd.read_csv(os.path.join(work, "case.watch.csv")),
               watch_every=every,
               p_final=(fin[["vx", "vy", "vz"]].to_numpy() * fin[["mass"]].to_numpy()).sum(0),
               step_b=int(forces.step.max()), n_atoms=p.n_sub, n_final=p.n_sub,  # no box
               finished="IMPACT OVER" in res.log, version=codes.version("yade"), res=res,
               I0=s.I0, t_tail=s.t_tail, bond_state=pd.read_csv(os.path.join(work, "case.bonds.csv"))
               if m.bonded else None)


def run_lammps(s: Setup) -> Run:
    """LAMMPS, in the target's frame (rows of R: x, t, n), forces and momenta rotated back:
    bonded grains (lammps_decks/in.bonded_impact with bpm/rotational, or
    in.bonded_impact_plugin with the beam/plastic plugin: the option lammps_bond), or rigid
    grains (in.slug_impact: fix rigid/small, spheres fix nve/sphere)"""
    m, p, work, dt = s.m, s.p, s.work, s.m.dt
    R = target_rows(s.alpha)
    q = replace(p, pos=vec.rotate(p.pos, R), vel=vec.rotate(p.vel, R))
    W, Lt = target_size(s.alpha)
    r = float(p.radius.max())
    # LAMMPS aborts when one sphere of a live bond leaves the box: grains (molecules) outside
    # the keep block are deleted after every chunk, and the box has room for a chunk's flight
    fly = 2.0 * m.v0 * s.chunk * dt
    keep_lo = np.minimum(q.pos.min(axis=0), [-W / 2, -Lt / 2, 0.0]) - 8 * r
    keep_hi = np.maximum(q.pos.max(axis=0), [W / 2, Lt / 2, 0.0]) + 8 * r
    data = os.path.join(work, "slug.data")
    q.write_lammps_data(data, list(zip(keep_lo - fly, keep_hi + fly)),
                        style="bpm/sphere" if m.bonded else "hybrid sphere molecular")
    files = {k: os.path.join(work, k) for k in ("forces.txt", "watch.txt", "final.dump",
                                                 "bonds.dump")}
    every = watch_steps(m)
    if m.bonded:   # bpm/rotational (in.bonded_impact) or the plugin (in.bonded_impact_plugin)
        style = m.options["lammps_bond"]
        deck = mapping.LAMMPS_BOND_DECK[style]
        bond = dict(s.mapped["bond"])
        extra = {"lammps_bond": style, "lammps_deck": deck}
        if style == "plugin":
            extra["plugin_source_hash"] = plugin.source_hash()
    else:          # rigid grains: one body per molecule, single spheres on their own
        deck = "in.slug_impact"
        bond = {"integrator": "sphere" if m.n_sub == 1 else "rigid",
                "binsize": 2 * (2 * r + s.tune["skin_over_dp"] * 2 * r)}
        extra = {"lammps_deck": deck}
    bond["plugin"] = plugin.ensure_built()   # every deck: its fix contact/energy
    args = ["-in", os.path.join(codes.LAMMPS_DECKS, deck), "-echo", "none",
            "-log", "none"] + codes.var_args({
                "deck_dir": codes.LAMMPS_DECKS, "data": data, "dt": dt,
                "skin": s.tune["skin_over_dp"] * 2 * r,
                "ghost_cut": 2 * 2 * r if m.bonded else rigid_ghost_cut(m, r, s.tune),
                "hw": W / 2, "hl": Lt / 2, "chunk": s.chunk,
                **{f"keep_{a}{e}": v[k] for e, v in (("lo", keep_lo), ("hi", keep_hi))
                   for k, a in enumerate("xyz")},
                "max_chunks": s.max_chunks, "v_tol": V_TOL * m.v0, "imp_tol": IMP_TOL * s.I0,
                "t_tail": s.t_tail, "forces": files["forces.txt"],
                "watch": files["watch.txt"], "watch_every": every,
                "final": files["final.dump"],
                **({"bonds_out": files["bonds.dump"]} if m.bonded else {}),
                **bond, **s.mapped["contact"]})
    res = codes.run("lammps", args, cwd=work, log_path=os.path.join(work, "log"),
                    timeout=TIMEOUT_S, np=s.np_)
    got = re.search(r"^PLUGIN BROKEN (\S+)", res.log, re.M)
    if got:   # the plugin's own count (the log's rows are the result: the same number)
        extra["plugin_broken_count"] = int(float(got.group(1)))
    extra["energy_budget"] = energy.from_log(res.log)
    forces = lammps_forces(files["forces.txt"], R)
    extra["force_log_one_row_per_step"] = True
    with open(files["final.dump"]) as f:   # every grain may have left the box
        rows = f.read().splitlines()[9:]
    fin = np.array([[float(v) for v in x.split()] for x in rows if x.strip()]).reshape(-1, 5)
    step_b, p_slug = last_whole_chunk(res.log, p.n_sub)
    got_v = re.search(r"LAMMPS \(([^)]+)\)", res.log)
    watch = pd.read_csv(files["watch.txt"], sep=r"\s+", engine="c")
    return Run(forces=forces, watch=watch, watch_every=every,
               p_final=vec.rotate(p_slug, R.T) if p_slug is not None else None, step_b=step_b,
               n_atoms=p.n_sub, n_final=len(fin), finished="IMPACT OVER" in res.log,
               version="LAMMPS " + (got_v.group(1) if got_v else codes.version("lammps")),
               res=res, I0=s.I0, t_tail=s.t_tail,
               bond_state=_lammps_bond_state(p, files["bonds.dump"]) if m.bonded else None,
               summary=extra)


def lammps_forces(path: str, R: np.ndarray) -> pd.DataFrame:
    """a LAMMPS deck's force log (run in the target's frame, rows of R: x, t, n), one row per
    step, the halves' forces back in the lab frame"""
    forces = one_row_per_step(pd.read_csv(path, sep=r"\s+", engine="c"))
    for h in ("b", "u"):
        cols = [f"f{h}{c}" for c in "xyz"]
        forces[cols] = vec.rotate(forces[cols].to_numpy(), R.T)
    return forces


def one_row_per_step(forces: pd.DataFrame) -> pd.DataFrame:
    """LAMMPS' fix print also prints at each run's setup, so the step that ends one chunk is
    logged twice: once as the step applied it, once recomputed at the next run's setup (with
    the full-step velocities; its first half-kick). Their mean is what the step delivered; summed
    as two rows it was counted twice (docs/code-facts.md: about 1.4e-4 I0 per chunk boundary
    in contact for smoke rods at t_e/10)."""
    if not forces.step.duplicated().any():
        return forces
    return forces.groupby("step", sort=False, as_index=False).mean()


def rigid_ghost_cut(m, r: float, tune: dict) -> float:
    """LAMMPS fix rigid/small needs every atom of a body within its owner's ghost cutoff: the
    grain's extent (its sub-particles' centres across, plus a diameter) and the skin"""
    from ..model.grains import body_offsets
    off = body_offsets(m.grain, m.d_p)
    across = 2.0 * float(np.linalg.norm(off, axis=1).max())
    return across + 2 * r + tune["skin_over_dp"] * 2 * r


def _lammps_bond_state(p, path: str) -> pd.DataFrame:
    """the connectors broken during the run, as atom-id pairs: the first two columns of the
    dump local of bpm's store/local (id1 id2 time) or of the plugin's log (id1 id2 step
    u_p/L theta_p phi_p eps_p)"""
    broken = {(min(a, b) - 1, max(a, b) - 1) for a, b in
              ((int(r[0]), int(r[1])) for r in codes.dump_local_rows(path))}
    return pd.DataFrame({"i": p.bonds[:, 0], "j": p.bonds[:, 1], "breakable": p.bonds[:, 2],
                         "intact": [int((min(i, j), max(i, j)) not in broken)
                                    for i, j, _ in p.bonds]})


RUNNERS = {"liggghts": run_liggghts, "liggghts-ms": run_liggghts, "yade": run_yade,
           "lammps": run_lammps}
