# tensim: the two commands a newcomer needs are `make run` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CASE ?= cases/regular1.yaml

.PHONY: run test test-all lint bench report clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[test,dev]"
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/tensim run $(CASE)

# one BLAS thread, as the CLI sets it (tensim's matrices are small; see tensim/cli.py)
export OPENBLAS_NUM_THREADS ?= 1
export OMP_NUM_THREADS ?= 1

test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

test-all: $(STAMP)
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check tensim tests bench
	$(BIN)/ruff format --check tensim tests bench
	$(BIN)/mypy tensim

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e ".[bench]"
	$(BIN)/python bench/run_all.py

report: $(STAMP)
	$(BIN)/tensim report --out results/validation

clean:
	rm -rf $(VENV) results .pytest_cache .mypy_cache .ruff_cache
