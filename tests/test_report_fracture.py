"""The fracture report's checks of the paper's statements (harness/report/fracture.py) on
made-up Fig. 9 tables whose verdicts are known: a run that follows the paper agrees, one that
does not differs, and a missing case gives no verdict rather than a wrong one."""
import numpy as np
import pandas as pd

from harness.report import fracture as rf
from harness.report.fracture_checks import PSI_200_COL
from harness.studies.fracture import EPS_F, VBAR0, v0_of


def _fig9(deficit, psi_at_200):
    rows = []
    for vb in VBAR0:
        v0 = v0_of("rod3", vb)
        for code in ("yade", "liggghts"):
            rows.append({"code": code, "failure": "rigid", "v0": v0, "eps_f": np.nan,
                         "status": "ok", "IT_over_I0": 0.80, "IT_z_minus_y_over_I0": 0.42,
                         "psi": np.nan})
        for code in ("yade", "lammps"):   # the limits: fragmented, and not
            rows.append({"code": code, "failure": "brittle", "v0": v0, "eps_f": np.nan,
                         "status": "ok", "IT_over_I0": 0.80 * (1 + deficit),
                         "IT_z_minus_y_over_I0": 0.30, "psi": 1.0})
            rows.append({"code": code, "failure": "elastic", "v0": v0, "eps_f": np.nan,
                         "status": "ok", "IT_over_I0": 0.80, "IT_z_minus_y_over_I0": 0.42,
                         "psi": 0.0})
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


def test_the_rigid_deficit_is_taken_below_eps_f_10_percent_not_at_it():
    """the paper's "for eps_f < 10%": the eps_f = 10% run is not in the mean (the report's
    study section, fracture_scale.rigid_drop, takes the same); a run at the rigid value +20%
    there would pull the mean of the five runs up to eps_f = 10% from -10% to -4% (differs)"""
    df = _fig9(-0.10, 0.30)
    at_10 = (df.failure == "plastic") & np.isclose(df.eps_f, 0.1)
    df.loc[at_10, "IT_over_I0"] = 0.80 * 1.20
    v = _verdicts(df)
    assert v["rods: I_T/I0 about 10% below the rigid value for eps_f < 10%"] == "agrees"


def test_a_missing_case_gives_no_verdict():
    df = _fig9(-0.10, 0.30)
    df = df[~((df.failure == "plastic") & np.isclose(df.eps_f, 2.0))]
    v = _verdicts(df)
    assert v["rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"] == "not resolved"
    # and says so in words: a missing case is never printed as 'nan'
    c = rf.paper_checks(df, pd.DataFrame(), pd.DataFrame())
    row = c[c.paper == "rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"].iloc[0]
    assert row["here"] == "no result"
    assert not c.apply(lambda r: "nan" in " ".join(map(str, r.values)), axis=1).any()


