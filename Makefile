# One target per result. Every target installs what it needs first (./install.sh, idempotent).
PY := .venv/bin/python
HARNESS := $(PY) -m harness

# impact figures: SCALE=paper (default, committed: the paper's 14,001-grain slug; LIGGGHTS every
# case, YADE the mu_T = 1 ones: sweep.PAPER_SCALE_YADE), study (1,750 grains, every case in both
# codes: results/figN/study/, report_study.md) or smoke (a minute);
# SEEDS: packings for the mu_T = 1 cases (the seed spread);
# NP: MPI ranks per LIGGGHTS/LAMMPS run, threads per YADE run (default 1; not part of a
# result's key); JOBS: cases at once (default: the cores divided by NP)
SCALE ?= paper
SEEDS ?= 1 2 3
NP ?= 1
CORES := $(shell nproc 2>/dev/null || echo 1)
JOBS ?= $(shell n=$$(( $(CORES) / $(NP) )); [ $$n -ge 1 ] && echo $$n || echo 1)
export DEM_NP := $(NP)
SWEEP = $(HARNESS) sweep --scale $(SCALE) --seeds $(SEEDS) --jobs $(JOBS) --keep-going
FIGS = $(HARNESS) figures --scale $(SCALE) --seeds $(SEEDS)

.PHONY: install test test-all check-results verify packings packing-figures fig5 fig6 fig7 fig8 report \
        scale-check fig9 fig11 fig12 figA1 readings fracture-report exp-cumulative-axial exp-step-gap bond-checks stability error-vs-runtime bench clean

# fracture figures: each at its committed scale by default (results/fig9/ ...: the study slug,
# 1,750 grains with packings 2 and 3 for the seed spread; Fig. A1 at the smoke slug:
# harness/studies/fracture.py TABLE_SCALE); FSCALE=smoke writes results/fig9/smoke/ (the CI case)
# READING=vbar0_unit=contact,bond_yield=fibre (one value, comma-separated) runs Figs. 9, 11, 12 under another reading of
# section 4 (results/fig9/<scale>/<reading>/; the readings: harness/model/specs.py)
FSCALE ?=
READING ?=
FRACTURE = $(HARNESS) fracture $(if $(FSCALE),--scale $(FSCALE)) --jobs $(JOBS) $(if $(READING),--reading $(READING))

install:
	@./install.sh

## the tests CI runs (everything but the `slow` marker; about 4 minutes), then the check that
## the committed results regenerate
test: install
	$(PY) -m pytest -q -m "not slow"
	$(HARNESS) check-results

## a fresh clone regenerates every committed figure, table and report from committed data,
## identical but for the date of making (CI runs it; about a minute, no code launched)
check-results: install
	$(HARNESS) check-results

## every test, slow ones included
test-all: install
	$(PY) -m pytest -q

## contact-law verification in YADE, LIGGGHTS and LAMMPS -> results/verification/ (about 1.5 min)
verify: install
	$(HARNESS) verify-report --out results/verification

## the slug of every grain shape at paper scale (~14,000 grains), four-step construction;
## resumable: finished shapes are cached in .cache/packings and committed to results/packings/paper
packings: install
	$(HARNESS) packings --scale paper

## sections through the slugs and rod orientation statistics -> results/packings/
packing-figures: install
	$(HARNESS) packing-figures paper
	$(HARNESS) packing-figures smoke

## Fig. 6 (normal target: I_T/I0, J_T^y/I0 against Phi) -> results/fig6/
fig6: install
	$(SWEEP) fig6
	$(FIGS) fig6

## Fig. 8 (45 deg target: I_T, I_T^z, I_T^y at mu_T = 1; (I_T^z - I_T^y) for several mu_T)
fig8: install
	$(SWEEP) fig8
	$(FIGS) fig8

## Figs. 5 and 7: flow snapshots coloured by |v|/v0 (PNG + VTK), from runs of Figs. 6 and 8
fig5: install
	$(SWEEP) fig5
	$(FIGS) fig5

fig7: install
	$(SWEEP) fig7
	$(FIGS) fig7

## the cross-code report of Figs. 6 and 8 -> results/report.md (runs what is not cached)
report: install
	$(SWEEP) fig6 fig8
	$(HARNESS) report --scale $(SCALE) --seeds $(SEEDS)

## the same scenes (45 deg, mu_T = 1, spheres and Phi = 3 rods) at smoke, study and paper scale,
## both codes; the report's "Scale" section reads them (paper scale: about 30 min here)
scale-check: install
	$(HARNESS) sweep scale --jobs $(JOBS) --keep-going

## grains that fracture (section 4): I_T/I0 and psi against eps_f, rods (fig9) and cubes
## (fig11), (I_T^z - I_T^y)/I0 of both (fig12), elastic connectors against d_p/d_b (figA1)
## -> results/fig9/ ... (YADE and LAMMPS plastic; brittle and elastic limits in the three codes;
## rigid marked; at the study scale: hours a figure). `python -m harness cases fig9`: what it would run
fig9: install
	$(FRACTURE) fig9

fig11: install
	$(FRACTURE) fig11

fig12: install
	$(FRACTURE) fig12

figA1: install
	$(FRACTURE) figA1

## the fracture report (both codes, every difference, the paper's statements checked) from the
## tables of fig9, fig11 and figA1 -> results/fracture_report.md (runs nothing)
## the readings study: Figs. 9, 11 at vbar0 = 0.226 under each reading of the velocity unit and
## of the connector's yield, LAMMPS plugin -> results/readings/
readings: install
	$(HARNESS) readings --scale $(or $(FSCALE),smoke) --jobs $(JOBS)

fracture-report: install
	$(HARNESS) fracture-report

## experiment: YADE's rods of Fig. 9 (vbar0 0.226) with compressive yield, the contact beside
## the connector and a cumulative axial plastic strain -> results/experiments/cumulative_axial/
exp-cumulative-axial: install
	$(HARNESS) experiment cumulative-axial --jobs $(JOBS)

## experiment: why YADE breaks more connectors than the LAMMPS plugin on the same slug: study
## rods (vbar0 0.226, eps_f 3%) at t_e/40 and t_e/80 in both, t_e/160 in YADE, each failure's
## step recorded -> results/experiments/step_gap/ (about 1.5 hours of one core)
exp-step-gap: install
	$(HARNESS) experiment step-gap

## the connector's four springs read back from a vibrating bonded pair, YADE and LAMMPS
bond-checks: install
	$(HARNESS) bond-checks

## stiff and extreme variants at dt from 0.1 to 2 x the critical step, both codes
## -> results/stability/ (smoke-scale spheres; about 20 min)
stability: install
	$(HARNESS) stability --jobs $(JOBS)

## work-precision: dt/t_e 1/5-1/80 at smoke and study scale, both codes, four scenes
## -> results/error_vs_runtime/ (about 1.5 h here)
error-vs-runtime: install
	$(HARNESS) error-vs-runtime --jobs $(JOBS)

## cost per case in each code (smoke, study, paper; sphere, rod3, cube8, bonded rod3; medians
## of 3 repeats), 2 ranks, tuning, grain-count series, profile -> results/bench/; timings: run it on an
## idle machine (resumable; several hours here in all: BENCH_ARGS="--max-case-s 1800" skips
## the dearest runs)
BENCH_ARGS ?=
bench: install
	$(HARNESS) bench $(BENCH_ARGS)

clean:
	rm -rf .pytest_cache; find harness tests -name __pycache__ -prune -exec rm -rf {} +
