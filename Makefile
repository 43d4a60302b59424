# Thin wrapper over CMake: all build logic lives in CMakeLists.txt.
#   make demo       install what is missing, build, run the main job into out/
#   make test       install what is missing, build, run the whole test suite (ctest)
#   make test-asan  the same suite built with AddressSanitizer + UBSan (build-asan/)
#   make test-tsan  the thread tests built with ThreadSanitizer (build-tsan/, clang)
#   make fuzz       the libFuzzer harnesses of fuzz/ (build-fuzz/, clang), each run for
#                   FUZZ_SECONDS (default 300); FUZZ_MERGE=1 minimises into fuzz/corpus/
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
ifeq ($(CI),true)
CMAKE_FLAGS += -DSCANSIM_WERROR=ON
endif

.PHONY: all deps build demo test test-asan test-tsan fuzz bench install clean

all: build

deps:
	@bash scripts/setup-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD) out

test: build
	cd $(BUILD) && ctest --output-on-failure --no-tests=error -j $(JOBS)

test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSCANSIM_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	  ctest --output-on-failure --no-tests=error -j $(JOBS) -LE no-asan

# ThreadSanitizer: only the tests labelled tsan (threads in the library's use), clang because
# gcc's TSan runtime is not installed with it here.
test-tsan: deps
	CC=clang CXX=clang++ cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCANSIM_TSAN=ON \
	  -DSCANSIM_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build build-tsan -j $(JOBS) --target api_threads api_results render_csv_background render_canvas_prepare \
	  render_preload render_module_retry
	cd build-tsan && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tests/tsan.supp" \
	  ctest --output-on-failure --no-tests=error -L tsan

fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCANSIM_FUZZ=ON \
	  -DSCANSIM_BUILD_TESTS=OFF -DSCANSIM_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build build-fuzz -j $(JOBS) --target fuzz_scene fuzz_bg fuzz_cli_args
	bash scripts/fuzz.sh build-fuzz

bench: build
	@bash scripts/bench.sh $(BUILD)

install: build
	cmake --install $(BUILD) --prefix $(or $(PREFIX),/usr/local)

clean:
	rm -rf $(BUILD) build-asan build-tsan build-fuzz out