def test_plastic_cases_after_one_with_no_failure_are_the_same_run(tmp_path, monkeypatch):
    """fracture.run_cases: once a plastic run breaks no connector, every larger eps_f of the
    same velocity is that run (taken, marked, not run); runs with failures are all run."""
    from harness.studies import fracture, sweep
    monkeypatch.setattr(sweep, "RUNS", str(tmp_path))
    ran = []

    def fake_run(cases, jobs=1, progress=print):
        out = []
        for c in cases:
            s = sweep.cached(c, failed=True)
            if s is None:
                ran.append(c)
                e = dict(c.overrides).get("eps_f", 1.0)
                broken = 0 if dict(c.options).get("bond_failure") != "plastic" or e >= 0.03 \
                    else 5
                s = {"status": "ok", "case_key": c.key(), "n_bonds_broken": broken,
                     "IT_over_I0": 0.8 + e, "energy_bound": {"psi_max": -1.0}}
                import json, os
                os.makedirs(c.out_dir, exist_ok=True)
                with open(os.path.join(c.out_dir, "summary.json"), "w") as f:
                    json.dump(s, f)
            out.append(s)
        return out
    monkeypatch.setattr(sweep, "run", fake_run)
    cases = fracture.eps_f_cases("rod3", "smoke")
    res = fracture.run_cases(cases, jobs=2, progress=lambda s: None)
    plastic = [c for c in cases if dict(c.options).get("bond_failure") == "plastic"]
    run_eps = sorted({fracture._eps_f(c) for c in ran if c in plastic})
    # 0.001 0.003 0.01 break; 0.03 breaks none; 0.1 may run speculatively (waves of two)
    assert run_eps[:4] == [0.001, 0.003, 0.01, 0.03] and max(run_eps) <= 0.1
    taken = [s for c, s in zip(cases, res) if s.get("same_run_as")]
    assert taken and all(s["IT_over_I0"] == 0.8 + 0.03 for s in taken)
    # what depends on eps_f is the case's own: its parameters and its energy bound
    from harness.model.bonds import energy_bound
    for c, s in zip(cases, res):
        if s.get("same_run_as"):
            assert s["parameters"]["values"]["eps_f"] == fracture._eps_f(c)
            assert s["energy_bound"] == energy_bound(c.model)
    assert all(s["case_key"] == c.key() for c, s in zip(cases, res))
    assert len(res) == len(cases)


def test_figures_under_a_reading():
    """--reading: the default reading's cases are the figures' own (same keys), the contact
    unit moves every v0 to the Appendix's (177.13 m/s for rods at 0.226: 0.226 sqrt(K_n/(d_p
    rho_p))) and YADE's plastic rows are refused there (measured unstable above 0.226 in
    section 4.1's unit); fibre yield is the plugin's plastic connector alone"""
    import math
    import pytest
    from harness.model.params import ParameterError, make_model
    from harness.studies import fracture
    default = fracture.FIGURE_CASES["fig9"]("study")
    assert [c.key() for c in fracture.FIGURE_CASES["fig9"]("study", fracture.parse_reading(
        ["vbar0_unit=yield", "bond_yield=hinge"]))] == [c.key() for c in default]
    rd = fracture.parse_reading(["vbar0_unit=contact"])
    m = make_model(grain="rod3-bonded")
    v_c = 0.226 * math.sqrt(m.Kn / (m.d_p * m.rho_p))
    cs = fracture.eps_f_cases("rod3", "study", rd)
    plastic = [c for c in cs if dict(c.options).get("bond_failure") == "plastic"]
    at = {round(c.model.v0, 2) for c in plastic}
    assert abs(max(at) - v_c) < 1e-4 * v_c and len(at) == 3
    assert all(fracture.refused(c) for c in plastic if c.code == "yade")
    # the plugin with the contact replaced: refused where it created energy (eps_f > 30%)
    assert all(bool(fracture.refused(c)) == (c.model.eps_f > 0.3)
               for c in plastic if c.code == "lammps")
    with_sum = fracture.eps_f_cases("rod3", "study", fracture.parse_reading(
        "vbar0_unit=contact,bond_contact=sum"))
    assert not any(fracture.refused(c) for c in with_sum if c.code == "lammps")
    rd2 = fracture.parse_reading("bond_yield=fibre,vbar0_unit=contact,bond_contact=sum")
    assert fracture.reading_tag(rd2) == "contact_fibre_sum"
    assert fracture.reading_from_tag("contact_fibre_sum") == rd2
    cs2 = fracture.eps_f_cases("rod3", "smoke", rd2)
    assert {c.code for c in cs2 if dict(c.options).get("bond_failure") == "plastic"} == {"lammps"}
    # the contact beside the connector everywhere; YADE's limits refused (one interaction a pair)
    assert all(c.model.options["bond_contact"] == "sum" for c in cs2 if c.model.bonded)
    yade = [fracture.refused(c) for c in cs2 if c.code == "yade" and c.model.bonded]
    assert yade and all(yade)
    assert any("bond_contact = sum cannot run in YADE" in r["reason"] for r in yade)
    assert fracture.table_path("fig9", "study", reading=rd).endswith("fig9/study/contact/fig9.csv")
    assert fracture.table_path("fig9", "smoke", reading=rd).endswith("fig9/smoke/contact/fig9.csv")
    for bad, needle in ((["speed=fast"], "NAME one of vbar0_unit"),
                        (["vbar0_unit=fast"], "allowed: yield, contact"),
                        (["bond_yield=fibre"], "needs bond_contact = sum")):
        with pytest.raises(ParameterError, match=needle):
            fracture.parse_reading(bad)


