# Thin wrapper: each setup step is a file target, so it runs once and is cached.
PY      := .venv/bin/python
SITE    := .venv/.site-deps
TEST    := .venv/.test-deps
NODE    := node_modules/.package-lock.json
PYODIDE := vendor/pyodide/.fetched

.PHONY: serve build test test-unit test-page bench mutate clean

serve: $(SITE) $(NODE) $(PYODIDE)
	$(PY) -m mkdocs serve --no-livereload --dev-addr 127.0.0.1:8000

build: $(SITE) $(NODE) $(PYODIDE)
	$(PY) -m mkdocs build --strict

# Both cores (pytest-xdist), each test sent to the worker that is free.
test: $(TEST) $(NODE) $(PYODIDE)
	$(PY) -m pytest -n 2

# The unit tests alone, in seconds: no browser, no site build.
test-unit: $(TEST)
	$(PY) -m pytest -n 2 -m "not page" --ignore=tests/test_build.py --ignore=tests/test_links.py --ignore=tests/test_parity.py

# One page test file in one engine, e.g. make test-page FILE=tests/test_frame_explorer_page.py
# or make test-page FILE=tests/test_engines_page.py ENGINE=webkit (ENGINE: firefox or webkit).
test-page: $(TEST) $(NODE) $(PYODIDE)
	$(PY) -m pytest $(FILE) $(if $(ENGINE),-k $(ENGINE))

bench: $(TEST) $(NODE) $(PYODIDE)
	$(PY) bench/boot.py

# Mutation testing of widgets/ and hooks/ with the unit tests (config: pyproject's [tool.mutmut]),
# from scratch so that no result outlives a change to the tests. Not part of `make test`: it is slow.
# MUTANTS narrows it, e.g. make mutate MUTANTS='widgets.scene*'.
mutate: $(TEST) $(NODE) $(PYODIDE)
	rm -rf mutants
	.venv/bin/mutmut run --max-children 2 $(MUTANTS:%='%')
	$(PY) scripts/mutation_report.py

.venv/bin/python:
	python3 -m venv .venv
	$(PY) -m pip install --quiet pip==26.0

$(SITE): pyproject.toml .venv/bin/python
	$(PY) -m pip install --quiet --group site
	touch $@

# mathutils 3.3.0 is built from source; its C code tests __LITTLE_ENDIAN__, which GCC does not
# define, and without it on x86 every order string ('XYZ' too) is refused. No cached wheel either.
$(TEST): pyproject.toml .venv/bin/python
	CFLAGS=-D__LITTLE_ENDIAN__ $(PY) -m pip install --quiet --no-cache-dir --group test
	touch $@

$(NODE): package.json package-lock.json
	npm ci --no-audit --no-fund

# The trimmed standard library and numpy follow the imports of the widgets: a widget change remakes them.
# The site group holds zstandard, which compresses them; zstd's decoder comes from npm.
$(PYODIDE): $(SITE) $(NODE) scripts/fetch_pyodide.py scripts/make_boot_assets.mjs .venv/bin/python $(wildcard widgets/*.py)
	$(PY) scripts/fetch_pyodide.py
	touch $@

clean:
	rm -rf site vendor .pytest_cache mutants
