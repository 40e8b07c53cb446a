# The README's two commands are `make run` and `make test`; each installs
# what is missing, configures and builds first. The other targets are for
# developers and CI.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build run test bench asan tsan format clean

all: build

deps:
	@tools/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the paper's trial 1 in the simulator.
run: build
	$(BUILD)/bin/mba run scenarios/aaai/trial1.yaml

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	for b in $(BUILD)/bin/bench_*; do $$b; done

# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer.
asan: deps
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMBA_SANITIZE=address,undefined \
	  -DMBA_BUILD_BENCHMARKS=OFF > /dev/null
	@cmake --build build-asan -j $(JOBS)
	cd build-asan && ctest --output-on-failure -j $(JOBS) -LE checks

# The threaded tests under ThreadSanitizer.
tsan: deps
	@cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMBA_SANITIZE=thread \
	  -DMBA_BUILD_BENCHMARKS=OFF > /dev/null
	@cmake --build build-tsan -j $(JOBS) --target test_threaded
	cd build-tsan && ctest --output-on-failure -L threaded

format: deps
	tools/check-format.sh --fix

clean:
	rm -rf $(BUILD) build-asan build-tsan
