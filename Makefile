# Quick start: `make run` and `make test`. Both install what is missing (tools/setup.sh),
# configure and build first.
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= resources/examples/pvtol.toml

.PHONY: all setup configure build run test bench clean

all: build

setup:
	@bash tools/setup.sh

$(BUILD)/build.ninja: | setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: setup $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped PVTOL example (headless until the workbench exists).
run: build
	$(BUILD)/app/mpctuner check $(EXAMPLE)
	$(BUILD)/app/mpctuner simulate $(EXAMPLE) --setting kappa=2,mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10 --scenario-seed 1 --T 3

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/mpct_bench

clean:
	rm -rf $(BUILD)