def test_reading_cli_refuses_before_running(tmp_path, monkeypatch):
    import pytest
    from harness.studies import fracture
    monkeypatch.setenv("DEM_RESULTS_OUT", str(tmp_path))   # nothing lands in results/
    for argv in (["fig9", "--reading", "vbar0_unit=fast"],
                 ["figA1", "--reading", "vbar0_unit=contact,bond_yield=fibre"]):
        with pytest.raises(SystemExit) as e:
            fracture.main(argv)
        assert e.value.code == 2


def _readings_cases(psi_rule):
    """a made-up readings table: every reading of the study, every eps_f, rods and cubes;
    psi_rule(unit, yield, contact, shape, eps_f) -> psi (None: not run yet)"""
    from harness.studies.readings import READINGS
    rows = []
    for shape, v41, vapp in (("rod3", 19.99, 177.13), ("cube8", 23.54, 208.59)):
        for u, y, c in READINGS:
            for e in EPS_F:
                p = psi_rule(u, y, c, shape, e)
                rows.append({"grain": shape + "-bonded", "vbar0_unit": u, "bond_yield": y,
                             "bond_contact": c, "v0": v41 if u == "yield" else vapp,
                             "eps_f": e, "status": "not run" if p is None else "ok",
                             "psi": np.nan if p is None else p, "IT_over_I0": 0.79,
                             "plastic_work_over_ke0": 0.05})
    return pd.DataFrame(rows)


def test_conclusion_names_the_readings_that_reproduce_each_psi_statement():
    """a reading that gives the paper's rod curve (100% at 0.1%, 30% at 200%) is named as
    reproducing every rod psi statement, one that gives 0 at 200% is not, and a cube reading
    that has not run is left undecided, never counted either way"""
    from harness.report import fracture_conclusion as fc
    from harness.report.fracture_checks import readings_checks

    def rule(u, y, c, shape, e):
        if shape == "cube8":
            return None if u == "contact" else 0.0
        if u == "contact" and y == "hinge":
            return 1.0 if e < 0.3 else 0.3
        return 0.5 if e < 0.01 else 0.0
    r = _readings_cases(rule)
    rt = readings_checks(r, lambda shape, v0, e: min(1.0, (v0 / 20.0) ** 2 * 0.06))
    checks = pd.DataFrame({"paper": list(fc.PSI_STATEMENTS) + ["rods: I_T/I0 about 10% below "
                                                               "the rigid value for eps_f < 10%"],
                           "verdict": ["differs", "differs", "agrees", "differs"]})
    t = fc.table(checks, rt)
    rods = t.set_index("paper")["readings that reproduce it (LAMMPS plugin)"]
    assert rods["rods: psi near 100% at low eps_f"] == "Appendix unit, hinge, sum"
    assert rods["rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"] == \
        "Appendix unit, hinge, sum"
    cube = t.set_index("paper").loc["cubes: psi decreases strongly as eps_f grows"]
    assert cube["readings that reproduce it (LAMMPS plugin)"] == "none"
    assert "not run yet: Appendix unit, hinge, sum; Appendix unit, fibre, sum" in \
        cube["readings that do not"]
    text = "\n".join(fc.summary(t, r, rt, rigid_100=0.83))
    assert "reproduced under Appendix unit, hinge, sum (smoke" in text
    assert "not yet decided: Appendix unit, hinge, sum; Appendix unit, fibre, sum" in text
    assert "-4.8%" in text       # 0.79 against the rigid 0.83


