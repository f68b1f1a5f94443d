# The two commands of the README:
#   make run    install what is missing, build (Release), find the Table I gait and report it
#   make test   the same set-up, then the whole test suite
# A second call rebuilds only what changed. With CI=true (as .ci/run has it) warnings are errors.
BUILD   ?= build/release
ASAN    ?= build/asan
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
WERROR  := $(if $(filter true 1,$(CI)),ON,OFF)
GAITCONT = $(BUILD)/apps/gaitcont

.PHONY: run test setup build asan-configure asan fuzz bench clean docs-figures format

setup:
	@bash scripts/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_COMPILE_WARNING_AS_ERROR=$(WERROR)

build: setup $(BUILD)/CMakeCache.txt
	cmake -DCMAKE_COMPILE_WARNING_AS_ERROR=$(WERROR) $(BUILD) > /dev/null
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(GAITCONT) gait --params data/params/table1.yaml --json $(BUILD)/table1_gait.json

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --timeout 600

# The sanitizer tree (clang, ASan + UBSan), shared by `make asan` and `make fuzz`: the suite
# runs there, and the libFuzzer programs are built in the same tree from the same sanitized
# library (one sanitizer build in CI, not two). The Python module is left out: an ASan library
# cannot be loaded into a plain python3. The benchmarks are built in the Release tree only.
# Line tables only: what ASan reports need (file:line stacks), cheaper to compile and link
# than full debug information.
ASAN_FLAGS ?= -O2 -gline-tables-only -DNDEBUG
asan-configure: setup
	cmake -S . -B $(ASAN) -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(ASAN_FLAGS)" -DGAITCONT_SANITIZE=ON -DGAITCONT_FUZZ=ON \
	  -DGAITCONT_BUILD_BENCH=OFF -DGAITCONT_BUILD_PYTHON=OFF > /dev/null

# The suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset "asan" does the same).
asan: asan-configure
	cmake --build $(ASAN) -j $(JOBS)
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN) --output-on-failure -j $(JOBS) --timeout 1200

# The parameter parsers under libFuzzer (clang, ASan, UBSan), each for FUZZ_SECONDS, from the
# seed corpus in tests/fuzz/corpus (new inputs go to a scratch copy, not the repository).
# Built in the sanitizer tree of `make asan`: after `make asan` only the two programs remain
# to link (nothing at all when `make asan` already built them).
FUZZ_SECONDS ?= 30
fuzz: asan-configure
	cmake --build $(ASAN) -j $(JOBS) --target parameter_file_fuzz set_fuzz
	@for t in parameter_file set; do \
	  rm -rf $(ASAN)/corpus-$$t && cp -r tests/fuzz/corpus/$$t $(ASAN)/corpus-$$t && \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s" && \
	  $(ASAN)/tests/fuzz/$${t}_fuzz -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=4096 \
	    -print_final_stats=1 $(ASAN)/corpus-$$t || exit 1; \
	done

bench: build
	@for b in $(BUILD)/bench/*_bench; do echo "== $$b"; $$b --benchmark_min_time=0.5; done

# Formats every tracked C++ file with clang-format-14 (.clang-format); CTest's format_check
# (scripts/check-format.sh) fails on a file that is not.
format: setup
	git ls-files -z -- '*.h' '*.cc' '*.cpp' '*.hpp' | xargs -0 clang-format-14 --style=file -i

clean:
	rm -rf $(BUILD) $(ASAN) build/fuzz

# The README's pictures (docs/img/): the Table I gait's Fig. 8 and stick diagram, and the
# Fig. 10 panels of the parametric study.
docs-figures: build
	$(GAITCONT) figures fig8 --params data/params/table1.yaml --out $(BUILD)/docs-figures --width 800 --height 540
	$(GAITCONT) figures fig9 --params data/params/table1.yaml --out $(BUILD)/docs-figures --width 640 --height 420
	$(GAITCONT) figures fig10 --out $(BUILD)/docs-figures --width 480 --height 400
	$(GAITCONT) study stability --out $(BUILD)/docs-figures/stability --quiet
	$(GAITCONT) figures stability --study $(BUILD)/docs-figures/stability --out $(BUILD)/docs-figures --width 720 --height 520
	mkdir -p docs/img && cp $(BUILD)/docs-figures/fig8.png $(BUILD)/docs-figures/fig9.png \
	  $(BUILD)/docs-figures/fig10.png docs/img/
	cp $(BUILD)/docs-figures/stability_l_T_R_scan_stable_region.png docs/img/stability_l_T_R.png
	cp $(BUILD)/docs-figures/stability_psi_R_scan_max_multiplier.png docs/img/stability_psi_R.png
