# Two set-up commands: `make demo` (the main job on bundled defaults) and `make test` (what CI
# runs, .ci/run). Both install the Debian packages they need first (as root, non-interactive).
#   make test       the three steps below, in this order; the first failure stops it (9–11 min, 2 cores)
#     test-fast       the Release tree build/ and its whole ctest (≈ 4 min); what developers run
#     test-sanitized  the unit tests under ASan + UBSan in build-sanitize/, less the few labelled
#                     slow_under_sanitizers in tests/CMakeLists.txt (≈ 4 min with the build)
#     fuzz            each libFuzzer harness for FUZZ_SECONDS (60), FUZZ_JOBS (2) at a time (≈ 2 min)
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?=

DEBIAN_PACKAGES = build-essential cmake ninja-build pkg-config \
  libeigen3-dev libnlopt-cxx-dev libgsl-dev libyaml-cpp-dev libhdf5-dev hdf5-tools \
  libgtest-dev libcli11-dev libfmt-dev libcairo2-dev libplplot-dev plplot-driver-cairo \
  libxxhash-dev nlohmann-json3-dev libpugixml-dev libgif-dev \
  python3-paraview python3-h5py libopenmpi-dev openmpi-bin
# python3-paraview (ParaView 5.11 with pvpython and pvbatch): the test that loads run.xdmf in
# ParaView's XDMF readers (tests/solver/test_xdmf_paraview.cpp), docs/paraview_last_frame.py.
# python3-h5py: the test that follows a running run in SWMR mode (tests/app/test_live_run.cpp).
# libopenmpi-dev, openmpi-bin (Open MPI): `mpirun mdem sweep` and its test
# (tests/app/test_sweep.cpp); without them mdem builds and sweeps on local cores only.

.PHONY: deps configure build test test-fast demo bench clean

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

# One step after the other (also under make -j); variables given on the command line reach each.
test:
	$(MAKE) --no-print-directory test-fast
	$(MAKE) --no-print-directory test-sanitized
	$(MAKE) --no-print-directory fuzz

test-fast: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD)/mdem demo -o demo-output --force

bench: build
	$(BUILD)/bench/mdem_bench_throughput --cases lattice:10000,lattice:100000,wall,specimen --threads 1,2

clean:
	rm -rf $(BUILD)

# --- Sanitizers and fuzzing (docs/robustness.md, "Fuzzing and sanitizers") ---------------
# The tree built a second time by clang with AddressSanitizer + UBSan (MDEM_FUZZ=ON) in
# build-sanitize/. `make test-sanitized` (part of `make test`): only the unit-test executables,
# the mdem binary and the fuzzers are built, and ctest leaves out the tests labelled
# slow_under_sanitizers (the list and the reasons are in tests/CMakeLists.txt; they run in the
# Release step). `make sanitize`: the whole tree and every unit test under the sanitizers,
# slow ones included (≈ 17–22 min). `make fuzz` (part of `make test`): the saved regressions, then
# each libFuzzer harness for FUZZ_SECONDS on a copy of its seed corpus, FUZZ_JOBS at a time.
SANITIZE_BUILD ?= build-sanitize
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= 2
# Extra ctest arguments for the sanitized runs, e.g. -E 'Calibrate\.' to leave out more.
SANITIZE_CTEST_ARGS ?=
SANITIZE_PACKAGES = clang libclang-rt-14-dev libomp-14-dev
# -O2 without -DNDEBUG, line tables for symbolized reports. (-O1 was measured: it builds no
# faster, the time goes to the front end and the instrumentation, and the tests ran 7% slower.)
SANITIZE_CMAKE_FLAGS = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only" \
  -DMDEM_FUZZ=ON -DMDEM_BUILD_BENCH=OFF
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp:print_suppressions=0

.PHONY: sanitize-deps sanitize-configure sanitize test-sanitized fuzz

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

# The fuzzers are built here too, so that `make fuzz` after it only runs them. A name in the
# list of slow tests that matches no test (renamed, removed) stops the step: fix the list.
test-sanitized: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target mdem_unit_tests mdem_fuzzers
	@cd $(SANITIZE_BUILD) && ctest -N -L '^slow_under_sanitizers$$' | sed -n 's/^ *Test *#[0-9]*: //p' | sort >tests/slow_found.txt && \
	  if sort tests/slow_under_sanitizers.txt | cmp -s - tests/slow_found.txt; then \
	    echo "test-sanitized: left out (slow_under_sanitizers, tests/CMakeLists.txt):" $$(cat tests/slow_found.txt); \
	  else \
	    echo "test-sanitized: tests/CMakeLists.txt lists slow tests that do not exist:"; \
	    sort tests/slow_under_sanitizers.txt | comm -23 - tests/slow_found.txt; exit 1; \
	  fi
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) -LE '^slow_under_sanitizers$$' $(SANITIZE_CTEST_ARGS)

fuzz: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target mdem_fuzzers
	$(SANITIZE_ENV) fuzz/run_fuzzers.sh $(SANITIZE_BUILD) $(FUZZ_SECONDS) $(FUZZ_JOBS)
