"""The two-body verification suite on the real codes: every case against its analytic value
with the tolerances declared in harness.studies.verification.TOLERANCES, and the codes against each
other. These run YADE, LIGGGHTS and LAMMPS (about 80 s in all)."""
import pytest

from harness.model import mapping
from harness.studies import verification
from harness.model.params import make_model

pytestmark = pytest.mark.codes
CODES = ("yade", "liggghts", "lammps")
_docs = {}


def suite(code):
    if code not in _docs:
        _docs[code] = verification.run_suite(code, make_model())
    return _docs[code]


def _failures(doc, family):
    tests = [t for t in doc["tests"] if t["family"] == family]
    assert tests, f"no {family} cases ran"
    return [f"{t['name']} {t['quantity']}: {t['measured']:.6g} vs {t['analytic']:.6g} "
            f"(rel. error {t['rel_error']:.2e} > {t['tolerance']:.2e})"
            for t in tests if not t["passed"]]


@pytest.mark.parametrize("code", CODES)
@pytest.mark.parametrize("family", ["normal", "oblique", "oblique_v0", "grain", "phase"])
def test_against_analytic(code, family):
    assert _failures(suite(code), family) == []


@pytest.mark.parametrize("code", CODES)
def test_paper_restitution_within_one_percent_at_te_over_50(code):
    """the issue's suggestion, at the paper's e = 0.7: e within 1% for dt <= t_e/50."""
    for t in suite(code)["tests"]:
        if t["quantity"] == "restitution" and t["e"] == 0.7 and t["family"] != "phase" \
                and t["dt_over_te"] <= 1 / 50:
            assert t["rel_error"] < 0.01, t["name"]


@pytest.mark.parametrize("code", CODES)
def test_error_is_first_order_in_dt(code):
    """each 5x (or 4x) smaller step divides the restitution error by at least half that
    factor: the step error is visible and shrinks at least at first order (at e = 0.9 the
    first-order term is small and it shrinks faster)."""
    doc = suite(code)
    err = {}
    for t in doc["tests"]:
        if t["family"] == "normal" and t["quantity"] == "restitution":
            err.setdefault(t["name"].rsplit("_dt", 1)[0], {})[t["dt_over_te"]] = t["rel_error"]
    for case, e in err.items():
        dts = sorted(e, reverse=True)
        for a, b in zip(dts, dts[1:]):
            assert e[a] / e[b] > 0.5 * a / b, (case, a, b, e)


def test_cross_code():
    bad = [f"{x['code_a']} vs {x['code_b']} {x['name']} {x['quantity']}: "
           f"{x['measured_a']:.8g} vs {x['measured_b']:.8g}"
           for x in verification.cross_code([suite(c) for c in CODES]) if not x["passed"]]
    assert bad == []


def test_lever_arm_difference_is_real():
    """at v0 and the finest step, LAMMPS' undeformed-radius lever arm changes the rebound
    tangential velocity by more than 3% (so the oblique_v0 cross-code check above, which
    expects exactly the analytic difference, does test something)."""
    def pick(code):
        return {t["name"]: t for t in suite(code)["tests"]
                if t["family"] == "oblique_v0" and t["dt_over_te"] == 1 / 1000
                and t["quantity"] == "rebound_tangential_velocity"}
    ya, la = pick("yade"), pick("lammps")
    assert len(ya) == 2
    for name in ya:
        assert abs(la[name]["measured"] / ya[name]["measured"] - 1) > 0.03


def test_yade_combination_rule(monkeypatch):
    """YADE combines materials as a1 a2 / (a1 + a2): given the paper's values undoubled (what
    the docstring's 2 a1 a2/(a1 + a2) would need), the grain-grain stiffness halves and the
    contact time grows by sqrt(2). The suite must catch that."""
    real = mapping.yade_values

    def undoubled(m):
        v = real(m)
        return {**v, "kn": v["kn"] / 2, "ks": v["ks"] / 2, "cn": v["cn"] / 2}

    monkeypatch.setattr(mapping, "yade_values", undoubled)
    cases = [c for c in verification.default_cases((1 / 200,)) if c.name.startswith(
        "normal_pair_e0.7")]
    doc = verification.run_suite("yade", make_model(), cases)
    tc = next(t for t in doc["tests"] if t["quantity"] == "contact_time")
    assert not tc["passed"]
    assert tc["measured"] / tc["analytic"] == pytest.approx(2 ** 0.5, rel=0.02)


@pytest.mark.parametrize("code,options", [
    ("liggghts", {"normal_force": "unclipped"}), ("lammps", {"normal_force": "unclipped"}),
    ("yade", {"target_damping": "same_e"}), ("liggghts", {"target_damping": "same_e"}),
    ("lammps", {"target_damping": "same_e"}), ("yade", {"damping": "eq2.3"}),
    ("liggghts", {"damping": "eq2.3", "normal_force": "unclipped"}),
])
def test_every_reading_reaches_the_code(code, options):
    """each interpretation option changes the analytic values, and the code follows."""
    cases = [c for c in verification.default_cases((1 / 200,)) if c.family in ("normal",
                                                                                "grain")]
    doc = verification.run_suite(code, make_model(options=options), cases)
    bad = [t["name"] + " " + t["quantity"] for t in doc["tests"] if not t["passed"]]
    assert bad == []
    assert doc["parameters"]["options"] == {**make_model().options, **options}
