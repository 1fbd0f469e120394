# VTK PreIntegration: the commands a user types.
#   make demo     render the demo picture (installs dependencies, builds first)
#   make test     install dependencies, build, run every test under Xvfb
#   make bench    run the benchmarks (not part of the tests)
#   make docs     HTML API documentation (Doxygen) in build/docs/html (not part of the tests)
#   make install PREFIX=/some/prefix
BUILD   ?= build
PREFIX  ?= /usr/local
PYTHON  ?= /usr/bin/python3
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
# -noreset: Xvfb otherwise resets when its last client disconnects, and a test that opens
# its next window during that reset gets "bad X server connection" (and aborts).
XVFB    ?= xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"
CMAKE_ARGS ?=

export PYTHONPATH := $(CURDIR)/$(BUILD)/python$(if $(PYTHONPATH),:$(PYTHONPATH))

.PHONY: all deps configure build test demo bench docs install clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DPython3_EXECUTABLE=$(PYTHON) $(CMAKE_ARGS)

configure: $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: deps
	@$(MAKE) --no-print-directory build
	cd $(BUILD) && $(XVFB) ctest --output-on-failure -j $(JOBS)

demo: deps
	@$(MAKE) --no-print-directory build
	$(XVFB) $(PYTHON) Examples/Python/demo.py --output $(BUILD)/demo.png

bench: deps
	@$(MAKE) --no-print-directory build
	$(XVFB) $(PYTHON) Testing/Benchmarks/run.py $(BENCH_ARGS)

# Doxygen is not one of scripts/install-deps.sh's packages (the tests do not need it):
# installed here, only when missing, the same way (apt-get, sudo when not root).
docs:
	@command -v doxygen >/dev/null 2>&1 || { \
	  echo "docs: installing doxygen"; \
	  sudo=""; [ "$$(id -u)" -eq 0 ] || sudo=sudo; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  $$sudo apt-get update -qq && \
	  $$sudo apt-get install -y -qq --no-install-recommends doxygen; }
	@mkdir -p $(BUILD)/docs
	( cat docs/Doxyfile; \
	  echo "OUTPUT_DIRECTORY = $(BUILD)/docs"; \
	  echo "PROJECT_NUMBER = $$(git describe --always --dirty 2>/dev/null || echo unknown)" \
	) | doxygen -
	@echo "docs: $(BUILD)/docs/html/index.html"

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

clean:
	rm -rf $(BUILD)
