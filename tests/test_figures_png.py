"""Figures are written as palette PNGs (harness/io.save_figure): the same figure gives the
same bytes (check-results compares bytes), and a line plot keeps its colours."""
import io

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from PIL import Image

from harness.io import save_figure

# a palette of 256 colours: every pixel within 20 levels (of 255) of matplotlib's own render,
# the worst measured when the committed figures (but Figs. 5, 7) became palette PNGs (the
# stability map's shaded cells; this three-line plot: 4)
MAX_LEVELS = 20


def _figure():
    fig, ax = plt.subplots(figsize=(4, 3))
    x = np.logspace(-1, 2.3, 50)
    for k, c in enumerate(("C0", "C1", "C3")):
        ax.semilogx(x, 0.8 + 0.01 * k + 0.005 * np.sin(x), "-o", color=c, ms=3)
    ax.axhline(0.81, ls=":", color="k")
    return fig


def test_same_figure_same_bytes(tmp_path):
    fig = _figure()
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    save_figure(fig, str(a), dpi=100)
    save_figure(fig, str(b), dpi=100)
    plt.close(fig)
    assert a.read_bytes() == b.read_bytes()


def test_palette_keeps_a_line_plot(tmp_path):
    fig = _figure()
    out = tmp_path / "f.png"
    save_figure(fig, str(out), dpi=100)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    got = Image.open(out)
    assert got.mode == "P"
    ref = np.asarray(Image.open(buf).convert("RGB"), int)
    err = np.abs(np.asarray(got.convert("RGB"), int) - ref).max()
    assert err <= MAX_LEVELS, err
    assert out.stat().st_size < len(buf.getvalue())
