# VTK PreIntegration: the commands a user types.
#   make demo     render the demo picture (installs dependencies, builds first)
#   make test     install dependencies, build, run every test under Xvfb
#   make bench    run the benchmarks (not part of the tests)
#   make soak     the soak benchmark alone (memory under thousands of changing frames)
#   make docs     HTML API documentation (Doxygen) in build/docs/html (not part of the tests)
#   make paraview-plugin  the ParaView 5.11 plugin in build/paraview (installs ParaView)
#   make install PREFIX=/some/prefix  (the plugin too, when it is built)
#   make vtk-osmesa       build VTK 9.7.0 headless (OSMesa) into the cache (scripts/build-vtk.sh)
#   make test-vtk-osmesa  the module and every test against it, without X (build-vtk-osmesa/)
BUILD   ?= build
PREFIX  ?= /usr/local
PYTHON  ?= /usr/bin/python3
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
# -noreset: Xvfb otherwise resets when its last client disconnects, and a test that opens
# its next window during that reset gets "bad X server connection" (and aborts).
XVFB    ?= xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"
CMAKE_ARGS ?=
# The ParaView plugin's build tree (ParaView/pv-run and the ParaView tests find it here).
PVBUILD ?= $(BUILD)/paraview
export PREINTEGRATION_PV_BUILD := $(abspath $(PVBUILD))

export PYTHONPATH := $(CURDIR)/$(BUILD)/python$(if $(PYTHONPATH),:$(PYTHONPATH))

.PHONY: all deps configure build test demo bench soak docs install clean paraview-plugin \
  vtk-osmesa test-vtk-osmesa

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
	@$(MAKE) --no-print-directory paraview-plugin PV_SETUP_ARGS=--soft
	cd $(BUILD) && $(XVFB) ctest --output-on-failure -j $(JOBS)

# VTK 9.7.0 without X: OSMesa render windows, Python for $(PYTHON), the modules the project
# uses (scripts/build-vtk.sh; hours on 2 cores the first time, then reused from
# $${PREINTEGRATION_CACHE:-$$HOME/.cache/preintegration}). VTK_SOURCE_DIR=/path/to/vtk for a
# local source tree (else it clones tag v9.7.0). Not part of `make test` (CI).
VTK_OSMESA_BUILD ?= build-vtk-osmesa
vtk-osmesa:
	PYTHON=$(PYTHON) scripts/build-vtk.sh

# The module against that VTK in $(VTK_OSMESA_BUILD)/, then the whole ctest suite with no
# X server at all (DISPLAY unset; no Xvfb).
test-vtk-osmesa: deps vtk-osmesa
	cmake -S . -B $(VTK_OSMESA_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DPython3_EXECUTABLE=$(PYTHON) -DVTK_DIR=$$(PYTHON=$(PYTHON) scripts/build-vtk.sh --print-vtk-dir) \
	  $(CMAKE_ARGS)
	cmake --build $(VTK_OSMESA_BUILD) -j $(JOBS)
	cd $(VTK_OSMESA_BUILD) && env -u DISPLAY -u PYTHONPATH ctest --output-on-failure -j $(JOBS)

# ParaView (Debian's paraview, paraview-dev; python3-paraview unpacked, not installed:
# it conflicts with python3-vtk9) and the plugin, built through ParaView/pv-run.
# PV_SETUP_ARGS=--soft (make test): where ParaView cannot be set up, say why in
# $(PVBUILD)/SKIPPED (the ParaView tests then skip) instead of failing.
paraview-plugin:
	ParaView/pv-setup $(PV_SETUP_ARGS) $(PVBUILD)
	@if [ -f $(PVBUILD)/SKIPPED ]; then \
	  echo "paraview-plugin: not built: $$(cat $(PVBUILD)/SKIPPED)"; \
	else \
	  [ -f $(PVBUILD)/build.ninja ] || ParaView/pv-run cmake -S ParaView -B $(PVBUILD) -G Ninja \
	    -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=$(PYTHON); \
	  ParaView/pv-run cmake --build $(PVBUILD) -j $(JOBS) && \
	  echo "paraview-plugin: $(PVBUILD)/lib/paraview-5.11/plugins/PreIntegrationPV/PreIntegrationPV.so"; \
	fi

demo: deps
	@$(MAKE) --no-print-directory build
	$(XVFB) $(PYTHON) Examples/Python/demo.py --output $(BUILD)/demo.png

bench: deps
	@$(MAKE) --no-print-directory build
	$(XVFB) $(PYTHON) Testing/Benchmarks/run.py $(BENCH_ARGS)

# The soak alone (3000 frames of random changes, ~6 min; also part of `make bench`).
soak: deps
	@$(MAKE) --no-print-directory build
	$(XVFB) $(PYTHON) Testing/Benchmarks/run.py --only soak $(BENCH_ARGS)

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
	@if [ -f $(PVBUILD)/build.ninja ]; then \
	  cmake --install $(PVBUILD) --prefix $(PREFIX) && \
	  echo "install: the ParaView plugin loads with PV_PLUGIN_PATH=$(PREFIX)/lib/paraview-5.11/plugins/PreIntegrationPV"; \
	fi

clean:
	rm -rf $(BUILD)
