# Quick start: `make run` and `make test`. Both install what is missing (tools/setup.sh),
# configure and build first.
BUILD ?= build
# The sanitizer build: clang with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage, for the whole test suite and the fuzz harnesses.
SAN_BUILD ?= build-san
# The ThreadSanitizer build: only what runs threads, and the tests that drive them.
TSAN_BUILD ?= build-tsan
TSAN_TARGETS = test_exec test_design test_StudyJobsTest test_ResultsViewsTest test_TrajectoriesTest
TSAN_TESTS = ^(ThreadExecutor|ClosedLoopTap)[.]|^test_[A-Za-z]+Test_threads$$
JOBS ?= $(shell nproc)
EXAMPLE ?= resources/examples/pvtol.toml
# make fuzz: seconds per harness (CI runs FUZZ_SMOKE_SECONDS of each as part of make test).
FUZZ_SECONDS ?= 600
FUZZ_SMOKE_SECONDS ?= 20
FUZZERS = expression problem document project names
SAN_ENV = ASAN_OPTIONS=detect_leaks=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tools/sanitizers/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

.PHONY: all setup configure build run test unit-test sanitize san-build tsan tsan-build fuzz fuzz-smoke bench screenshots format clean

all: build

setup:
	@bash tools/setup.sh

$(BUILD)/build.ninja: | setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: setup $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped PVTOL example: the workbench when there is a display, otherwise
# the paper-scale headless study with the defaults the workbench and the command line share
# (recorded into out/pvtol-DATE.mpcproj).
run: build
	@mkdir -p out
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD)/app/mpctuner-workbench --problem $(EXAMPLE); \
	else \
	  echo "no display: running the headless study (open out/pvtol.mpcproj in the workbench later)"; \
	  $(BUILD)/app/mpctuner check $(EXAMPLE) && \
	  $(BUILD)/app/mpctuner study $(EXAMPLE) --jobs $(JOBS) --project out/pvtol-$$(date +%Y%m%d-%H%M%S).mpcproj; \
	fi

# Everything CI checks: the tests, the same tests under the sanitizers, and each fuzz harness for
# a short while.
test: unit-test sanitize tsan fuzz-smoke

unit-test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

$(SAN_BUILD)/build.ninja: | setup
	CC=clang CXX=clang++ cmake -S . -B $(SAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DMPCT_SANITIZE=ON -DMPCT_BUILD_BENCH=OFF

san-build: setup $(SAN_BUILD)/build.ninja
	cmake --build $(SAN_BUILD) -j $(JOBS)

# The whole test suite with AddressSanitizer and UndefinedBehaviorSanitizer (any report fails).
sanitize: san-build
	$(SAN_ENV) ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS)

$(TSAN_BUILD)/build.ninja: | setup
	CC=clang CXX=clang++ cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DMPCT_TSAN=ON -DMPCT_BUILD_BENCH=OFF

tsan-build: setup $(TSAN_BUILD)/build.ninja
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target $(TSAN_TARGETS)

# The threaded parts under ThreadSanitizer; any report fails the test that made it.
tsan: tsan-build
	TSAN_OPTIONS="halt_on_error=1 exitcode=66 ignore_noninstrumented_modules=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tools/sanitizers/tsan.supp" \
	  ctest --test-dir $(TSAN_BUILD) --output-on-failure -j $(JOBS) -R '$(TSAN_TESTS)'

# Each libFuzzer harness for FUZZ_SECONDS on a copy of its seed corpus; inputs that crash land in
# $(SAN_BUILD)/fuzz/crashes (add them to tests/fuzz/regressions/<harness>).
# make fuzz draws a new seed each time (new ground); the smoke run in make test a fixed one, so
# that CI runs the same inputs on the same code.
fuzz: san-build
	@$(MAKE) --no-print-directory run-fuzzers SECONDS=$(FUZZ_SECONDS) SEED=0