def test_liggghts_limits_join_the_trends_where_they_ran():
    # fracture_checks.END_CODES_WHERE_RUN: LIGGGHTS' brittle/elastic pairs are judged beside
    # YADE's and LAMMPS' where both ran; missing, they leave the verdict as it was (no gap)
    fall = "rods Phi = 3: (I_T^z - I_T^y)/I0 falls with fragmentation"
    df = _fig9(-0.10, 0.30)
    c = rf.paper_checks(df, pd.DataFrame(), pd.DataFrame())
    base = c.set_index("paper").loc[fall]
    assert base.verdict == "agrees" and "LIGGGHTS" not in base.codes_used
    lig = []
    for vb in VBAR0:   # LIGGGHTS' limits the other way round: the trend reversed in its pairs
        v0 = v0_of("rod3", vb)
        lig += [{"code": "liggghts", "failure": f, "v0": v0, "eps_f": np.nan, "status": "ok",
                 "IT_over_I0": 0.80, "IT_z_minus_y_over_I0": zy, "psi": p}
                for f, zy, p in (("brittle", 0.42, 1.0), ("elastic", 0.30, 0.0))]
    c = rf.paper_checks(pd.concat([df, pd.DataFrame(lig)], ignore_index=True),
                        pd.DataFrame(), pd.DataFrame())
    row = c.set_index("paper").loc[fall]
    assert "LIGGGHTS" in row.codes_used and row.verdict == "differs"


def test_study_scale_section_pairs_the_slugs_and_judges_the_study_runs():
    """fracture_scale: the plugin's plastic runs at vbar0 = 0.226 (seed 1) are judged by the
    readings study's criteria, set beside the same reading's smoke run at each eps_f, with the
    band over seeds; other codes, vbar0 and connectors are not mixed in, and the conclusion says
    what the study slug gives at 200% instead of leaving the question open"""
    from harness.report import fracture_conclusion as fc
    from harness.report import fracture_scale as fs
    v0 = 177.13
    smoke = pd.DataFrame([{"grain": "rod3-bonded", "vbar0_unit": "contact", "bond_yield": "hinge",
                           "bond_contact": "sum", "v0": v0, "eps_f": e, "status": "ok",
                           "psi": 0.22 if e == max(EPS_F) else 1.0, "IT_over_I0": 0.79,
                           "plastic_work_over_ke0": 0.05} for e in EPS_F])
    rows = []
    for seed, vb, code, conn in ((1, 0.226, "lammps", "plugin"), (2, 0.226, "lammps", "plugin"),
                                 (1, 0.113, "lammps", "plugin"), (1, 0.226, "yade", "yade")):
        for e in EPS_F:
            hi = e == max(EPS_F)
            rows.append({"code": code, "connector": conn, "failure": "plastic", "seed": seed,
                         "grain": "rod3-bonded", "vbar0": vb, "v0": v0 * vb / 0.226, "eps_f": e,
                         "vbar0_unit": "contact", "bond_yield": "hinge", "bond_contact": "sum",
                         "status": "refused" if code == "yade" else "ok",
                         "psi": (0.30 if seed == 1 else 0.26) if hi else 1.0,
                         "IT_over_I0": 0.776 + 0.001 * seed, "plastic_work_over_ke0": 0.1,
                         "energy_residual_over_ke0": 4e-4, "figure": "fig9",
                         "reading": "contact_sum"})
    rows.append({"code": "liggghts", "connector": "", "failure": "rigid", "seed": 1,
                 "grain": "rod3", "vbar0": np.nan, "v0": v0, "eps_f": np.nan, "status": "ok",
                 "IT_over_I0": 0.8135, "figure": "fig9", "reading": "contact_sum"})
    d = pd.DataFrame(rows)
    t = fs.checks(d)
    at200 = t.set_index("statement").loc["psi ~30% at eps_f = 200%"]
    assert at200.verdict == "agrees" and at200.here == "30.0%"
    x = fs.against_smoke(d, smoke).set_index("eps_f (%)")
    assert len(x) == len(EPS_F)                       # seed 1 at 0.226 only, once per eps_f
    assert x.loc["200", "psi smoke (%)"] == "22.0" and x.loc["200", "psi study (%)"] == "30.0"
    assert x.loc["200", "psi seeds 1-3 (%)"] == "26.0-30.0 (2)"
    it, rig, codes, _ = fs.rigid_drop(d)["rod3", "contact_sum"]
    assert abs(it - 0.777) < 1e-12 and rig == 0.8135 and codes == "liggghts"
    # another reading's plastic runs beside them are not mixed in: no rigid run at its v0
    other = d[d.reading == "contact_sum"].assign(reading="default", v0=d.v0 / 8.86,
                                                 IT_over_I0=0.70)
    other = other[other.failure != "rigid"]
    drops = fs.rigid_drop(pd.concat([d, other]))
    assert list(drops) == [("rod3", "contact_sum")] and drops["rod3", "contact_sum"][0] == it
    label = "Appendix unit, hinge, sum"
    text = fc._at_study(t, [label], {label: {PSI_200_COL: 22.0}})
    assert text == f"; at the study scale (1,750 grains) 30.0% under {label} (within the criterion)"
    assert "not the smoke slug's size" in fc._at_study(t, [label], {label: {PSI_200_COL: 31.0}})
    assert "tells whether" in fc._at_study(t.iloc[:0], [label])


