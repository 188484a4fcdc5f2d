# salto: the two set-up commands of the README. Both install what is missing (Debian packages),
# configure and build; `demo` runs the default dive, `test` runs every test.
BUILD ?= build
JOBS ?= 2
SALTO := $(BUILD)/apps/salto

# the sanitizer build (CMakePresets.json, preset asan): clang with ASan + UBSan, which holds the
# libFuzzer targets too, so that the fuzzers and the sanitized suite share one build
SAN_BUILD := build-asan
FUZZ_SECONDS ?= 600
FUZZ_SMOKE_SECONDS ?= 20

.PHONY: deps build demo test bench perf clean fuzz-build fuzz fuzz-smoke test-sanitize

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# installs the salto command and the Python module under /usr/local, then runs the default dive
demo: build
	cmake --install $(BUILD) > /dev/null
	$(SALTO) simulate examples/default.yaml

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	$(MAKE) --no-print-directory fuzz-smoke

bench: build
	$(BUILD)/bench/salto_bench

# measures everything docs/performance.md shows and rewrites it with its figure (a few minutes)
perf: build
	/usr/bin/python3 scripts/performance.py --build $(BUILD)

clean:
	rm -rf $(BUILD)

fuzz-build: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS) --target dive_file_fuzzer command_line_fuzzer

# each fuzzer for FUZZ_SECONDS (default 10 minutes): make fuzz FUZZ_SECONDS=3600
fuzz: fuzz-build
	bash fuzz/run.sh $(SAN_BUILD) $(FUZZ_SECONDS)

# the short fixed budget `make test` runs
fuzz-smoke: fuzz-build
	bash fuzz/run.sh $(SAN_BUILD) $(FUZZ_SMOKE_SECONDS)

# the whole ctest suite built with ASan + UBSan, in the fuzzers' build
test-sanitize: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)
