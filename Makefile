# tonguepipe: every target assumes nothing but python3 on PATH; `make setup` makes .venv.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.DEFAULT_GOAL := help
.PHONY: help setup demo test test-all bench lint clean reproduce

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*## "} {printf "  make %-9s %s\n", $$1, $$2}'

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	touch $(STAMP)

setup: $(STAMP)  ## create .venv and install tonguepipe with its dependencies

demo: $(STAMP)  ## the main job on the embedded default: phantom -> mesh -> decks -> runs -> store -> analysis
	$(BIN)/tonguepipe demo --out runs/demo

reproduce: $(STAMP)  ## phantom -> §4.8 mesh series -> the dissertation's studies on the selected mesh -> report, archived in reproduction/ (resumable; about a day on 2 cores at today's speed)
	test -f runs/phantom/anatomy.toml || $(BIN)/tonguepipe anatomy phantom --out runs/phantom
	$(BIN)/tonguepipe validate mesh --anatomy runs/phantom --out runs/meshval --archive reproduction
	$(BIN)/tonguepipe reproduce run --anatomy runs/phantom --meshval runs/meshval --out runs/reproduce --strategy family --archive reproduction

test: $(STAMP)  ## the fast tests (a few minutes on 2 cores)
	$(BIN)/pytest -q -m "not slow"

test-all: $(STAMP)  ## every test, the slow end-to-end ones included
	$(BIN)/pytest -q

bench: $(STAMP)  ## run the benchmark scripts; results land in benchmarks/results/
	@for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

lint: $(STAMP)  ## ruff, and the layering contract of pyproject.toml (import-linter)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check . || true
	$(BIN)/lint-imports

clean:  ## remove build leftovers (keeps .venv and runs/)
	rm -rf build dist *.egg-info .pytest_cache .ruff_cache .import_linter_cache .grimp_cache
