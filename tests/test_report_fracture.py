"""The fracture report's checks of the paper's statements (harness/report_fracture.py) on
made-up Fig. 9 tables whose verdicts are known: a run that follows the paper agrees, one that
does not differs, and a missing case gives no verdict rather than a wrong one."""
import numpy as np
import pandas as pd

from harness import report_fracture as rf
from harness.fracture import EPS_F, VBAR0, _v0


def _fig9(deficit, psi_at_200):
    rows = []
    for vb in VBAR0:
        v0 = _v0("rod3", vb)
        for code in ("yade", "liggghts"):
            rows.append({"code": code, "failure": "rigid", "v0": v0, "eps_f": np.nan,
                         "status": "ok", "IT_over_I0": 0.80, "IT_z_minus_y_over_I0": 0.42,
                         "psi": np.nan})
        for e in EPS_F:
            frag = 1.0 if e <= 0.1 else (psi_at_200 if vb == VBAR0[-1] else 0.0)
            it = 0.80 * (1 + deficit) if e <= 0.1 else 0.80 * (1 + deficit) * 1.015
            rows.append({"code": "yade", "failure": "plastic", "v0": v0, "eps_f": e,
                         "status": "ok", "IT_over_I0": it,
                         "IT_z_minus_y_over_I0": 0.30 if e <= 0.1 else 0.42, "psi": frag})
    return pd.DataFrame(rows)


def _verdicts(df):
    c = rf.paper_checks(df, pd.DataFrame(), pd.DataFrame())
    return dict(zip(c.paper, c.verdict))


def test_a_run_like_the_paper_agrees():
    v = _verdicts(_fig9(-0.10, 0.30))
    assert v["rods: I_T/I0 about 10% below the rigid value for eps_f < 10%"] == "agrees"
    assert v["rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"] == "agrees"
    assert v["rods: psi near 0 above eps_f = 100% for the lower two vbar0"] == "agrees"
    assert v["rods Phi = 3: (I_T^z - I_T^y)/I0 falls with fragmentation"] == "agrees"


def test_a_run_unlike_the_paper_differs():
    v = _verdicts(_fig9(-0.01, 0.0))
    assert v["rods: I_T/I0 about 10% below the rigid value for eps_f < 10%"] == "differs"
    assert v["rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"] == "differs"


def test_a_missing_case_gives_no_verdict():
    df = _fig9(-0.10, 0.30)
    df = df[~((df.failure == "plastic") & np.isclose(df.eps_f, 2.0))]
    v = _verdicts(df)
    assert v["rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"] == "-"
