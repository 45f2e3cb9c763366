# pyfuzzy: everything a fresh machine needs is installed by these targets.
#   make demo   - create .venv, build + install the release wheel, reproduce the paper into ./out/
#   make test   - fmt, clippy, layout check (tools/check_layout.py), stubtest + mypy, cargo test, no_std build, wheel into .venv, pytest
#   make bench  - criterion benches of the Rust crates + the Python bench script
#   make bench-peers - pyfuzzy against ferrifuzz, pyfuzzylite, simpful, scikit-fuzzy, numpy, Pinocchio

SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.deps-stamp
export PYO3_PYTHON := $(abspath $(PY))
WHEEL_DIR := target/wheels
TYPECHECK := tests/typecheck

.PHONY: all demo test bench bench-peers rust-test lint typecheck nostd wheel pytest clean

all: test

$(STAMP): requirements-dev.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --disable-pip-version-check -r requirements-dev.txt
	touch $(STAMP)

lint: $(STAMP) typecheck
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	$(PYTHON) tools/check_layout.py --allow-list

# The stubs against the wheel built from this tree: stubtest compares python/pyfuzzy/_native.pyi
# with the extension (allowlist: stub-only aliases); mypy --strict checks the package and
# tests/typecheck/readme_api.py (the README's API as a user calls it, not a pytest module),
# which then runs so that its annotations are also checked against the runtime values.
typecheck: wheel
	$(PY) -m mypy.stubtest pyfuzzy._native --mypy-config-file $(TYPECHECK)/mypy.ini --allowlist $(TYPECHECK)/stubtest_allowlist.txt
	$(PY) -m mypy --config-file $(TYPECHECK)/mypy.ini python/pyfuzzy $(TYPECHECK)
	$(PY) $(TYPECHECK)/readme_api.py

rust-test:
	cargo test

nostd:
	cargo build -p fuzzy_core --no-default-features

wheel: $(STAMP)
	rm -rf $(WHEEL_DIR)
	$(VENV)/bin/maturin build --release --quiet -i $(PY) -o $(WHEEL_DIR)
	$(PY) -m pip install -q --disable-pip-version-check --force-reinstall --no-deps $(WHEEL_DIR)/pyfuzzy-*.whl

# pytest exits 5 when it collected no test: that is a failure here, like any non-zero status.
pytest: wheel
	cd tests && ../$(PY) -m pytest -q -p no:cacheprovider .

test: lint rust-test nostd pytest

demo: wheel
	$(PY) -m pyfuzzy reproduce --out out

bench: wheel
	cargo bench -p fuzzy_core -p arm_dyn
	$(PY) benchmarks/criterion_summary.py
	$(PY) benchmarks/bench_python.py

# Peers (ferrifuzz, pyfuzzylite, simpful, scikit-fuzzy, Pinocchio) go into their own venv.
bench-peers: wheel
	bash benchmarks/peers/run.sh

clean:
	rm -rf $(VENV) target out