def test_figure_checks_under_another_unit_judge_the_plugin_where_yade_is_refused():
    """a reading's table (Appendix unit: other v0, YADE's rows refused, the plugin's plastic
    rows) is judged statement by statement like the figures' own: the v0 mapped back to the
    figures' vbar0 and the plugin as the plastic code, so a run like the paper's agrees there
    too; left with YADE as the plastic code, the same table decides nothing"""
    from harness.report import fracture_scale as fs
    d = _fig9(-0.10, 0.30)
    d = d[d.code != "yade"].copy()
    lam = _fig9(-0.10, 0.30)
    lam = lam[(lam.code == "yade") & (lam.failure == "plastic")].assign(code="lammps")
    d = pd.concat([d, lam], ignore_index=True)
    for vb in VBAR0:           # the same rows, at the Appendix unit's v0
        d.loc[np.isclose(d.v0, v0_of("rod3", vb)), "v0"] = v0_of(
            "rod3", vb, {"vbar0_unit": "contact"})
    d = d.assign(figure="fig9", reading="contact_sum", vbar0_unit="contact", connector="plugin")
    c = fs.figure_checks(d, {}).set_index("paper")
    assert c.loc["rods: I_T/I0 about 10% below the rigid value for eps_f < 10%"].verdict == "agrees"
    assert c.loc["rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226"].verdict == "agrees"
    assert set(c.reading) == {"Appendix unit, hinge, sum"}
    raw = rf.paper_checks(fs.in_default_unit(d, "rod3", "contact"), pd.DataFrame(),
                          pd.DataFrame())
    assert set(raw.verdict) == {"not resolved"}   # YADE's plastic rows: none


def test_a_code_part_way_through_its_cases_leaves_the_other_codes_verdicts():
    """on the study slug each plastic code is judged on its own runs: a first YADE run beside
    the plugin's full curve gives YADE no verdict and leaves the plugin's as they were (the
    plugin's rows alone judged the same); before, the first code that ran was the only one
    judged, and one YADE run made every statement 'not resolved'"""
    from harness.report import fracture_scale as fs
    d = _fig9(-0.10, 0.30)
    lam = d[(d.code == "yade") & (d.failure == "plastic")].assign(code="lammps")
    one = d[(d.code == "yade") & (d.failure == "plastic") & np.isclose(d.eps_f, 0.001)
            & np.isclose(d.v0, v0_of("rod3", VBAR0[-1]))]
    base = d[d.code != "yade"]
    both = pd.concat([base, lam, one], ignore_index=True).assign(
        figure="fig9", reading="", vbar0_unit="yield", connector="plugin")
    alone = pd.concat([base, lam], ignore_index=True).assign(
        figure="fig9", reading="", vbar0_unit="yield", connector="plugin")
    got = fs.figure_checks(both, {})
    want = fs.figure_checks(alone, {})
    mine = got[got.plastic == "lammps"].reset_index(drop=True)
    assert mine[["paper", "here", "verdict"]].equals(want[["paper", "here", "verdict"]])
    assert (mine.verdict != "not resolved").any()
    assert set(got[got.plastic == "yade"].verdict) == {"not resolved"}


