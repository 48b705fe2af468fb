# subdivision-verify: `make verify` installs into .venv and audits schemes/; `make test` runs the tests.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: install test verify baseline bench clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

test: install
	$(PY) -m pytest

verify: install
	$(PY) -m verify check schemes --json reports/verdicts.json --html reports/index.html \
	    --junit reports/junit.xml --baseline baseline/verdicts.json

baseline: install
	$(PY) -m verify check schemes --quiet --baseline baseline/verdicts.json --update-baseline

bench: install
	$(PY) benchmarks/bench_norms.py
	$(PY) benchmarks/bench_holder.py
	$(PY) benchmarks/bench_families.py

clean:
	rm -rf $(VENV) reports .pytest_cache
