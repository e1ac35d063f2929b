# sixpoint: `make reproduce` regenerates every notebook and figure, `make test` checks everything.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
# The oldest Python the lock in environment.txt installs on (pyproject.toml's requires-python).
PYTHON_FLOOR := 3.11.5

# Real data (Oxford VGG sequences) is read from $SIXPOINT_VGG_DATA; default to the shared copy.
ifneq ($(wildcard ../shared/data/vgg),)
SIXPOINT_VGG_DATA ?= $(abspath ../shared/data/vgg)
endif
export SIXPOINT_VGG_DATA
export MPLBACKEND := Agg
export PYTHONHASHSEED := 0
# The parallelism is across processes (make -j2, pytest -n 2): one BLAS thread each, since
# OpenBLAS's idle threads spin on the core the other process needs (the same work took twice
# the CPU time). Results do not depend on it: CI's second back-end runs two threads.
export OPENBLAS_NUM_THREADS ?= 1

NOTEBOOKS := $(sort $(wildcard notebooks/*.ipynb))
# The longest notebooks first, so that two at a time finish together.
LONGEST_FIRST := notebooks/10_readings_not_ruled_out.ipynb notebooks/07_beyond_the_paper.ipynb \
                 notebooks/05_real_images.ipynb notebooks/08_noise_readings.ipynb

.PHONY: setup reproduce protocol-search lab test test-notebooks stress benchmark lock clean execute/%

setup: $(STAMP)

# Installed without byte-compiling every module: Python compiles, and caches, the ones imported.
$(STAMP): environment.txt pyproject.toml
	@found="$$($(PYTHON) -c 'import sys; print("%d.%d.%d" % sys.version_info[:3])')" || { \
	  echo "sixpoint needs Python $(PYTHON_FLOOR) or newer: '$(PYTHON)' did not run"; exit 1; }; \
	if [ "$$(printf '%s\n' "$(PYTHON_FLOOR)" "$$found" | sort -V | head -n 1)" != "$(PYTHON_FLOOR)" ]; then \
	  echo "sixpoint needs Python $(PYTHON_FLOOR) or newer; $(PYTHON) is Python $$found (set PYTHON=python3.12, for example)"; exit 1; fi
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check --no-compile -r environment.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

# Notebooks that read the real data; run and validated only when $SIXPOINT_VGG_DATA is set.
REAL_DATA_NOTEBOOKS := notebooks/05_real_images.ipynb notebooks/07_beyond_the_paper.ipynb
RUN_NOTEBOOKS := $(filter-out $(if $(SIXPOINT_VGG_DATA),,$(REAL_DATA_NOTEBOOKS)),$(NOTEBOOKS))

# The crossed search of the noise protocol (figures/noise_readings.csv and noise_confidence.csv)
# and the notebooks, which write disjoint files under figures/, two at a time (2 cores); the
# notebooks that read the search (08, 10) wait for it, the others run beside it.
SEARCH_READERS := notebooks/08_noise_readings.ipynb notebooks/10_readings_not_ruled_out.ipynb

reproduce: $(STAMP)
	@if [ -z "$(SIXPOINT_VGG_DATA)" ]; then echo "SKIPPED (real data absent, set SIXPOINT_VGG_DATA): $(REAL_DATA_NOTEBOOKS)"; fi
	$(MAKE) -j2 REPRODUCING=1 $(addprefix execute/,$(filter $(RUN_NOTEBOOKS),$(LONGEST_FIRST)) \
	  $(filter-out $(LONGEST_FIRST),$(RUN_NOTEBOOKS)))

protocol-search: $(STAMP)
	$(PY) -m sixpoint.study.simulated.protocol

# JupyterLab on the report, from the environment `make reproduce` made (LAB_ARGS adds options,
# e.g. LAB_ARGS="--no-browser --ServerApp.port=8888"; the browser test sets a port and a token).
lab: $(STAMP)
	$(VENV)/bin/jupyter lab notebooks/00_report.ipynb $(LAB_ARGS)

# The report (notebook 00) reads what every other notebook writes under figures/: it runs last.
REPORT := notebooks/00_report.ipynb

ifdef REPRODUCING
$(addprefix execute/,$(SEARCH_READERS)): protocol-search
execute/$(REPORT): $(addprefix execute/,$(filter-out $(REPORT),$(RUN_NOTEBOOKS)))
endif

execute/%.ipynb: $(STAMP)
	cd $(dir $*) && $(CURDIR)/$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
	  --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.record_timing=False $(notdir $*).ipynb
	$(PY) -c "from sixpoint.study.report import tidy_notebook; tidy_notebook('$*.ipynb')"

ifeq ($(SIXPOINT_VGG_DATA),)
NBVAL_SKIP := $(foreach nb,$(REAL_DATA_NOTEBOOKS),--ignore=$(nb))
endif

# pytest-xdist workers (2 cores); the notebooks go one notebook per worker (--dist loadscope
# keeps a notebook's cells in order on one kernel, as nbval requires). TEST_WORKERS=0 runs serially.
TEST_WORKERS ?= 2

test: $(STAMP)
	$(VENV)/bin/ruff check sixpoint tests
	$(PY) -m pytest -n $(TEST_WORKERS) sixpoint tests README.md
	$(MAKE) test-notebooks

# The notebooks alone, e.g. under another numeric back-end.
test-notebooks: $(STAMP)
	@if [ -z "$(SIXPOINT_VGG_DATA)" ]; then echo "SKIPPED (real data absent, set SIXPOINT_VGG_DATA): $(REAL_DATA_NOTEBOOKS)"; fi
	$(PY) -m pytest -n $(TEST_WORKERS) --dist loadscope --nbval notebooks \
	  --nbval-sanitize-with notebooks/sanitize.cfg $(NBVAL_SKIP)

# The browser test ten times, then the whole suite once, with every core kept busy by another
# process (tests/stress/under_load.py): the tests wait for states, never for time.
stress: $(STAMP)
	$(PY) tests/stress/under_load.py --repeat 10 -- $(PY) -m pytest -q tests/test_browser.py
	$(PY) tests/stress/under_load.py --repeat 1 -- $(MAKE) test

benchmark: $(STAMP)
	$(PY) -m sixpoint.benchmarks.accuracy
	$(PY) -m sixpoint.benchmarks.speed
	$(PY) -m sixpoint.benchmarks.profile_kernel

# environment.txt is the pinned lock of pyproject.toml's declarations (the package, its study,
# notebooks, derive and test extras): `make lock` resolves them afresh in a scratch venv.
lock:
	rm -rf .lock-venv && $(PYTHON) -m venv .lock-venv
	.lock-venv/bin/python -m pip install --quiet --disable-pip-version-check "setuptools>=77" wheel
	.lock-venv/bin/python -m pip install --quiet --disable-pip-version-check ".[test]"
	{ echo "# Pinned requirements for sixpoint: the lock of pyproject.toml's declarations. Regenerate with: make lock"; \
	  .lock-venv/bin/python -m pip freeze --all --exclude sixpoint --exclude pip; } > environment.txt
	rm -rf .lock-venv

clean:
	rm -rf $(VENV)