def test_study_cross_codes_pair_the_two_plastic_codes_case_by_case():
    """the study slug's cross-code table: one row per quantity for each eps_f both plastic
    codes ran, the difference the plugin's minus YADE's; a case one code lacks has no row"""
    from harness.report import fracture_scale as fs
    d = _fig9(-0.10, 0.30)
    lam = d[(d.code == "yade") & (d.failure == "plastic")].assign(code="lammps")
    lam.loc[np.isclose(lam.eps_f, 0.001), "psi"] = 0.9
    lam = lam[~np.isclose(lam.eps_f, 2.0)]
    d = pd.concat([d, lam], ignore_index=True).assign(figure="fig9", reading="",
                                                       connector="plugin")
    c = fs.cross_codes(d, {("bonded", "yade", "psi"): 0.01, ("bonded", "lammps", "psi"): 0.01})
    pl = c[c.grains.str.startswith("plastic") & (c.vbar0 == VBAR0[-1]) & (c.quantity == "psi")]
    assert len(pl) == len(EPS_F) - 1                      # not at 200%: one code only
    row = pl[pl.grains == "plastic 0.1%"].iloc[0]
    assert row.codes == "lammps - yade" and np.isclose(row.difference, -0.1)
    assert row.verdict == "outside noise"                 # 0.1 > 2 sqrt(2) 0.01


def test_committed_figures_and_other_scales_have_their_own_tables():
    """Figs. 9, 11, 12 are committed at the study scale, Fig. A1 at the smoke scale: each at
    results/<fig>/<fig>.csv, any other scale under results/<fig>/<scale>/"""
    from harness.studies import fracture
    assert fracture.table_scale("fig9") == fracture.table_scale("fig12") == "study"
    assert fracture.table_scale("figA1") == "smoke"
    assert fracture.table_path("fig9").endswith("results/fig9/fig9.csv")
    assert fracture.table_path("fig9", "study") == fracture.table_path("fig9")
    assert fracture.table_path("fig9", "smoke").endswith("results/fig9/smoke/fig9.csv")
    assert fracture.table_path("figA1", "smoke").endswith("results/figA1/figA1.csv")
    assert fracture.table_path("figA1", "study").endswith("results/figA1/study/figA1.csv")


