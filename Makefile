# The README's two commands: `make figures` and `make test`.
# Both build the virtual environment .venv from environment.txt first (once; again when
# environment.txt or pyproject.toml change), with the package installed in editable mode.

PYTHON ?= python3

# The same numbers on every x86-64 machine with AVX2: the BLAS (OpenBLAS), NumPy's own SIMD
# loops and the numba kernels use the Haswell (AVX2 + FMA) code paths even where AVX-512 ones
# exist, whose sums round differently in the last bits (enough to move an SGD fit or a near-tie
# trial). Measured: a trial's p_right differed by 4e-13 between an AVX2 and an AVX-512 machine.
export OPENBLAS_CORETYPE       ?= Haswell
export NUMBA_CPU_NAME          ?= haswell
export NPY_DISABLE_CPU_FEATURES ?= X86_V4 AVX512_ICL AVX512_SPR
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: all env figures test unit notebooks lint lab data clean

all: test

env: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m pip install --quiet --no-deps -e .
	touch $(STAMP)

## Regenerate every figure: all notebooks, headless, at paper scale, into figures/.
figures: $(STAMP)
	$(PY) -m topotrack reproduce

## Run every test: unit tests and doctests, then every notebook at its defaults under nbval.
test: $(STAMP)
	$(PY) -m pytest
	$(PY) -m pytest --nbval-lax --nbval-current-env notebooks/

unit: $(STAMP)
	$(PY) -m pytest

notebooks: $(STAMP)
	$(PY) -m pytest --nbval-lax --nbval-current-env notebooks/

lint: $(STAMP)
	$(PY) -m ruff check topotrack tests benchmarks

## Explore: JupyterLab on notebooks/, its kernel the project's Python (.venv) with the variables
## above. It prints the address to open (with its token); Ctrl-C twice stops it.
lab: $(STAMP)
	$(PY) -m jupyterlab notebooks $(if $(filter 0,$(shell id -u)),--allow-root)

clean:
	rm -rf build .pytest_cache .hypothesis .ruff_cache
