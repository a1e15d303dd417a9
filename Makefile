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

.PHONY: install warm run test test-all bench bench-quick verify tables figures report clean clean-numba help

help:
	@echo "make install  set up .venv, install flexarm and compile its numba kernels ahead (once)"
	@echo "make run      set up .venv and run the default job (T3R3 on the plate task)"
	@echo "make test     set up .venv and run the test suite"
	@echo "make bench    run every benchmark (figures in runs/bench/*.json)"
	@echo "make verify   FE verification suite (closed forms, Newmark checks)"
	@echo "make tables / figures   regenerate the reference study's tables / figures into runs/report/"
	@echo "make clean    remove caches and run outputs (keeps .venv)"
	@echo "make clean-numba   drop numba's compiled caches (after editing a kernel another module calls)"

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip

$(STAMP): pyproject.toml constraints.txt | $(BIN)/python
	$(PIP) install -q -c constraints.txt -e ".[test]"
	@touch $@

$(BENCH_STAMP): $(STAMP)
	$(PIP) install -q -c constraints.txt -e ".[test,bench]"
	@touch $@

# numba compiles the kernels on first use (~1 min on 2 cores): do it once here, not in a run
$(WARM_STAMP): $(STAMP)
	@tmp=$$(mktemp -d) && $(BIN)/flexarm hydra.run.dir=$$tmp/warm progress=false > /dev/null \
	  && rm -rf $$tmp && touch $@

warm:
	@rm -f $(WARM_STAMP) && $(MAKE) --no-print-directory $(WARM_STAMP)

install: $(WARM_STAMP)

run: install
	$(BIN)/flexarm $(ARGS)

test: install
	$(BIN)/python -m pytest $(ARGS)

test-all: install
	$(BIN)/python -m pytest -m "" $(ARGS)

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

report: tables figures

clean:
	rm -rf .pytest_cache .hypothesis comparison.csv build dist *.egg-info $(WARM_STAMP)
	find . -path ./$(VENV) -prune -o -name __pycache__ -type d -exec rm -rf {} +
	find runs -mindepth 1 -not -name README.md -delete 2>/dev/null || true

clean-numba:
	rm -f $(WARM_STAMP)
	find pipeline plugins -path '*/__pycache__/*' \( -name '*.nbi' -o -name '*.nbc' \) -delete
