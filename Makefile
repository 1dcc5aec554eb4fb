# A thin wrapper over CMake. `make run` and `make test` install the missing Debian packages,
# configure (once), build (incrementally) and run.

BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CTEST_ARGS ?=

# Debian 12 packages the build and the tests need.
PACKAGES := cmake g++ ninja-build make libeigen3-dev libboost-dev libboost-system-dev \
  nlohmann-json3-dev libwebsocketpp-dev liburdfdom-dev liburdfdom-headers-dev libsimbody-dev \
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev graphviz clang-format clang-tidy python3 \
  chromium chromium-driver
# Node.js runs the dashboard's tests and npm installs its packages: Debian's, unless a node is there.
NODE_PACKAGES := $(shell command -v node >/dev/null 2>&1 || echo nodejs npm)
DASHBOARD := web/dashboard

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
GENERATOR := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
# ccache, where installed, makes rebuilds of unchanged sources (a fresh build folder) cheap.
LAUNCHER := $(shell command -v ccache >/dev/null 2>&1 && echo "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")

.PHONY: all deps web-deps configure build run test bench install format tidy clean

all: build

deps:
	@missing=""; \
	for p in $(PACKAGES) $(NODE_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "deps: installing missing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing \
	    || { echo "deps: apt-get failed; install these packages by hand:$$missing" >&2; exit 1; }; \
	else \
	  echo "deps: all required Debian packages are installed"; \
	fi
	@$(MAKE) --no-print-directory web-deps

# The dashboard's packages, as package-lock.json pins them, whenever the lock file is newer.
web-deps: $(DASHBOARD)/node_modules/.package-lock.json
$(DASHBOARD)/node_modules/.package-lock.json: $(DASHBOARD)/package-lock.json $(DASHBOARD)/package.json
	cd $(DASHBOARD) && npm ci --no-audit --no-fund --loglevel=error
	@touch $@

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) $(GENERATOR) $(LAUNCHER) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: deps
	@$(MAKE) --no-print-directory $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The whole-body humanoid demo in real time, printing how well each task is met, with the API
# and the dashboard on http://127.0.0.1:$(PORT)/.
DEPLOYMENT ?= deploy/humanoid.json
PRINT ?= right_hand.errorNorm,gaze.errorNorm,com.errorNorm,sot.residuals
PORT ?= 8080
# A fixed token (make run TOKEN=...) lets an open dashboard reconnect after a restart.
TOKEN ?=
run: build
	$(BUILD_DIR)/bin/sot check $(DEPLOYMENT)
	$(BUILD_DIR)/bin/sot run $(DEPLOYMENT) --print $(PRINT) --port $(PORT) $(if $(TOKEN),--token $(TOKEN))

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

bench: build
	@for b in $(BUILD_DIR)/bin/sot-bench-*; do echo "== $$b"; $$b || exit 1; done

# bin/sot, lib/, lib/sot/plugins/ and share/sot/ under PREFIX (docs/architecture.md, "The layout").
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

format:
	find framework components web tests -path '*/node_modules' -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -print | xargs clang-format -i

tidy: build
	tests/tools/run_clang_tidy.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(DASHBOARD)/node_modules
