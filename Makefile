# SZN-MPC workspace. `make setup` bootstraps everything from the project's own files;
# `make test` runs the whole test suite (and sets up first if needed).
PYTHON ?= $(shell command -v python3.11 || command -v python3)
ifeq ($(PYTHON),)
$(error no python3.11 (or python3) on PATH: install Python 3.11 or run `make setup PYTHON=/path/to/python3.11`)
endif

.PHONY: setup test lock doctor clean

setup:
	@$(PYTHON) tools/setup_workspace.py

test: setup
	@bash tools/run_tests.sh

lock:
	@$(PYTHON) tools/setup_workspace.py --lock

doctor: setup
	@bash -c 'source env.sh && szn doctor'

clean:
	rm -rf build install log
