# Quick start: `make run` and `make test`. Both install what is missing (tools/setup.sh),
# configure and build first.
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= resources/examples/pvtol.toml

.PHONY: all setup configure build run test bench screenshots format clean

all: build

setup:
	@bash tools/setup.sh

$(BUILD)/build.ninja: | setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: setup $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped PVTOL example: the workbench when there is a display, otherwise
# the paper-scale headless study (fast solver, recorded into out/pvtol.mpcproj).
run: build
	@mkdir -p out
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD)/app/mpctuner-workbench --problem $(EXAMPLE); \
	else \
	  echo "no display: running the headless study (open out/pvtol.mpcproj in the workbench later)"; \
	  $(BUILD)/app/mpctuner check $(EXAMPLE) && \
	  $(BUILD)/app/mpctuner study $(EXAMPLE) --trials 100 --batches 30 --batch-size 10 --dev-acc 0.05 --alpha-search admissible \
	    --solver fast --jobs $(JOBS) --project out/pvtol-$$(date +%Y%m%d-%H%M%S).mpcproj; \
	fi

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/mpct_bench
	$(BUILD)/bench/mpct_solver_grid > $(BUILD)/solver-grid.md
	python3 bench/grid_table.py $(BUILD)/solver-grid.md

# docs/screenshots/*.png from a recorded study (PROJECT=...), rendered offscreen.
PROJECT ?= out/pvtol.mpcproj
screenshots: build
	@mkdir -p docs/screenshots
	QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --tab 0 --screenshot docs/screenshots/problem.png
	QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --tab 1 --screenshot docs/screenshots/search-space.png
	QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --tab 2 --screenshot docs/screenshots/study.png
	for t in 0 1 2 3; do QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --project $(PROJECT) --tab 3 --results-tab $$t --screenshot docs/screenshots/results-$$t.png; done

# Rewrites the C++ sources as .clang-format says (the test `format` checks it).
format:
	git ls-files '*.cpp' '*.h' '*.c' | xargs clang-format -i

clean:
	rm -rf $(BUILD)
