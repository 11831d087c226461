"""Small-vector arithmetic that gives the same bits on every CPU.

numpy hands `@`, `np.dot` and `np.linalg.norm` of a vector to OpenBLAS, which picks its kernels
for the CPU it starts on; they round differently (fused multiply-adds, order of the sums). A
clump's sub-particles derived that way moved by an ulp between machines, and a chaotic slug
then gave another realisation of the same case (docs/code-facts.md, "The harness"). Here every
product and every sum is its own numpy ufunc call, rounded to IEEE doubles and never fused,
summed in index order: the same bits wherever it runs (tests/test_portable.py)."""
from __future__ import annotations

import numpy as np


def dot(a, b) -> np.ndarray:
    """sum over the last axis of a * b (broadcast), in index order"""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    out = a[..., 0] * b[..., 0]
    for k in range(1, a.shape[-1]):
        out = out + a[..., k] * b[..., k]
    return out


def norm(a) -> np.ndarray:
    """Euclidean norm over the last axis"""
    return np.sqrt(dot(a, a))


def unit(q) -> np.ndarray:
    """q / |q| for one vector (a quaternion, a direction)"""
    q = np.asarray(q, float)
    return q / float(norm(q))


def rotate(v, R) -> np.ndarray:
    """rows of v, each multiplied by the matrix R (R v for a column v; v @ R.T): v (..., 3),
    R (3, 3), or (n, 3, 3) with v (n, k, 3) for one matrix per leading index"""
    v = np.asarray(v, float)
    R = np.asarray(R, float)
    return np.stack([dot(v, R[..., None, i, :] if R.ndim == 3 else R[i])
                     for i in range(R.shape[-2])], axis=-1)


# recorded in every summary beside its machine: runs without it derived their clumps through
# OpenBLAS, so only a rerun on the same CPU model gives their realisation bit for bit
DERIVATION = "portable (harness/model/vec.py)"
