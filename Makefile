# subdivision-verify: `make verify` installs into .venv and audits schemes/; `make test` runs the tests.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: install test lint verify pdf baseline bench fuzz mutate clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

test: install
	$(PY) -m pytest

# ruff (pyflakes, pycodestyle, import order) on everything; mypy on the typed core/ and analysis/.
LINT_STAMP := $(VENV)/.lint-installed
$(LINT_STAMP): $(STAMP)
	$(PY) -m pip install --quiet -e '.[lint]'
	touch $(LINT_STAMP)

lint: $(LINT_STAMP)
	$(PY) -m ruff check verify tests tools benchmarks
	$(PY) -m mypy

# PDFs only where pdflatex exists: the gate must not depend on a TeX installation.
PDF_FLAG := $(if $(shell command -v pdflatex 2>/dev/null),--pdf,)

verify: install
	$(PY) -m verify check schemes --json reports/verdicts.json --html reports/index.html \
	    --latex reports $(PDF_FLAG) --junit reports/junit.xml --baseline baseline/verdicts.json

# Compile the LaTeX reports that `make verify` wrote (needs pdflatex; latexmk if present).
pdf:
	@command -v pdflatex >/dev/null || { echo "make pdf: pdflatex not found (apt-get install texlive-latex-base texlive-latex-recommended latexmk)"; exit 1; }
	@ls reports/*.tex >/dev/null 2>&1 || { echo "make pdf: no reports/*.tex: run make verify first"; exit 1; }
	cd reports && for f in *.tex; do \
	    if command -v latexmk >/dev/null; then latexmk -pdf -interaction=nonstopmode -halt-on-error -quiet "$$f" && latexmk -c "$$f"; \
	    else pdflatex -interaction=nonstopmode -halt-on-error "$$f" && pdflatex -interaction=nonstopmode -halt-on-error "$$f"; fi || exit 1; \
	done

baseline: install
	$(PY) -m verify check schemes --quiet --baseline baseline/verdicts.json --update-baseline

bench: install
	$(PY) benchmarks/bench_norms.py
	$(PY) benchmarks/bench_holder.py
	$(PY) benchmarks/bench_families.py
	$(PY) benchmarks/bench_nonstationary.py
	$(PY) benchmarks/bench_regularity.py

# Many more examples than `make test` (profile 'fuzz' in tests/conftest.py), then the atheris
# harness for coverage-guided runs when atheris is installed (pip install atheris).
FUZZ_RUNS ?= 20000
fuzz: install
	HYPOTHESIS_PROFILE=fuzz $(PY) -m pytest -p no:cacheprovider tests/core/test_fuzz.py
	@if $(PY) -c "import atheris" 2>/dev/null; then \
	    $(PY) fuzz/atheris_fuzz.py expr -atheris_runs=$(FUZZ_RUNS) && \
	    $(PY) fuzz/atheris_fuzz.py loader -atheris_runs=$(FUZZ_RUNS) -max_len=60000; \
	else echo "atheris not importable: skipping the coverage-guided harness (fuzz/atheris_fuzz.py)"; fi

# Perturb every stated value of schemes/*.toml; no mutant of a verified claim may stay verified.
mutate: install
	$(PY) tools/mutate.py --report reports/mutation.txt

clean:
	rm -rf $(VENV) reports .pytest_cache
