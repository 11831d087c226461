"""Markdown tables of the reports."""
from __future__ import annotations

import math

import pandas as pd


def md(df: pd.DataFrame) -> str:
    """a markdown table: floats to 4 decimals, a missing value as "-", an empty table said"""
    if not len(df):
        return "(none yet)"
    cols = list(df.columns)
    fmt = [[(f"{v:.4f}" if isinstance(v, float) and math.isfinite(v) else
             "-" if isinstance(v, float) else str(v)) for v in r] for r in df.itertuples(False)]
    return "\n".join(["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
                     + ["| " + " | ".join(r) + " |" for r in fmt])
