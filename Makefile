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

.PHONY: run test lint format check clean kernels

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test,figures,dask,sensitivity]'
	touch $@

## kernels: every compiled kernel this machine needs, built once (spinup compile); after
## it no command compiles. Quick when they are built; sources changed, they are rebuilt.
kernels: $(STAMP)
	$(BIN)/spinup compile

## run: the paper's baseline landing (static wheel, 75.6 m/s, 2 m/s), then its Table 3 grid
run: kernels results/table3.parquet
	$(BIN)/spinup run configs/baseline.toml
	$(BIN)/spinup show results/table3.parquet
	@echo
	@echo "Next: results/REPORT.md (these numbers beside the paper's), docs/model.md (the model),"
	@echo "docs/configuration.md (every config key), '$(BIN)/spinup --help' (the commands)."

## test: lint and the test suite
test: lint kernels
	$(BIN)/pytest

## lint: ruff, the layers' import contract (import-linter) and the types (mypy), pyproject.toml
lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks
	$(BIN)/ruff format --check src tests benchmarks
	$(BIN)/lint-imports
	$(BIN)/mypy

format: $(STAMP)
	$(BIN)/ruff format src tests benchmarks
	$(BIN)/ruff check --fix src tests benchmarks

clean:
	rm -rf $(VENV) build src/*.egg-info .pytest_cache .ruff_cache

# ---- results: each output depends on its config and the code that makes it
# The baseline's data file gives every config's defaults.
SOURCES := $(shell find src -name '*.py') src/spinup_cli/aircraft/baseline.toml

results/table%.parquet: configs/table%.toml $(SOURCES) $(STAMP)
	$(BIN)/spinup sweep $< --output $@ --force --quiet

## campaign: configs/campaign.toml's sampled landings -> results/CAMPAIGN.md and campaign.png
results/campaign.parquet: configs/campaign.toml $(SOURCES) $(STAMP)
	$(BIN)/spinup sweep $< --output $@ --force --quiet

results/CAMPAIGN.md: results/campaign.parquet $(SOURCES) $(STAMP)
	$(BIN)/spinup summarize $< > $@

results/campaign.png: results/campaign.parquet $(SOURCES) $(STAMP)
	$(BIN)/spinup plot $< --output $@

.PHONY: campaign
campaign: results/CAMPAIGN.md results/campaign.png

.PHONY: table3
table3: results/table3.parquet
	$(BIN)/spinup show $<

## bench: per-landing cost of scipy, the kernels and the sweep -> results/BENCHMARKS.md
.PHONY: bench
bench: $(STAMP)
	$(BIN)/python benchmarks/bench.py

# ---- the paper: tables, figures, report; outputs are committed.
# The environment stamp is a prerequisite: a fresh set-up (or a changed
# pyproject) rebuilds every output once, whatever mtimes git checked out.
PAPER := $(BIN)/python -m spinup_cli.paper --baseline configs/baseline.toml
TABLES := results/table3.parquet results/table4.parquet
FIGURES := $(addprefix results/,fig3.png fig6.png fig7.png fig8.png fig9.png fig10.png \
	sensitivity.png certification.png)

results/fig3.png results/fig6.png results/fig7.png results/fig8.png results/certification.png: \
		configs/baseline.toml $(SOURCES) $(STAMP)
	$(PAPER) $(basename $(notdir $@)) $@

results/fig9.png: results/table3.parquet configs/baseline.toml $(SOURCES) $(STAMP)
	$(PAPER) fig9 $@ $<

results/fig10.png: $(TABLES) configs/baseline.toml $(SOURCES) $(STAMP)
	$(PAPER) fig10 $@ $(TABLES)

# The report's sensitivity analyses (SALib): configs/sensitivity.toml under the
# default switches and under the combination closest to the paper, the first row
# of the report's ranking (the report refuses a file run under another).
CLOSEST := --set model.vertical_load=static
SENSITIVITY := results/sensitivity_default.parquet results/sensitivity_closest.parquet
# Exit 1 with the file written is a finished analysis with failed landings in
# it (eq. 2 at the ranges' heavy corners puts the tire through its free
# radius): the report says how many and what they take out of the indices.
# The old file goes first, so that a crash (also exit 1) leaves none.
FAILED_OK = || { test $$? -eq 1 && test -f $@; }

results/sensitivity_default.parquet: configs/sensitivity.toml $(SOURCES) $(STAMP)
	rm -f $@
	$(BIN)/spinup sensitivity $< --output $@ --force --quiet > /dev/null $(FAILED_OK)

results/sensitivity_closest.parquet: configs/sensitivity.toml $(SOURCES) $(STAMP)
	rm -f $@
	$(BIN)/spinup sensitivity $< --output $@ --force --quiet $(CLOSEST) > /dev/null $(FAILED_OK)

results/sensitivity.png: $(SENSITIVITY) $(SOURCES) $(STAMP)
	$(PAPER) sensitivity $@ $(SENSITIVITY)

# The fleet: one campaign per aircraft preset (configs/campaigns/), for the
# report's "Across the fleet".
PRESETS := $(wildcard src/spinup_cli/aircraft/presets/*.toml)
FLEET := $(patsubst configs/campaigns/%.toml,results/fleet/%.parquet,$(wildcard configs/campaigns/*.toml))

results/fleet/%.parquet: configs/campaigns/%.toml $(PRESETS) $(SOURCES) $(STAMP)
	@mkdir -p $(dir $@)
	$(BIN)/spinup sweep $< --output $@ --force --quiet

results/REPORT.md: $(TABLES) $(SENSITIVITY) $(FLEET) configs/baseline.toml $(SOURCES) $(STAMP)
	$(PAPER) report $@ $(TABLES) $(SENSITIVITY) $(FLEET)

.PHONY: tables figures report paper fleet table4 fig3 fig6 fig7 fig8 fig9 fig10 certification
tables: $(TABLES)
figures: $(FIGURES)
report: results/REPORT.md
## fleet: the campaign of each aircraft preset (configs/campaigns/) -> results/fleet/
fleet: $(FLEET)
paper: tables figures report
table4: results/table4.parquet
	$(BIN)/spinup show $< --columns sink_rate
fig3 fig6 fig7 fig8 fig9 fig10 certification: %: results/%.png
