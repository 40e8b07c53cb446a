# The README's two commands are `make run` and `make test`; each installs
# what is missing, configures and builds first. The other targets are for
# developers and CI.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build run test bench asan tsan fuzz format clean

all: build

deps:
	@tools/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the paper's trial 2 in the simulator, with the built-in planner.
run: build
	$(BUILD)/bin/mba run scenarios/aaai/trial2.yaml

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	for b in $(BUILD)/bin/bench_*; do $$b; done

# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer.
asan: deps
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMBA_SANITIZE=address,undefined \
	  -DMBA_BUILD_BENCHMARKS=OFF > /dev/null
	@cmake --build build-asan -j $(JOBS)
	cd build-asan && LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan.supp ctest --output-on-failure -j $(JOBS) -LE "checks|decision"

# The threaded tests under ThreadSanitizer.
tsan: deps
	@cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMBA_SANITIZE=thread \
	  -DMBA_BUILD_BENCHMARKS=OFF > /dev/null
	@cmake --build build-tsan -j $(JOBS) --target test_threaded
	cd build-tsan && ctest --output-on-failure -L threaded

# The parsers under libFuzzer (clang, with AddressSanitizer and UBSan), each
# for FUZZ_SECONDS from the seed corpora in fuzz/corpus/; or, with FUZZ_RUNS
# set, for that many inputs from a fixed seed, which CI uses so that its
# verdict is the same on every run of the same commit. An input that takes
# more than a minute or 2 GB is a finding, so a hang fails fast, not CI's clock.
FUZZ_SECONDS ?= 30
FUZZ_RUNS ?=
FUZZ_LIMIT = $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) -seed=1,-max_total_time=$(FUZZ_SECONDS))
fuzz: deps
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMBA_SANITIZE=address,undefined,fuzzer-no-link -DMBA_BUILD_FUZZERS=ON -DMBA_BUILD_TESTS=OFF -DMBA_BUILD_BENCHMARKS=OFF > /dev/null
	@cmake --build build-fuzz -j $(JOBS) --target fuzz_image fuzz_map_file fuzz_scenario_file fuzz_event_log fuzz_pddl fuzz_application_file fuzz_expression
	@for f in image map_file scenario_file event_log pddl application_file expression; do \
	  mkdir -p build-fuzz/corpus/$$f && cp -n fuzz/corpus/$$f/* build-fuzz/corpus/$$f/ 2>/dev/null; \
	  echo "fuzz_$$f: $(FUZZ_LIMIT)"; \
	  build-fuzz/bin/fuzz_$$f $(FUZZ_LIMIT) -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/ \
	    build-fuzz/corpus/$$f > build-fuzz/fuzz_$$f.log 2>&1 || { tail -40 build-fuzz/fuzz_$$f.log; exit 1; }; \
	  grep -E "stat::number_of_executed_units" build-fuzz/fuzz_$$f.log; \
	done

format: deps
	tools/check-format.sh --fix

clean:
	rm -rf $(BUILD) build-asan build-tsan build-fuzz
