# spinup: set-up, tests and the main job. Every target creates the virtual
# environment it needs from the package registries; nothing is installed by hand.
SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DELETE_ON_ERROR:
MAKEFLAGS += --warn-undefined-variables --no-builtin-rules

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test lint format check clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test,figures]'
	touch $@

## run: the paper's baseline landing (static wheel, 75.6 m/s, 2 m/s), then its Table 3 grid
run: $(STAMP) results/table3.parquet
	$(BIN)/spinup run configs/baseline.toml
	$(BIN)/spinup show results/table3.parquet

## test: lint and the test suite
test: $(STAMP) lint
	$(BIN)/pytest

lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks
	$(BIN)/ruff format --check src tests benchmarks

format: $(STAMP)
	$(BIN)/ruff format src tests benchmarks
	$(BIN)/ruff check --fix src tests benchmarks

clean:
	rm -rf $(VENV) build src/*.egg-info .pytest_cache .ruff_cache

# ---- results: each output depends on its config and the code that makes it
SOURCES := $(shell find src -name '*.py')

results/table3.parquet: configs/table3.toml $(SOURCES) | $(STAMP)
	$(BIN)/spinup sweep $< --output $@ --force

.PHONY: table3
table3: results/table3.parquet
	$(BIN)/spinup show $<

## bench: per-landing cost of scipy, the kernels and the sweep -> results/BENCHMARKS.md
.PHONY: bench
bench: $(STAMP)
	$(BIN)/python benchmarks/bench.py
