# kitti-lang: the two commands a new user needs are `make demo` and `make test`.
# Both set everything up on a fresh machine (system library, .venv, Python packages) and are quick to re-run.
SHELL := /bin/bash
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-$(shell cat pyproject.toml | md5sum | cut -c1-12)
DEMO_OUT ?= outputs/demo

.PHONY: setup demo test lint bench reports clean sysdeps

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
	@# the NLE's greedy decoder (language/compiled.py) compiles on its first call and caches the result in
	@# cache_dir()/numba: compile it here, once, so that the first bulk encoding (nle-eval, a benchmark) does not
	@# wait for it (a short command reads its few instructions with the numpy decoder)
	@echo "compiling the NLE's greedy decoder (numba; once, ~15 s)"
	@$(BIN)/python -c "from kitti_lang.language.encode import NaturalLanguageEncoder as E; E.load(compiled=True).encode('take the second left')" >/dev/null || echo "warning: compiling the NLE decoder failed; it compiles on first bulk use instead"
	@rm -f $(VENV)/.installed-*
	@touch $@

# The main job: every annotated route of KITTI 00, closed-loop, on the built-in digital twin (built into the
# cache on first use), with a rerun recording. Uses real KITTI instead when KITTI_ROOT holds sequence 00.
demo: setup
	$(BIN)/kitti-lang replay --seq 00 --out $(DEMO_OUT) --rerun $(DEMO_OUT)/replay-00.rrd
	@echo "open the recording with: $(BIN)/kitti-lang view $(DEMO_OUT)/latest  (add --web to view it in a browser)"

# ruff (rules in pyproject [tool.ruff]) and import-linter (the layers and library fences in [tool.importlinter]).
lint: setup
	$(BIN)/ruff check kitti_lang tests benchmarks
	$(BIN)/lint-imports --no-cache

test: lint
	$(BIN)/python -m pytest tests

# Every page under reports/ from the committed code and the shipped checkpoints (outputs/ holds the JSON behind
# them), one target per page group so that they can be regenerated piecewise; `make reports` runs them all in
# protocol order: validation first (selection.md: the replay settings chosen there), then the test pages, each
# reported once. Each target refuses uncommitted changes (every page names the commit that made it) and prints
# its minutes and the load average. realism.md needs the real scans of ../shared/kitti/drive00: `make reports`
# skips it, saying so, where they are missing. The benchmark pages (reports-bench) come last: they time this machine.
JOBS ?= 2
# waypoint-network pages: clean worlds and their KITTI-like twins / towns (profile kitti) side by side. The twins'
# default profile is kitti (sequences.yaml twin_profile), so the clean ones are named NAME@clean.
comma := ,
TEST_CLEAN := town2,00@clean,01@clean,02@clean,03@clean
TEST_WORLDS := $(TEST_CLEAN),town2@kitti,00@kitti,01@kitti,02@kitti,03@kitti
VAL_SEQS := 04,08,09,10
VAL_TOWNS := town1-seed7,town2-seed7,town1-seed11,town2-seed11,town1-seed23,town2-seed23
VAL_WORLDS := $(subst $(comma),@clean$(comma),$(VAL_SEQS))@clean,$(VAL_TOWNS),$(subst $(comma),@kitti$(comma),$(VAL_SEQS)$(comma)$(VAL_TOWNS))@kitti
KL := $(BIN)/kitti-lang
# $(call timed,NAME,COMMANDS): run COMMANDS (a shell list), then print NAME's minutes and the load average
timed = @echo "== $(1): start $$(date -u +%H:%M) UTC, load $$(cut -d' ' -f1-3 /proc/loadavg)"; start=$$(date +%s); \
	$(2) && echo "== $(1): $$(( ($$(date +%s) - start + 30) / 60 )) min, load $$(cut -d' ' -f1-3 /proc/loadavg)"

.PHONY: reports-guard reports-selection reports-replay reports-tables reports-unseen reports-wgn reports-summary reports-realism reports-nle reports-axes reports-bench

reports-guard: setup
	@# the NLE checkpoint's config.json is left out: its "metrics" (commit, timing) are what reports-nle writes there
	@git diff --quiet HEAD -- kitti_lang annotations sequences.yaml pyproject.toml Makefile ':!kitti_lang/resources/models/nle/config.json' || { echo "error: uncommitted changes under kitti_lang/, annotations/, sequences.yaml, pyproject.toml or Makefile; commit first so every page names a commit that made it"; exit 1; }

# selection.md: the replay settings chosen on validation worlds (each under clean and kitti); then the annotations'
# drivability check (every route in the twins of both profiles)
SEL_BASE := 04,08,09,10,town1-seed7,town2-seed7
SEL_WORLDS := $(subst $(comma),@clean$(comma),$(SEL_BASE))@clean,$(subst $(comma),@kitti$(comma),$(SEL_BASE))@kitti
reports-selection: reports-guard
	$(call timed,reports-selection,$(KL) select-replay --worlds $(SEL_WORLDS) --variants current$(comma)branch-steps-1$(comma)no-snap$(comma)hold-10 --town-routes 6$(comma)3$(comma)2 --jobs $(JOBS) --out outputs/selection/replay.json --report reports/selection.md && $(KL) annotate --check)

