# One target per result. Every target installs what it needs first (./install.sh, idempotent).
PY := .venv/bin/python
HARNESS := $(PY) -m harness

.PHONY: install test test-all verify clean

install:
	@./install.sh

## the tests CI runs (everything but the `slow` marker; about 2 minutes)
test: install
	$(PY) -m pytest -q -m "not slow"

## every test, slow ones included
test-all: install
	$(PY) -m pytest -q

## contact-law verification in YADE, LIGGGHTS and LAMMPS -> results/verification/ (about 1.5 min)
verify: install
	$(HARNESS) verify-report --out results/verification

clean:
	rm -rf .pytest_cache harness/__pycache__ tests/__pycache__
