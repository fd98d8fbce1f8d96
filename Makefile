# kitti-lang: the two commands a new user needs are `make demo` and `make test`.
# Both set everything up on a fresh machine (system library, .venv, Python packages) and are quick to re-run.
SHELL := /bin/bash
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-$(shell cat pyproject.toml | md5sum | cut -c1-12)
DEMO_OUT ?= outputs/demo

.PHONY: setup demo test bench clean sysdeps

setup: sysdeps $(STAMP)

# open3d needs libusb-1.0 at import time.
sysdeps:
	@if ! ldconfig -p 2>/dev/null | grep -q 'libusb-1.0.so.0'; then \
	  if [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null; then \
	    echo "installing Debian package libusb-1.0-0 (needed by open3d)"; \
	    (apt-get install -y -q libusb-1.0-0 >/dev/null 2>&1 || (apt-get update -q >/dev/null && apt-get install -y -q libusb-1.0-0 >/dev/null)) \
	      || { echo "error: could not install libusb-1.0-0; run: apt-get install -y libusb-1.0-0"; exit 1; }; \
	  else \
	    echo "error: open3d needs the system library libusb-1.0; install it with: sudo apt-get install -y libusb-1.0-0"; exit 1; \
	  fi; \
	fi

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found; kitti-lang needs Python 3.11"; exit 1; }
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	@echo "installing Python packages into $(VENV) (first run takes a few minutes)"
	@$(BIN)/pip install -q --upgrade pip
	@# torch first and pinned: 2.13.0 is the CPU build; an unpinned torch would pull a multi-GB CUDA build.
	@$(BIN)/pip install -q torch==2.13.0
	@$(BIN)/pip install -q -e '.[test]'
	@rm -f $(VENV)/.installed-*
	@touch $@

# The main job: every annotated route of KITTI 00, closed-loop, on the built-in digital twin (built into the
# cache on first use), with a rerun recording. Uses real KITTI instead when KITTI_ROOT holds sequence 00.
demo: setup
	$(BIN)/kitti-lang replay --seq 00 --out $(DEMO_OUT) --rerun $(DEMO_OUT)/replay-00.rrd
	@echo "open the recording with: $(BIN)/kitti-lang view $(DEMO_OUT)/latest  (add --web to view it in a browser)"

test: setup
	$(BIN)/python -m pytest tests

bench: setup
	@for f in benchmarks/*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

clean:
	rm -rf $(VENV) outputs .pytest_cache
