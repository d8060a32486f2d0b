# Two set-up commands, each works on a fresh machine with nothing but Python 3.11+:
#   make demo   creates .venv, installs stl-preflight, runs the end-to-end demo
#   make test   creates .venv, installs stl-preflight with its test tools, runs the tests
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin

.PHONY: demo test lint typecheck venv dev clean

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

lint: dev
	$(BIN)/ruff check stl_preflight tests bench
	$(BIN)/ruff format --check stl_preflight tests bench

typecheck: dev
	$(BIN)/mypy

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
