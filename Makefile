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
	$(BUILD)/bench/mdem_bench

clean:
	rm -rf $(BUILD)