def test_bonded_spread_is_the_largest_sample_std_over_three_packings():
    """the study scale's bonded noise: per plastic code and quantity, the sample std (ddof 1)
    over packings 1-3 at each eps_f where all three ran, the largest of them; an eps_f with
    fewer packings is left out, and a code without its own (YADE) takes the plugin's"""
    v0 = v0_of("rod3", VBAR0[-1])
    rows = []
    for e, vals in ((0.001, (0.30, 0.32, 0.34)), (0.01, (0.05, 0.06, 0.07)),
                    (0.1, (0.0, 0.0, 0.9))):     # the last: packing 3 missing below
        for seed, x in zip((1, 2, 3), vals):
            if e == 0.1 and seed == 3:
                continue
            rows.append({"code": "lammps", "failure": "plastic", "status": "ok", "v0": v0,
                         "eps_f": e, "seed": seed, "IT_over_I0": 0.8 + x / 10,
                         "IT_z_minus_y_over_I0": 0.4, "psi": x})
    s = rf.bonded_spread(pd.DataFrame(rows))
    assert abs(s[("bonded", "lammps", "psi")] - 0.02) < 1e-12   # std of 0.30, 0.32, 0.34
    assert abs(s[("bonded", "lammps", "IT_over_I0")] - 0.002) < 1e-12
    assert s[("bonded", "yade", "psi")] == s[("bonded", "lammps", "psi")]
    assert sorted(rf.own_spreads(pd.DataFrame(rows))) == ["lammps"]
    assert "standing in for YADE's" in rf.spread_source("study", pd.DataFrame(rows))
    # once YADE ran its own three packings, its noise is its own (std of 0.40, 0.44, 0.48)
    rows += [{**r, "code": "yade", "psi": 0.40 + 0.04 * (r["seed"] - 1)}
             for r in rows if r["eps_f"] == 0.001]
    s = rf.bonded_spread(pd.DataFrame(rows))
    assert abs(s[("bonded", "yade", "psi")] - 0.04) < 1e-12
    assert sorted(rf.own_spreads(pd.DataFrame(rows))) == ["lammps", "yade"]
    assert "YADE's own" in rf.spread_source("study", pd.DataFrame(rows))


def test_fig_a1_is_judged_against_its_own_slugs_noise():
    """Fig. A1 (smoke slug) beside Figs. 9, 11 (study slug): its trends take a1_spread, the
    seed spread of its own scale; a rise of 0.03 I0 with Kb_bar is beyond a 0.005 noise
    (2 sqrt2 s with s = 0.0018) and within a 0.06 one (s = 0.021)"""
    rows = [{"code": "lammps", "connector": "bpm", "failure": "elastic", "status": "ok",
             "Kb_bar": kb, "dp_over_db": r, "IT_z_minus_y_over_I0": 0.43 + 0.03 * (kb == 100),
             "IT_over_I0": 0.8} for kb in (1.0, 10.0, 100.0) for r in (1.0, 2.0, 4.0)]
    rows.append({"code": "liggghts", "connector": "", "failure": "rigid", "status": "ok",
                 "Kb_bar": np.nan, "dp_over_db": np.nan, "IT_z_minus_y_over_I0": 0.45,
                 "IT_over_I0": 0.8})
    a1 = pd.DataFrame(rows)
    small = {("rod3", "yade", "IT_z_minus_y_over_I0"): 0.0018}
    large = {("rod3", "yade", "IT_z_minus_y_over_I0"): 0.021}
    key = "appendix: (I_T^z - I_T^y)/I0 rises with Kb_bar"

    def verdict(**kw):
        c = rf.paper_checks(pd.DataFrame(), pd.DataFrame(), a1, **kw)
        return dict(zip(c.paper, c.verdict))[key]
    assert verdict(spread=small) == "agrees"
    assert verdict(spread=small, a1_spread=large) == "not resolved"


def test_conclusion_says_the_cube_momenta_are_judged_between_the_limits():
    """the cubes' I_T statements, once resolved, are counted and said to be trends from the
    brittle to the elastic limit (the plastic cubes hardly fragment under 4.1's unit); a
    statement not resolved is left out of the count, and none resolved says nothing"""
    from harness.report import fracture_conclusion as fc
    papers = ["cubes: I_T/I0 decreases slightly as eps_f grows",
              "cubes n = 8: (I_T^z - I_T^y)/I0 rises with fragmentation",
              "cubes n = 8: (I_T^z - I_T^y)/I0 responds to fragmentation more strongly than "
              "I_T/I0 (Fig. 12)"]
    t = pd.DataFrame({"paper": papers, fc.FIGURES: ["agrees", "differs", "not resolved"]})
    (line,) = fc._cube_momenta(t)
    assert line.startswith("Cubes' momenta: 1 of the 2 statements resolved agree")
    assert "'(I_T^z - I_T^y)/I0 rises with fragmentation' differs" in line
    assert "responds" not in line and "brittle limit to its elastic one" in line
    assert fc._cube_momenta(t.assign(**{fc.FIGURES: "not resolved"})) == []
