# drive_irl: two commands on a fresh machine: `make demo` and `make test`.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test bench bench-quick venv clean fuzz

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	# torch first: the CPU wheel on this machine's disk; a bare torch requirement would pull a CUDA build.
	$(BIN)/pip install -q torch==2.13.0
	$(BIN)/pip install -q -e '.[dev]'
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(BIN)/drive-irl demo --out runs/demo

test: $(STAMP)
	$(BIN)/python -m pytest -q

# the hypothesis fuzz tests with many examples (make test runs the CI-sized profile)
fuzz: $(STAMP)
	$(BIN)/python -m pytest -q -m slow tests/test_fuzz.py

bench: $(STAMP)
	$(BIN)/python bench/run_all.py

# every benchmark's --quick mode (a few minutes): JSON in bench/results/quick/, ratios against the previous run
bench-quick: $(STAMP)
	$(BIN)/python bench/run_quick.py

clean:
	rm -rf runs .pytest_cache
