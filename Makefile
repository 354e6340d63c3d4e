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

# The main job. Until the robot loop exists, the most complete real job: which backends run here, every
# fast backend cross-checked against the reference, and a short benchmark with its speed-up ratios.
run: build
	$(WEFT) backends
	$(WEFT) check all --backend all --cases 200
	$(WEFT) bench integral --filter '640x480/planes:(1|13)/' --repetitions 3 --min-time 0.1 --json build/$(PRESET)/run-bench.json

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
	$(WEFT) bench all --repetitions 5 --min-time 0.1 --cpus $(CPUS) --json $(BENCH_JSON)

clean:
	rm -rf build
