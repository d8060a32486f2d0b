# Two set-up commands, each works on a fresh machine with nothing but Python 3.11+:
#   make demo   creates .venv, installs stl-preflight, runs the end-to-end demo
#   make test   creates .venv, installs stl-preflight with its test tools, runs the tests
# Distribution (see README "Install and connect a client"):
#   make dist   the wheel and the sdist in dist/ (python -m build)
#   make mcpb   the Claude Desktop extension dist/stl-preflight-VERSION.mcpb (needs npx)
# While developing: make test-fast (the suite without the `slow` grid solves and the `e2e`
# server subprocesses) and make check (lint + typecheck + test-fast: what to run before a push).
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin

.PHONY: demo test test-fast check lint typecheck venv dev dist mcpb clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

venv: $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .

dev: $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[dev,mavlink]"

demo: venv
	$(BIN)/stl-preflight demo

test: dev
	$(BIN)/python -m pytest

test-fast: dev
	$(BIN)/python -m pytest -m "not slow and not e2e"

check: lint typecheck test-fast

lint: dev
	$(BIN)/ruff check stl_preflight tests bench
	$(BIN)/ruff format --check stl_preflight tests bench

typecheck: dev
	$(BIN)/mypy

dist: dev
	rm -rf dist
	$(BIN)/python -m build --outdir dist .

mcpb:
	mcpb/build.sh dist

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache dist