fuzz-smoke: san-build
	@$(MAKE) --no-print-directory run-fuzzers SECONDS=$(FUZZ_SMOKE_SECONDS) SEED=1

run-fuzzers:
	@mkdir -p $(SAN_BUILD)/fuzz/crashes
	@for f in $(FUZZERS); do \
	  mkdir -p $(SAN_BUILD)/fuzz/corpus-$$f && cp -n tests/fuzz/corpus/$$f/* $(SAN_BUILD)/fuzz/corpus-$$f/ 2>/dev/null; \
	  dict=""; [ -f tests/fuzz/dict/$$f.dict ] && dict="-dict=tests/fuzz/dict/$$f.dict"; \
	  case $$f in problem) len=65536;; document) len=8192;; *) len=4096;; esac; \
	  echo "fuzzing $$f for $(SECONDS) s"; \
	  $(SAN_ENV) $(SAN_BUILD)/tests/fuzz/mpct_fuzz_$$f -max_total_time=$(SECONDS) -seed=$(SEED) -timeout=20 -rss_limit_mb=4096 \
	    -max_len=$$len $$dict \
	    -print_final_stats=1 -artifact_prefix=$(SAN_BUILD)/fuzz/crashes/$$f- $(SAN_BUILD)/fuzz/corpus-$$f \
	    > $(SAN_BUILD)/fuzz/$$f.log 2>&1 || { tail -40 $(SAN_BUILD)/fuzz/$$f.log; exit 1; }; \
	  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" $(SAN_BUILD)/fuzz/$$f.log | tail -1; \
	done

bench: build
	$(BUILD)/bench/mpct_bench
	for r in 1 2 3; do $(BUILD)/bench/mpct_solver_grid > $(BUILD)/solver-grid-$$r.md; done
	python3 bench/grid_table.py $(BUILD)/solver-grid-1.md $(BUILD)/solver-grid-2.md $(BUILD)/solver-grid-3.md
	@if [ -x $(BUILD)/bench/mpct_mpi_coordinator ]; then \
	  mpirun --allow-run-as-root --oversubscribe -n 3 $(BUILD)/bench/mpct_mpi_coordinator; fi

# docs/screenshots/*.png from a recorded study (PROJECT=...), rendered offscreen; COMPARE=A,B adds the
# study list comparing two of its studies.
PROJECT ?= out/pvtol.mpcproj
screenshots: build
	@mkdir -p docs/screenshots
	QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --tab 0 --size 1600x1000 --screenshot docs/screenshots/problem.png
	QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --tab 1 --size 1600x1000 --screenshot docs/screenshots/search-space.png
	QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --tab 2 --size 1600x1000 --screenshot docs/screenshots/study.png
	for t in 0 1 2 3 4 5; do QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --project $(PROJECT) --tab 3 --results-tab $$t --size 1600x1000 --screenshot docs/screenshots/results-$$t.png; done
	# On a real 1280x800 screen (Xvfb): what a laptop shows, window decorations' limits included.
	xvfb-run -a -s "-screen 0 1280x800x24" $(BUILD)/app/mpctuner-workbench --tab 2 --size 1280x800 --screenshot docs/screenshots/study-1280.png
	for t in 1 3 4; do xvfb-run -a -s "-screen 0 1280x800x24" $(BUILD)/app/mpctuner-workbench --project $(PROJECT) --tab 3 --results-tab $$t --size 1280x800 --screenshot docs/screenshots/results-$$t-1280.png; done
	@if [ -n "$(COMPARE)" ]; then \
	  QT_QPA_PLATFORM=offscreen $(BUILD)/app/mpctuner-workbench --project $(PROJECT) --tab 3 --results-tab 6 \
	    --compare $(COMPARE) --size 1600x1000 --screenshot docs/screenshots/studies.png; fi

# Rewrites the C++ sources as .clang-format says (the test `format` checks it).
format:
	git ls-files '*.cpp' '*.h' '*.c' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(TSAN_BUILD)
