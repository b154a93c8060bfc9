# drive_irl: two commands on a fresh machine: `make demo` and `make test`.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo demo-full test test-slow test-all docs notebooks notebooks-outputs shell bench bench-quick venv clean fuzz

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	# torch first: the CPU wheel on this machine's disk; a bare torch requirement would pull a CUDA build.
	$(BIN)/pip install -q torch==2.13.0
	$(BIN)/pip install -q -e '.[dev]'
	touch $(STAMP)

venv: $(STAMP)

# the quick demo (<= 4 min on an idle 2-core machine); demo-full: the long run behind the README's tables
demo: $(STAMP)
	$(BIN)/drive-irl demo --out runs/demo

demo-full: $(STAMP)
	$(BIN)/drive-irl demo --full

# The fast suite (tests marked slow are deselected, see pyproject.toml) on every core (pytest-xdist), one BLAS
# thread per worker: several OpenBLAS thread pools on two cores spin against each other and made a 401-state
# solve 30x slower. test-slow: the slow tests but the exploring fuzz runs (make fuzz); test-all: every test. CI (.ci/run) runs test, then test-slow.
ONE_THREAD := OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
XDIST ?= -n auto
test: $(STAMP)
	$(ONE_THREAD) $(BIN)/python -m pytest -q $(XDIST)

test-slow: $(STAMP)
	$(ONE_THREAD) $(BIN)/python -m pytest -q $(XDIST) -m 'slow and not fuzz'

# the hypothesis fuzz tests with many examples (make test runs the CI-sized profile)
fuzz: $(STAMP)
	$(BIN)/python -m pytest -q -m fuzz tests/test_fuzz.py
test-all: $(STAMP)
	$(ONE_THREAD) $(BIN)/python -m pytest -q $(XDIST) -m ''

# the documentation site from docs/ into site/ (mkdocs, a dev dependency)
docs: $(STAMP)
	$(BIN)/mkdocs build --strict

# JupyterLab on notebooks/ (a dev dependency); the notebooks find the scenarios from any working folder
notebooks: $(STAMP)
	$(BIN)/jupyter lab notebooks/

# re-run every notebook on small settings and save it with its outputs (what the repository carries)
notebooks-outputs: $(STAMP)
	$(BIN)/python notebooks/save_outputs.py

# a shell with .venv/bin first on the PATH, so that `drive-irl ...` works as typed in the README
shell: $(STAMP)
	@echo "drive_irl shell: .venv/bin is on the PATH (exit to leave)"
	@PATH="$(CURDIR)/$(BIN):$$PATH" VIRTUAL_ENV="$(CURDIR)/$(VENV)" $${SHELL:-bash}

bench: $(STAMP)
	$(BIN)/python bench/run_all.py

# every benchmark's --quick mode (a few minutes): JSON in bench/results/quick/, ratios against the previous run
bench-quick: $(STAMP)
	$(BIN)/python bench/run_quick.py

clean:
	rm -rf runs site .pytest_cache
