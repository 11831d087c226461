"""A clump's sub-particles, as the codes get them, are the same bits whatever CPU kernels
OpenBLAS picks (harness/model/vec.py). OPENBLAS_CORETYPE forces another kernel family on the
same machine: Prescott (SSE3, no fused multiply-add) against the one chosen for this CPU."""
import os
import subprocess
import sys

import numpy as np
import pytest

from harness.model import vec
from harness.run.codes import REPO

PROBE = r"""
import hashlib, sys, tempfile
import numpy as np
from harness.model.params import make_model
from harness.run import scene
new, blas = hashlib.sha1(), hashlib.sha1()
for grain in ("rod3", "cube8"):
    m = make_model(grain=grain, mu_T=1.0, alpha=45.0)
    with tempfile.TemporaryDirectory() as w:
        p = scene.prepare(grain, 45.0, "smoke", m, w)[2]
    R = scene.target_rows(45.0)
    for a in (p.pos, scene.vec.rotate(p.pos, R)):      # what YADE/LIGGGHTS and LAMMPS read
        new.update(np.ascontiguousarray(a).tobytes())
    blas.update(np.ascontiguousarray(p.pos @ R.T).tobytes())   # the old way, for contrast
print(new.hexdigest(), blas.hexdigest())
"""


def _probe(coretype):
    env = dict(os.environ, OPENBLAS_CORETYPE=coretype)
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=REPO, env=env, check=True,
                         capture_output=True, text=True, timeout=600)
    return out.stdout.split()


def test_clumps_are_the_same_bits_under_another_blas_kernel():
    here, prescott = _probe(""), _probe("Prescott")
    if here[1] == prescott[1]:
        pytest.skip("OpenBLAS' kernels round alike on this CPU: the check cannot tell")
    assert here[0] == prescott[0]


def test_portable_products_agree_with_blas_to_rounding():
    # a 3-term sum of products: within 3 ulp of the largest term of each component
    rng = np.random.default_rng(7)
    R = np.stack([np.linalg.qr(rng.normal(size=(3, 3)))[0] for _ in range(50)])
    off = rng.normal(size=(4, 3))
    got = vec.rotate(off[None], R)
    ref = np.einsum("nij,kj->nki", R, off)
    scale = np.abs(R).max() * np.abs(off).max()
    assert np.abs(got - ref).max() <= 3 * np.finfo(float).eps * 3 * scale
    v = rng.normal(size=(20, 3))
    assert np.allclose(vec.rotate(v, R[0]), v @ R[0].T, rtol=0, atol=1e-15 * np.abs(v).max())
    assert np.allclose(vec.norm(v), np.linalg.norm(v, axis=1), rtol=4e-16, atol=0)
