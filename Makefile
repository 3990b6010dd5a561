# Thin wrapper over CMake presets. The two commands of the README:
#   make demo   installs dependencies, builds (Release, build/bin/wbgrasp) and runs the main job
#   make test   installs dependencies, builds and runs the default test suite
.PHONY: deps demo test test-all build asan bench fuzz install consumer clean

JOBS ?= 2
FUZZ_SECONDS ?= 15
DEMO_DIR ?= build/demo

deps:
	scripts/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

demo: build
	scripts/demo.sh $(DEMO_DIR)

test: build
	ctest --preset release -LE slow

test-all: build
	ctest --preset release

asan: deps
	cmake --preset asan-ubsan
	cmake --build --preset asan-ubsan -j $(JOBS)
	ctest --preset asan-ubsan -LE "slow|physics-long|learning-long|robustness-long"

fuzz:
	scripts/fuzz.sh $(FUZZ_SECONDS)

bench:
	scripts/install-deps.sh --bench
	cmake --preset bench
	cmake --build --preset bench -j $(JOBS)
	scripts/run-benchmarks.sh build/bench

install: build
	cmake --install build --prefix build/install

consumer: install
	cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=$(CURDIR)/build/install -DCMAKE_BUILD_TYPE=Release
	cmake --build build/consumer -j $(JOBS)
	build/consumer/wbgrasp_consumer

clean:
	rm -rf build