# replay.md: every annotated route of the test twins 00-03, clean and KITTI-like
reports-replay: reports-guard
	$(call timed,reports-replay,$(KL) replay-report --jobs $(JOBS) --models cnn-d$(comma)ed$(comma)ed-nosem --profiles clean$(comma)kitti --out reports/replay.md)

# table6.md (Table VI sweep) and tables4-5.md (route benchmark in town1 / town2); both rewrite summary.md
reports-tables: reports-guard
	$(call timed,reports-tables,$(KL) sweep --jobs $(JOBS) --profiles clean$(comma)kitti && $(KL) benchmark --jobs $(JOBS) --profiles clean$(comma)kitti)

# reports/unseen: the route benchmark (CNN-D) in towns of other seeds (7, 11, 23 validation; 31, 42 test)
reports-unseen: reports-guard
	$(call timed,reports-unseen,$(KL) benchmark --models cnn-d --town-seed 7$(comma)11$(comma)23$(comma)31$(comma)42 --jobs $(JOBS) --out reports/unseen)

# wgn.md: the three shipped networks on the validation worlds, then once on the test worlds; inference timing;
# with outputs/wgn/select-cnn-d.json (the CNN-D re-selection; its candidate checkpoint is not in the tree) first
reports-wgn: reports-guard
	$(call timed,reports-wgn,$(KL) wgn eval --models cnn-d$(comma)ed$(comma)ed-nosem --worlds $(VAL_WORLDS) --jobs $(JOBS) --out outputs/wgn/eval-validation.json --title 'Validation worlds: the three shipped networks' && \
	$(KL) wgn eval --models cnn-d$(comma)ed$(comma)ed-nosem --no-snap --worlds $(TEST_WORLDS) --jobs $(JOBS) --out outputs/wgn/eval.json --title 'Test worlds: the three shipped networks' && \
	$(BIN)/python benchmarks/bench_wgn.py --json outputs/wgn/bench.json && \
	$(KL) wgn report $(wildcard outputs/wgn/select-cnn-d.json) outputs/wgn/eval-validation.json outputs/wgn/eval.json --bench outputs/wgn/bench.json)

# summary.md alone, from the CSV files and pages already under reports/
reports-summary: reports-guard
	$(call timed,reports-summary,$(KL) summary)

reports-realism: reports-guard
	$(call timed,reports-realism,$(KL) realism --root $(REAL_DRIVE) --profile clean$(comma)kitti)

# nle.md: the NLE's inference benchmark, then its accuracy on every split (test, held-out constructions, long plans,
# hand-written sets, ...) and the rule parser's disagreement; --record stores the metrics in the checkpoint's config.json
reports-nle: reports-guard
	$(call timed,reports-nle,$(BIN)/python benchmarks/bench_nle.py --n 300 --repeat 3 --json outputs/bench_nle.json && \
	$(KL) nle-eval --record --report reports/nle.md --bench outputs/bench_nle.json)

# reports/axes: Table VI under the realism axes (label noise, every 4th scan, KISS-ICP poses) on the KITTI-like twins
reports-axes: reports-guard
	$(call timed,reports-axes,$(KL) sweep --lateral 0 --seeds 1 --label-noise 0.1$(comma)0.3 --map-every 4 --map-poses kiss-icp --jobs $(JOBS) --out reports/axes)

# the benchmark pages: twin builds (each from an empty cache), the Ray scale-out and the full-evaluation time
reports-bench: reports-guard
	$(call timed,reports-bench,$(BIN)/python benchmarks/bench_synth.py --build-only --record reports/bench-synth.md && \
	$(BIN)/python benchmarks/bench_ray.py --runs jobs2$(comma)ray2 --repeat 1 --record reports/bench-ray.md && \
	$(BIN)/python benchmarks/bench_full_eval.py --record reports/bench-full-eval.md)

REAL_DRIVE := ../shared/kitti/drive00
reports: reports-guard
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory reports-selection reports-replay reports-tables reports-unseen reports-wgn reports-axes reports-nle && \
	if [ -d $(REAL_DRIVE)/sequences/00 ]; then $(MAKE) --no-print-directory reports-realism; \
	else echo "== reports-realism: skipped ($(REAL_DRIVE) holds no real scans of 00; realism.md is left as it is)"; fi && \
	$(MAKE) --no-print-directory reports-bench reports-summary && \
	echo "make reports: $$(( ($$(date +%s) - start + 30) / 60 )) min in all, load $$(cut -d' ' -f1-3 /proc/loadavg)"

bench: setup
	@for f in benchmarks/*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

clean:
	rm -rf $(VENV) outputs .pytest_cache
