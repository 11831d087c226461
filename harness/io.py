"""Atomic file output: a result is either whole or absent, never half written."""
from __future__ import annotations

import json
import os
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(REPO, "results")   # committed data: runs, packings, tables, figures
OUT_ENV = "DEM_RESULTS_OUT"              # make check-results: regenerate into another folder


def out_path(*parts: str) -> str:
    """where a generated figure, table or report goes: results/..., or the same path under
    $DEM_RESULTS_OUT (inputs are always read from results/)"""
    return os.path.join(os.environ.get(OUT_ENV) or RESULTS, *parts)


def _atomically(path: str, write) -> None:
    """write(tmp) fills a temporary file beside path, which is then renamed to it"""
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp-", suffix=os.path.basename(path))
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write(path: str, text: str) -> None:
    def write(tmp):
        with open(tmp, "w") as f:
            f.write(text)
    _atomically(path, write)


def write_gz(path: str, text: str) -> None:
    """text gzip-compressed, atomically, the same bytes for the same text (no time stamp)"""
    import gzip
    data = gzip.compress(text.encode(), compresslevel=9, mtime=0)

    def write(tmp):
        with open(tmp, "wb") as f:
            f.write(data)
    _atomically(path, write)


def save_figure(fig, path: str, dpi: int, palette: bool = True) -> None:
    """a matplotlib figure as a PNG, atomically. palette: indexed colour, 256 colours
    (Pillow's max-coverage palette, no dithering), a third of matplotlib's RGBA file, so that
    results/ holds the paper-scale packings within its size limit; line plots and categorical
    colours lose nothing visible. A continuous colour map (Figs. 5, 7) would show bands:
    palette=False keeps matplotlib's own file. The same figure gives the same bytes (the
    check of committed figures compares bytes; Pillow is pinned in pyproject.toml)."""
    def write(tmp):
        if not palette:
            fig.savefig(tmp, format="png", dpi=dpi)
            return
        import io
        from PIL import Image
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=dpi)
        buf.seek(0)
        Image.open(buf).convert("RGB").quantize(
            colors=256, method=Image.Quantize.MAXCOVERAGE,
            dither=Image.Dither.NONE).save(tmp, format="PNG", optimize=True)
    _atomically(path, write)


def write_json(path: str, obj) -> None:
    atomic_write(path, json.dumps(obj, indent=2, sort_keys=False, default=_default) + "\n")


def _default(o):
    try:
        import numpy as np
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
    except ImportError:  # pragma: no cover
        pass
    raise TypeError(f"not JSON serialisable: {type(o)}")


# ------------------------------------------------------------------------------------------
# faults: a file that cannot be read whole (a disk fault, a killed copy, a hand edit) is named in
# one line, kept aside and treated as missing by whoever looked for it (it is made again)
# ------------------------------------------------------------------------------------------
def keep_aside(path: str, why: str, also=()) -> str:
    """rename path (a file or a folder), and the files in ``also`` that exist (the rest of
    the same thing: a packing's other files), to <name>.corrupt-<time>; say so in one line on
    stderr; return path's new name."""
    import sys
    import time
    stamp = time.strftime("%Y%m%dT%H%M%S")
    new, n = f"{path}.corrupt-{stamp}", 1
    while os.path.exists(new):
        n += 1
        new = f"{path}.corrupt-{stamp}-{n}"
    suffix = new[len(path):]
    try:
        for p in [q for q in also if q != path and os.path.exists(q)]:
            os.replace(p, p + suffix)
        os.replace(path, new)
        kept = f"kept aside as {os.path.basename(new)}" + (" (with its other files)" if also
                                                          else "")
    except OSError as exc:
        new, kept = path, f"could not be kept aside ({exc.strerror})"
    print(f"unreadable {path}: {why}; {kept}, treated as missing", file=sys.stderr, flush=True)
    return new


def json_fault(path: str):
    """(content, None) for a JSON object in path; (None, why) when path is not one (absent:
    (None, None))."""
    if not os.path.exists(path):
        return None, None
    try:
        with open(path) as f:
            obj = json.load(f)
    except (ValueError, OSError) as exc:      # JSONDecodeError and UnicodeDecodeError are ValueErrors
        return None, f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
    if not isinstance(obj, dict):
        return None, f"not a JSON object ({type(obj).__name__})"
    return obj, None


def read_json(path: str):
    """the JSON object in path, or None when it is absent or unreadable (then kept aside)."""
    obj, why = json_fault(path)
    if why:
        keep_aside(path, why)
    return obj


def csv_fault(path: str, rows=None, cols=None):
    """why the CSV at path (header + rows) is not whole, or None: it ends with a newline, its
    last line has as many fields as the header (or cols), and it has ``rows`` rows if given.
    A truncated file fails one of these (numpy and pandas would read part of it silently)."""
    import gzip
    import zlib
    try:
        with (gzip.open if path.endswith(".gz") else open)(path, "rb") as f:
            data = f.read()
    except OSError as exc:
        return f"{type(exc).__name__}: {exc.strerror or exc}"
    except (EOFError, zlib.error) as exc:        # a cut gzip stream
        return f"truncated ({type(exc).__name__})"
    if not data.endswith(b"\n"):
        return "truncated (no newline at the end)"
    lines = data.rstrip(b"\n").split(b"\n")
    want = cols if cols is not None else lines[0].count(b",") + 1
    if lines[-1].count(b",") + 1 != want:
        return f"truncated (last line has {lines[-1].count(b',') + 1} fields, not {want})"
    if rows is not None and len(lines) - 1 != rows:
        return f"truncated ({len(lines) - 1} rows, not {rows})"
    return None


def read_table(path: str):
    """a table this project wrote (empty cells are missing values, "None" is text)"""
    import pandas as pd
    return pd.read_csv(path, keep_default_na=False, na_values=[""])


def write_table(path: str, df, float_format: str):
    """write df as CSV with float_format; return the table as read back, so that what is
    derived from it is the same whether made now or later from the committed file"""
    import io as _io
    text = df.to_csv(index=False, float_format=float_format)
    atomic_write(path, text)
    import pandas as pd
    return pd.read_csv(_io.StringIO(text), keep_default_na=False, na_values=[""])
