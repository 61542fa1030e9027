# The two commands of the README are `make book` and `make test`; everything runs
# in .venv, made from requirements.txt whenever it is missing or older than the
# files that define it.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
NOTEBOOKS := $(sort $(wildcard book/*.ipynb))
HTML   := _build/html

# Every Sphinx warning is an error; --keep-going reports all of them first, and
# --all rebuilds every page so that no warning hides behind the build cache.
JB_STRICT := -W -n --keep-going --all

.PHONY: help venv venv-rebuild book test unit nbval lint strict-book browser notebooks serve lab bench clean

help:
	@echo "make book       build the site into $(HTML) (strict: any warning fails)"
	@echo "make test       lint, unit/property tests, nbval over every notebook, strict build, browser tests"
	@echo "make notebooks  re-execute every notebook in place (before committing a notebook)"
	@echo "make serve      serve $(HTML) on http://127.0.0.1:8000"
	@echo "make lab        open the notebooks in JupyterLab with the project's kernel"
	@echo "make bench      time quatrot against scipy (a benchmark, not a test)"

# The environment is rebuilt only when requirements.txt changes (quatrot itself is
# installed editable, so code changes need no reinstall). flock serialises
# concurrent make runs, and the check is repeated under the lock so that a second
# run waits for the first instead of deleting the environment under it.
$(STAMP): requirements.txt
	@flock $(VENV).lock $(MAKE) --no-print-directory venv-rebuild

venv-rebuild:
	@if [ -f $(STAMP) ] && [ $(STAMP) -nt requirements.txt ]; then exit 0; fi; \
	set -e; \
	echo "creating $(VENV) from requirements.txt"; \
	rm -rf $(VENV); \
	$(PYTHON) -m venv $(VENV); \
	$(BIN)/python -m pip install --quiet --upgrade pip; \
	$(BIN)/python -m pip install --quiet -r requirements.txt; \
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (quatrot)" >/dev/null; \
	touch $(STAMP)

venv: $(STAMP)

book: $(STAMP)
	$(BIN)/jupyter-book build . $(JB_STRICT)
	@echo "$(abspath $(HTML)/index.html)"

lint: $(STAMP)
	$(BIN)/ruff check .

unit: $(STAMP)
	$(BIN)/python -m pytest tests src/quatrot -m "not browser"

# nbval re-runs every notebook in this environment and compares each cell's
# stored output with the new one.
nbval: $(STAMP)
	$(BIN)/python -m pytest --nbval --nbval-current-env --nbval-cell-timeout=600 \
		-p no:doctest -o addopts="" book

strict-book: book

browser: $(STAMP)
	$(BIN)/python -m pytest tests -m browser

test: lint unit nbval strict-book browser

notebooks: $(STAMP)
	$(BIN)/jupyter nbconvert --to notebook --execute --inplace \
		--ExecutePreprocessor.kernel_name=python3 --ExecutePreprocessor.timeout=600 $(NB)$(if $(NB),,$(NOTEBOOKS))

serve:
	@test -f $(HTML)/index.html || { echo "no site yet: run 'make book' first"; exit 1; }
	$(PYTHON) -m http.server 8000 --bind 127.0.0.1 --directory $(HTML)

lab: $(STAMP)
	$(BIN)/jupyter lab --notebook-dir=book

bench: $(STAMP)
	$(BIN)/python benchmarks/bench.py

clean:
	rm -rf _build
