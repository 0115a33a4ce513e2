# SZN-MPC workspace. `make setup` bootstraps everything from the project's own files;
# `make test` runs the whole test suite (and sets up first if needed).
PYTHON ?= $(shell command -v python3.11 || command -v python3)
ifeq ($(PYTHON),)
$(error no python3.11 (or python3) on PATH: install Python 3.11 or run `make setup PYTHON=/path/to/python3.11`)
endif

.PHONY: setup test lock doctor weights demo clean

setup:
	@$(PYTHON) tools/setup_workspace.py

test: setup
	@bash tools/run_tests.sh

lock:
	@$(PYTHON) tools/setup_workspace.py --lock

# Retrain the shipped SZN weights from ETH/UCY (UNIV held out) into szn_planner/weights
# (the seeds are the ones shipped; the ESN's was chosen on the validation split; every set
# calibrated to 90 % coverage). 29 min of CPU here (user + sys: PPN 5.5 with an optional
# point head's 17 s that this recipe does not train, ESN 8.2, ESN without STL losses 7.2,
# ESN without neighbours 7.9 min); the outputs are the shipped files bit for bit.
weights: setup
	@bash -c 'source env.sh && for m in "ppn --seed 0" "esn --seed 1" "esn --no-stl --seed 1" \
	    "esn --no-neighbours --seed 1"; do \
	    szn train --model $$m --heldout univ --out szn_planner/weights || exit 1; done'

# The paper's scene end to end, headless, in lockstep (~3 min here after setup): the bag,
# the storyboard PNG and a one-line summary in out/demo/. Exit 0 iff the robot got there.
demo: setup
	@bash tools/demo.sh

doctor: setup
	@bash -c 'source env.sh && szn doctor'

clean:
	rm -rf build install log
