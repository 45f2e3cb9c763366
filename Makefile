# pyfuzzy: everything a fresh machine needs is installed by these targets.
#   make demo   - create .venv, build + install the release wheel, reproduce the paper into ./out/
#   make test   - fmt, clippy, rustdoc (warnings denied), layout check (tools/check_layout.py), stubtest + mypy, cargo test, no_std build, firmware in QEMU, wheel into .venv, pytest
#   make firmware-test - the Case 2 loop on an emulated Cortex-M4F (QEMU) against the host simulator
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

.PHONY: all demo test bench bench-peers rust-test lint typecheck nostd firmware-test wheel pytest clean

all: test

$(STAMP): requirements-dev.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --disable-pip-version-check -r requirements-dev.txt
	touch $(STAMP)

lint: $(STAMP) typecheck
	cargo fmt --all --check
	cargo fmt --manifest-path crates/arm_firmware/Cargo.toml --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --no-deps -q -p fuzzy_core -p arm_dyn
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

# arm_dyn without std (the control tick, no allocator), linted as such; the target build
# and its run are firmware-test's.
nostd:
	cargo build -p fuzzy_core --no-default-features
	cargo clippy -p arm_dyn --no-default-features -- -D warnings

# Installs the thumbv7em-none-eabihf target and QEMU when missing (apt-get as root), builds
# crates/arm_firmware, runs Case 2 on qemu-system-arm -M mps2-an386 and compares with the
# host simulator (tools/firmware_test.sh; outputs in target/firmware/).
firmware-test:
	bash tools/firmware_test.sh

wheel: $(STAMP)
	rm -rf $(WHEEL_DIR)
	$(VENV)/bin/maturin build --release --quiet -i $(PY) -o $(WHEEL_DIR)
	$(PY) -m pip install -q --disable-pip-version-check --force-reinstall --no-deps $(WHEEL_DIR)/pyfuzzy-*.whl

# pytest exits 5 when it collected no test: that is a failure here, like any non-zero status.
pytest: wheel
	cd tests && ../$(PY) -m pytest -q -p no:cacheprovider .

test: lint rust-test nostd firmware-test pytest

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
