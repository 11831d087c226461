"""The slug construction (issue: the paper's four steps) at smoke scale, and the readers: every
code must see the same slug."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harness.slug import readers, build as slug
from harness.studies import tolerances
from harness.slug.packing import Packing, sidecar_path
from harness.model.params import GRAIN_SHAPES

pytestmark = pytest.mark.codes
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOL = 0.005  # the issue: volume fraction and dimensions within 0.5%


@pytest.fixture(scope="module", params=list(GRAIN_SHAPES))
def packing(request):
    return slug.get(slug.spec_for(request.param, "smoke", 1), progress=lambda s: None)


def test_volume_fraction_dimensions_overlaps(packing):
    side = json.load(open(sidecar_path(packing)))
    assert side["volume_fraction"] == pytest.approx(0.25, rel=TOL)
    assert side["slug_diameter"] == pytest.approx(side["scale_D_target"], rel=TOL)
    assert side["slug_length"] == pytest.approx(side["scale_L_target"], rel=TOL)
    # measured again from the file, not trusted from the sidecar
    p = Packing.read(packing)
    r = p.radius[0]
    D = 2 * (np.hypot(p.pos[:, 0], p.pos[:, 1]).max() + r)
    L = np.ptp(p.pos[:, 2]) + 2 * r
    vf = p.masses.sum() / p.density / (np.pi / 4 * D * D * L)
    assert vf == pytest.approx(0.25, rel=TOL)
    assert slug.max_overlap(p.pos, p.grain, 2 * r) <= 1e-3   # below 0.1% of d_p
    assert np.all(p.vel == 0.0)                                # at rest


def test_grains_are_rigid_copies_of_the_shape(packing):
    p = Packing.read(packing)
    from harness.model.grains import body_offsets, quat_to_matrix
    off = body_offsets(p.shape, 2 * p.radius[0])
    for g in range(0, p.n_grains, 37):
        subs = p.pos[p.grain == g]
        expect = p.centroids[g] + off @ quat_to_matrix(p.quats[g]).T
        assert np.allclose(subs, expect, atol=1e-12)


def test_rods_not_left_aligned():
    """step (i) aligned would give S = 1; the built slug must be far from it, and at the S of
    the random-start packings measured (harness/studies/tolerances.py, packing.S.rod3: the committed
    smoke packing's S, to the spread of the committed rod3 packings' S)."""
    p = Packing.read(slug.get(slug.spec_for("rod3", "smoke", 1), progress=lambda s: None))
    S = p.meta["order_parameter_S"]
    assert abs(S) < 0.3, S
    tolerances.check("packing.S.rod3", S)


@pytest.mark.parametrize("code", ["yade", "liggghts", "lammps"])
def test_every_code_sees_the_same_slug(packing, code):
    e = readers.expected(packing, 100.0)
    s = readers.seen_by(code, packing, 100.0)
    assert s["n_bodies"] == e["n_bodies"]
    assert s["mass"] == pytest.approx(e["mass"], rel=1e-12)
    assert np.allclose(s["momentum"], e["momentum"], rtol=1e-12, atol=1e-12 * e["mass"] * 100)
    assert np.allclose(s["centroid"], e["centroid"], rtol=0, atol=1e-12)
    scale = np.abs(e["inertia"]).max()
    assert np.allclose(s["inertia"], e["inertia"], rtol=0, atol=1e-12 * scale)


def test_same_seed_same_packing_bit_for_bit():
    spec = slug.spec_for("sphere", "smoke", 3)
    a, b = slug.build(spec, progress=lambda s: None), slug.build(spec, progress=lambda s: None)
    assert np.array_equal(a.pos, b.pos)
    c = slug.build(slug.spec_for("sphere", "smoke", 4), progress=lambda s: None)
    assert not np.array_equal(a.pos, c.pos)


def test_killed_build_resumes_after_its_last_try(monkeypatch, tmp_path):
    """rod3's smoke build needs two tries: killed after the first, the build resumes at the
    second and makes the packing an unbroken build makes, bit for bit."""
    monkeypatch.setattr(slug, "CACHE", str(tmp_path))
    spec = slug.spec_for("rod3", "smoke", 1)
    unbroken = slug.build(spec, progress=lambda s: None)
    assert len(unbroken.meta["tries"]) == 2
    real, calls = slug.run_build, []

    def killed_after_one(*a, **k):
        if calls:
            raise KeyboardInterrupt
        calls.append(1)
        return real(*a, **k)
    monkeypatch.setattr(slug, "run_build", killed_after_one)
    with pytest.raises(KeyboardInterrupt):
        slug.build(spec, progress=lambda s: None)
    assert json.load(open(slug.journal_path(spec)))["history"][0]["try"] == 1
    monkeypatch.setattr(slug, "run_build", real)
    said = []
    resumed = slug.build(spec, progress=said.append)
    assert "1 tries finished before, resuming" in said[0]
    assert np.array_equal(resumed.pos, unbroken.pos)
    assert [h["vf_compact"] for h in resumed.meta["tries"]] == \
        [h["vf_compact"] for h in unbroken.meta["tries"]]


def test_pack_command(tmp_path):
    out = tmp_path / "p" / "slug.csv"
    r = subprocess.run([sys.executable, "-m", "harness", "pack", "--grain", "sphere", "--scale",
                        "smoke", "--out", str(out)], cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    side = json.load(open(str(out) + ".json"))
    for k in ("n_grains", "n_subparticles", "volume_fraction", "slug_diameter", "slug_length",
              "seed"):
        assert k in side
    for ext in (".grains.csv", ".liggghts.data", ".lammps.data", ".vtu"):
        assert os.path.exists(str(out) + ext)


@pytest.mark.parametrize("args,needle", [
    (["--grain", "ellipsoid"], "invalid choice: 'ellipsoid'"),
    (["--grain", "rod3", "--set", "slug_D=1e-3"], "parameter slug_D = 0.001 m is too small"),
    (["--grain", "rod3", "--set", "e=0.5"], "does not shape a packing"),
])
def test_pack_refuses_bad_input(tmp_path, args, needle):
    out = tmp_path / "slug.csv"
    r = subprocess.run([sys.executable, "-m", "harness", "pack", *args, "--out", str(out)],
                       cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 2 and needle in r.stderr
    assert not os.path.exists(out)
