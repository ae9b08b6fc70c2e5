# The two commands of the README. Each creates .venv on first use, installs the
# exact pins of environment.txt and hoverlib (editable), then runs.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
PY ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: book pdf pdf-tools test test-portable outputs scorecard lint bench browser-test chromium clean lab whatif

$(STAMP): environment.txt pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -r environment.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $@

## make book: execute every notebook and build the offline static site (warnings are errors).
## Notebooks execute through jupyter-cache; tools/cache_key.py empties the cache whenever
## hoverlib, data/, the benchmark table or the pins change, so nothing cached hides a
## re-derivation; tools/execute_cache.py executes what the cache lacks on every core.
CACHE := book/_build/.jupyter_cache
book: $(STAMP)
	$(BIN)/python tools/cache_key.py $(CACHE)
	$(BIN)/python tools/execute_cache.py $(CACHE)
	rm -rf book/_build/html book/_build/jupyter_execute book/_build/.doctrees
	$(BIN)/jupyter-book build book -n -W --keep-going
	$(BIN)/python tools/check_offline.py book/_build/html
	@echo "book: book/_build/html/index.html"

## make pdf: the whole book as one PDF, book/_build/pdf/book.pdf, copied into the site as book.pdf (every
## page's download menu links it). The single-page HTML build of the same executed notebooks (jupyter-cache,
## as make book) is printed by Debian's Chromium (tools/print_pdf.py: title page with the provenance, contents
## with page numbers, page numbers in the footer, bookmarks); it fails on a missing chapter, a MathJax error
## or a missing image, and reads the PDF back with poppler's pdftotext.
pdf: $(STAMP) chromium pdf-tools
	$(BIN)/python tools/cache_key.py $(CACHE)
	$(BIN)/python tools/execute_cache.py $(CACHE)
	rm -rf book/_build/singlehtml
	$(BIN)/jupyter-book build book --builder singlehtml -n -W --keep-going
	$(BIN)/python tools/print_pdf.py book/_build/singlehtml book/_build/pdf/book.pdf
	if [ -d book/_build/html ]; then cp book/_build/pdf/book.pdf book/_build/html/book.pdf; fi

## make pdf-tools: Debian's poppler-utils (pdftotext) for make pdf's check, installed with apt-get when missing
pdf-tools:
	command -v pdftotext >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq poppler-utils; }

## make test: unit, data and ledger tests plus nbval over every notebook, one pytest run, on
## $(WORKERS) processes (pytest-xdist; --dist loadfile keeps each notebook's cells in order on one
## worker, as nbval requires); WORKERS=0 runs in one process
WORKERS ?= 2
XDIST = $(if $(filter 0,$(WORKERS)),,-n $(WORKERS) --dist loadfile)
test: $(STAMP)
	$(BIN)/python -m pytest tests book --nbval --nbval-current-env \
		--nbval-sanitize-with tests/nbval_sanitize.cfg -p no:cacheprovider $(XDIST)

## make test-portable: nbval again, under another floating-point environment (numpy's wide SIMD
## kernels off, another OpenBLAS core type), as on a reader's machine; CI runs it after make test
PERTURB := NPY_DISABLE_CPU_FEATURES="AVX2,FMA3,F16C,AVX512F,AVX512CD,AVX512_SKX" OPENBLAS_CORETYPE=Nehalem
test-portable: $(STAMP)
	$(PERTURB) $(BIN)/python -m pytest book --nbval --nbval-current-env \
		--nbval-sanitize-with tests/nbval_sanitize.cfg -p no:cacheprovider $(XDIST)

## make outputs [NB=stem ...]: re-execute notebooks in place, writing the stored outputs nbval compares
outputs: $(STAMP)
	$(BIN)/python tools/execute_notebooks.py $(NB)

## make lab: JupyterLab on book/, with this environment's python3 kernel (its kernelspec first on the path)
LAB_ARGS ?=
lab: $(STAMP)
	JUPYTER_PATH="$(CURDIR)/$(VENV)/share/jupyter" $(BIN)/jupyter lab --notebook-dir=book \
		$(if $(filter 0,$(shell id -u)),--allow-root) $(LAB_ARGS)

## make whatif NB=stem PARAMS="name=value ...": re-execute one chapter with other parameters into
## build/whatif/ (never book/) and compare its ledger rows with the defaults
whatif: $(STAMP)
	@test -n "$(NB)" || { echo 'usage: make whatif NB=ch05_static_measurements PARAMS="c_d=0.6 rho=1.2"' >&2; exit 2; }
	$(BIN)/python -m hoverlib.whatif $(NB) $(PARAMS)

scorecard: $(STAMP)
	$(BIN)/python -m hoverlib.replication

## make lint: ruff, and the layer contracts of pyproject.toml (import-linter: layers import only downward,
## no chapter imports another, no import circle)
lint: $(STAMP)
	$(BIN)/ruff check hoverlib tests tools benchmarks tests_browser book/_ext
	$(BIN)/lint-imports --no-cache

## make bench [QUICK=1]: one table of timings (responses vs python-control, identification fits,
## each notebook, the whole book cold and cached); QUICK=1 is a seconds-long smoke run
bench: $(STAMP)
	$(BIN)/python benchmarks/run.py $(if $(QUICK),--quick,)

## make chromium: Debian's chromium for the browser test, installed with apt-get when missing (CI does this)
chromium:
	test -x /usr/bin/chromium || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; }

## make browser-test: every page of the built site (make book first; make pdf for the whole-book link) in
## headless Chromium (Debian's chromium, /usr/bin/chromium) at 1280 and 390 px; screenshots and the defect
## counts (defects.md) in book/_build/browser/; not part of make test
browser-test: $(STAMP)
	test -f book/_build/html/index.html || { echo "browser-test: run make book first" >&2; exit 1; }
	$(BIN)/python -m pytest tests_browser -p no:cacheprovider

clean:
	rm -rf book/_build $(VENV)
