# sixpoint: `make reproduce` regenerates every notebook and figure, `make test` checks everything.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

# Real data (Oxford VGG sequences) is read from $SIXPOINT_VGG_DATA; default to the shared copy.
ifneq ($(wildcard ../shared/data/vgg),)
SIXPOINT_VGG_DATA ?= $(abspath ../shared/data/vgg)
endif
export SIXPOINT_VGG_DATA
export MPLBACKEND := Agg
export PYTHONHASHSEED := 0

NOTEBOOKS := $(sort $(wildcard notebooks/*.ipynb))

.PHONY: setup reproduce test benchmark clean

setup: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r environment.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

reproduce: $(STAMP)
	cd notebooks && ../$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
	  --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.record_timing=False \
	  $(notdir $(filter-out $(if $(SIXPOINT_VGG_DATA),,$(REAL_DATA_NOTEBOOKS)),$(NOTEBOOKS)))

# Notebooks that read the real data; validated only when $SIXPOINT_VGG_DATA is set.
REAL_DATA_NOTEBOOKS := notebooks/05_real_images.ipynb
ifeq ($(SIXPOINT_VGG_DATA),)
NBVAL_SKIP := $(foreach nb,$(REAL_DATA_NOTEBOOKS),--ignore=$(nb))
endif

test: $(STAMP)
	$(PY) -m pytest sixpoint tests README.md
	@if [ -z "$(SIXPOINT_VGG_DATA)" ]; then echo "SKIPPED (real data absent, set SIXPOINT_VGG_DATA): $(REAL_DATA_NOTEBOOKS)"; fi
	$(PY) -m pytest --nbval notebooks --nbval-sanitize-with notebooks/sanitize.cfg $(NBVAL_SKIP)

benchmark: $(STAMP)
	$(PY) benchmarks/accuracy.py

clean:
	rm -rf $(VENV)
