# Two set-up commands: `make demo` (the main job on bundled defaults) and `make test`.
# Both install the Debian packages they need first (as root, non-interactive).
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?=

DEBIAN_PACKAGES = build-essential cmake ninja-build pkg-config \
  libeigen3-dev libnlopt-cxx-dev libgsl-dev libyaml-cpp-dev libhdf5-dev hdf5-tools \
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libfmt-dev libcairo2-dev libplplot-dev plplot-driver-cairo

.PHONY: deps configure build test demo bench clean

# Installs only what is missing, so a second call costs a dpkg query and nothing more.
deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD)/mdem demo -o demo-output

bench: build
	$(BUILD)/bench/mdem_bench_throughput --cases lattice:10000,lattice:100000,wall,specimen --threads 1,2

clean:
	rm -rf $(BUILD)

# --- Sanitizers and fuzzing (docs/robustness.md, "Fuzzing and sanitizers") ---------------
# `make sanitize`: the whole tree built by clang with AddressSanitizer + UBSan (MDEM_FUZZ=ON),
# and the unit tests run under them. `make fuzz`: the libFuzzer harnesses of that tree, each
# for FUZZ_SECONDS on a copy of its seed corpus. Neither is part of `make test`.
SANITIZE_BUILD ?= build-sanitize
FUZZ_SECONDS ?= 60
# Extra ctest arguments for the sanitized run, e.g. -E 'Calibrate\.' to leave out the slowest.
SANITIZE_CTEST_ARGS ?=
SANITIZE_PACKAGES = clang libclang-rt-14-dev libomp-14-dev
# -O2 without -DNDEBUG, line tables for symbolized reports.
SANITIZE_CMAKE_FLAGS = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only" \
  -DMDEM_FUZZ=ON -DMDEM_BUILD_BENCH=OFF
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp:print_suppressions=0

.PHONY: sanitize-deps sanitize-configure sanitize fuzz

sanitize-deps: deps
	@missing=$$(for p in $(SANITIZE_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi

sanitize-configure: sanitize-deps
	cmake -S . -B $(SANITIZE_BUILD) -G Ninja $(SANITIZE_CMAKE_FLAGS)

sanitize: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) $(SANITIZE_CTEST_ARGS)

fuzz: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target mdem_fuzzers
	$(SANITIZE_ENV) fuzz/run_fuzzers.sh $(SANITIZE_BUILD) $(FUZZ_SECONDS)
