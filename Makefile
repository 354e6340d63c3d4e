# The two quick-start commands (`make run`, `make test`) and the other jobs. Each sets up, configures and
# builds first, so a fresh Debian 12 clone needs nothing else.
PRESET ?= release
WEFT := build/$(PRESET)/bin/weft
BENCH_JSON ?= bench_results/baseline-2core-epyc.json

.PHONY: setup configure build run test check bench clean

setup:
	bash scripts/setup.sh

configure: setup
	cmake --preset $(PRESET)

build: configure
	cmake --build --preset $(PRESET)

# The main job: the simulated robot loop for one garment from an emulated pile (seed 002 §VII) with its
# latency report and verdict, every perception stage that exists timed against the papers' latency budgets
# on frames of the pile and on recorded Kinect frames, and a 4-episode fold-from-pile trial (tables, JSON,
# charts and Chrome traces in build/$(PRESET)/) and a 4-episode coat-check trial (seed 004 §V-B), after the
# table of which backends this machine can run.
# The loop's forests are trained first when build/$(PRESET)/cache lacks them (loop_forest, minutes, once).
# `weft robot` exits 1 when the garment was not folded: the run goes on to show every report, and stops
# only for bad input (2) or an internal error (3).
run: build
	cmake --build --preset $(PRESET) --target loop_forest
	$(WEFT) backends
	$(WEFT) robot --scene pile-3 --seed 2 --json build/$(PRESET)/robot-pile-3.json --trace build/$(PRESET)/robot-pile-3.trace.json || test $$? -eq 1
	$(WEFT) loop --scene pile-3 --json build/$(PRESET)/loop-pile-3.json --trace build/$(PRESET)/loop-pile-3.trace.json
	$(WEFT) loop --scene clopema --json build/$(PRESET)/loop-clopema.json
	$(WEFT) trials --task fold-from-pile --trials 4 --seed 2 --json build/$(PRESET)/trials-fold.json --chart build/$(PRESET)/trials-fold.png
	$(WEFT) trials --task coat-check --trials 4 --seed 2 --json build/$(PRESET)/trials-coat-check.json

# Every test but the slow ones (ctest label `slow`); `make check` runs those too.
test: build
	ctest --preset $(PRESET)

check: build
	ctest --preset check

# Refreshes the committed baseline: every suite, 5 repetitions, every thread pinned to CPUS (default 0,1).
# Judge a new run against it with `weft compare $(BENCH_JSON) NEW.json`.
CPUS ?= 0,1
bench: build
	scripts/describe_machine.sh > $(BENCH_JSON:.json=.machine.md)
	$(WEFT) bench all --repetitions 5 --min-time 0.1 --cpus $(CPUS) --json $(BENCH_JSON) --chart $(BENCH_JSON:.json=.speedups.png)

clean:
	rm -rf build
