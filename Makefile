# Outdoor Editor: `make run` sets up everything and runs the editor; `make test` passes the suite.
# Each target installs missing Debian packages first (scripts/install-deps.sh).
BUILD_DIR ?= build
ASAN_DIR  ?= build-asan
JOBS      ?= 2
# CI sets CI=true: warnings become errors there.
WERROR    := $(if $(filter true 1 yes,$(CI)),-DOE_WERROR=ON,-DOE_WERROR=OFF)
EDITOR    := $(BUILD_DIR)/apps/outdoor-editor/outdoor-editor

FUZZ_DIR  ?= build-fuzz
FUZZ_SECONDS ?= 30
FUZZERS   := fuzz_voxelfile fuzz_scenefile fuzz_scene_json fuzz_heightmap

.PHONY: all deps configure build run test test-unit test-asan bench fuzz format clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(WERROR) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The editor window on its built-in default scene (without a display it says so and points to
# the headless commands).
run: build
	@XDG_RUNTIME_DIR=$${XDG_RUNTIME_DIR:-/tmp} $(EDITOR)

test: test-unit test-asan

test-unit: build
	@scripts/install-tools.sh
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# The headless core and its tests again, under AddressSanitizer and UndefinedBehaviorSanitizer.
test-asan: deps
	@cmake -S . -B $(ASAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
	  -DOE_SANITIZE=ON -DOE_CORE_ONLY=ON $(WERROR) >/dev/null
	@cmake --build $(ASAN_DIR) -j $(JOBS)
	@ctest --test-dir $(ASAN_DIR) --output-on-failure -j $(JOBS)

bench:
	@scripts/install-deps.sh --bench
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(WERROR) >/dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)
	@$(BUILD_DIR)/bench/bench_meshing
	@$(BUILD_DIR)/bench/bench_edit
	@$(BUILD_DIR)/bench/bench_scenefile
	@XDG_RUNTIME_DIR=$${XDG_RUNTIME_DIR:-/tmp} $(BUILD_DIR)/bench/bench_render

# Each loader's libFuzzer target for FUZZ_SECONDS, from its seed corpus (fuzz/corpus/<target>);
# new inputs go to $(FUZZ_DIR)/corpus, crashes to $(FUZZ_DIR)/crash-*.
fuzz: deps
	@cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
	  -DCMAKE_CXX_COMPILER=clang++ -DOE_FUZZ=ON >/dev/null
	@cmake --build $(FUZZ_DIR) -j $(JOBS)
	@for f in $(FUZZERS); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$f; \
	  echo "fuzz: $$f for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_DIR)/fuzz/$$f -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=4096 -print_final_stats=0 \
	    -artifact_prefix=$(FUZZ_DIR)/crash-$$f- $(FUZZ_DIR)/corpus/$$f fuzz/corpus/$$f 2>$(FUZZ_DIR)/$$f.log \
	    || { tail -40 $(FUZZ_DIR)/$$f.log; exit 1; }; \
	  grep -E "^#[0-9]+.*DONE" $(FUZZ_DIR)/$$f.log | tail -1; \
	done

format:
	@find libs apps tests bench -name '*.h' -o -name '*.cpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD_DIR) $(ASAN_DIR) $(FUZZ_DIR)
