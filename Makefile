# flexarm — `make run` and `make test` are all a new user needs (they create .venv and install).
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
PIP    := $(BIN)/python -m pip
STAMP  := $(VENV)/.installed-test
BENCH_STAMP := $(VENV)/.installed-bench
WARM_STAMP  := $(VENV)/.numba-warm
ARGS   ?=
SHELL  := /bin/bash

.PHONY: install warm warm-all wheel run test test-fast test-all test-corpus bench bench-quick verify tables figures report clean clean-numba help

help:
	@echo "make install  set up .venv, install flexarm and compile its numba kernels ahead (once)"
	@echo "make run      set up .venv and run the default job (T3R3 on the plate task)"
	@echo "make test     set up .venv and run the test suite (what CI runs)"
	@echo "make test-fast  unit and conformance tests only (no CLI subprocesses, no slow tests, no corpora)"
	@echo "make test-corpus  the large NETLIB cases make test leaves out (minutes of CPU; make test-all runs all)"
	@echo "make bench    run every benchmark (figures in runs/bench/*.json)"
	@echo "make verify   FE verification suite (closed forms, Newmark checks)"
	@echo "make tables / figures   regenerate the reference study's tables / figures into runs/report/"
	@echo "make warm-all compile the kernels of every built-in robot/task/plugin config too"
	@echo "make wheel    build dist/flexarm-*.whl shipping those compiled kernels (its first runs compile nothing)"
	@echo "make clean    remove build files, Python caches and run outputs (keeps .venv and numba's compiled kernels)"
	@echo "make clean-numba   drop numba's compiled caches (to measure a cold start; edits recompile on their own)"

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip

$(STAMP): pyproject.toml constraints.txt | $(BIN)/python
	$(PIP) install -q -c constraints.txt -e ".[test]"
	@touch $@

$(BENCH_STAMP): $(STAMP)
	$(PIP) install -q -c constraints.txt -e ".[test,bench]"
	@touch $@

# numba compiles the kernels on first use: do it once here (two processes), not in a run
$(WARM_STAMP): $(STAMP)
	$(BIN)/python -m flexarm.pipeline.warmup --jobs 2
	@touch $@

warm:
	@rm -f $(WARM_STAMP) && $(MAKE) --no-print-directory $(WARM_STAMP)

warm-all: $(STAMP)
	$(BIN)/python -m flexarm.pipeline.warmup --jobs 2 --all

install: $(WARM_STAMP)

# the wheel ships the valid compiled kernels of this tree (setup.py): compile them all first
wheel: $(STAMP)
	$(BIN)/python -m flexarm.pipeline.warmup --jobs 2 --all
	rm -rf build
	$(PIP) wheel -q --no-deps --no-build-isolation -w dist .
	@ls -l dist/flexarm-*.whl

run: install
	$(BIN)/flexarm $(ARGS)

# pytest-xdist: one worker process per core (TEST_JOBS=0: no workers, the suite in one process);
# --dist-shared-state (tests/_schedule.py): a file's tests stay on one worker only where they
# share a module/session fixture (a built wheel, the documented commands) or an xdist_group
# mark, every other test is handed out on its own, so no long file is a tail on one worker
# (not --dist loadgroup: it groups nothing under pytest 9.2, xdist #1386)
TEST_JOBS ?= auto
PYTEST := $(BIN)/python -m pytest -n $(TEST_JOBS) --dist-shared-state

test: install
	$(PYTEST) $(ARGS)

test-fast: install
	$(PYTEST) -m "not slow and not bench and not e2e and not corpus" $(ARGS)

test-all: install
	$(PYTEST) -m "" $(ARGS)

test-corpus: install   # the large public-test-set cases `make test` leaves out (marker corpus)
	$(PYTEST) -m corpus $(ARGS)

bench: $(BENCH_STAMP)
	@for b in benchmarks/bench_*.py; do \
	  m=$$(basename $$b .py); echo "=== $$m"; \
	  set -o pipefail; $(BIN)/python -m benchmarks.$$m $(ARGS) 2>&1 \
	    | sed '/^Polishing not needed/d' || exit 1; done   # OSQP prints this despite verbose=False

bench-quick: $(BENCH_STAMP)
	@$(MAKE) --no-print-directory bench ARGS=--quick

verify: install
	$(BIN)/python -m flexarm.pipeline.fe.verify

tables: install
	$(BIN)/python -m flexarm.pipeline.report tables $(ARGS)

figures: install
	$(BIN)/python -m flexarm.pipeline.report figures $(ARGS)

report: install   # both in one invocation: one planning pass, one run process
	$(BIN)/python -m flexarm.pipeline.report all $(ARGS)

# numba's compiled kernels (__pycache__/*.nbi, *.nbc) stay: `make clean-numba` drops them
clean:
	rm -rf .pytest_cache .hypothesis comparison.csv build dist *.egg-info
	find . -path ./$(VENV) -prune -o -name '*.py[co]' -type f -exec rm -f {} +
	find . -path ./$(VENV) -prune -o -name __pycache__ -type d -empty -exec rmdir {} +
	find runs -mindepth 1 -not -name README.md -delete 2>/dev/null || true

clean-numba:
	rm -f $(WARM_STAMP)
	find pipeline plugins -path '*/__pycache__/*' \( -name '*.nbi' -o -name '*.nbc' \) -delete
