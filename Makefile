# salto: the two commands a user types are `make run` and `make test`.
BUILD_DIR ?= build
JOBS ?= 2
CASE ?= cases/quickstart.toml
# ON in CI: every compiler warning is an error.
SALTO_WERROR ?= OFF
# ON: build for this CPU only (-march=native); OFF: portable x86-64-v3 (AVX2).
SALTO_NATIVE ?= OFF
APT_PACKAGES = cmake g++ make pkg-config petsc-dev libeigen3-dev libhdf5-openmpi-dev \
  libfftw3-dev libfftw3-mpi-dev libopenmpi-dev openmpi-bin libgtest-dev libbenchmark-dev \
  libtoml11-dev libcli11-dev nlohmann-json3-dev librandom123-dev clang-format codespell \
  python3-numpy python3-matplotlib python3-h5py

.PHONY: setup build run test bench clean format format-check lint spell tidy keys-page \
  developed-590 sanitize fuzz thesis

setup:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "setup: installing$$missing"; \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi

build: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DSALTO_WERROR=$(SALTO_WERROR) \
	  -DSALTO_NATIVE=$(SALTO_NATIVE) > /dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(BUILD_DIR)/salto run $(CASE)

test: build
	cd $(BUILD_DIR) && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
	  ctest --output-on-failure -j $(JOBS)

# A developed smooth Re_tau = 590 state (cases/channel590.toml) for later runs
# to start from turbulence on any grid of the box (--set 'flow.init.type="state"'
# --set 'flow.init.file="build/developed/channel590.h5"'): a build artefact,
# never committed. The one recipe, studies/develop_state.sh: 60 x 56 x 50 cells
# for DEVELOP_TIME = 30 h/u_tau, about 6 minutes on 2 ranks of a 2-core laptop.
DEVELOP_TIME ?= 30.0
developed-590: build
	RANKS=$(JOBS) DEVELOP_TIME=$(DEVELOP_TIME) bash studies/develop_state.sh cases/channel590.toml build/developed/channel590.h5

# The thesis's studies at Re_tau = 590 in one command (studies/thesis.sh): develops
# the rough-walled LES on a coarse grid and carries it onto the thesis grid
# unless THESIS_STATE holds a developed state, runs every grain group of
# cases/thesis.toml in the one LES, writes the figures and tables into
# output/thesis (thesis_report.md). About 13 minutes on 2 ranks of a 2-core AMD EPYC VM.
thesis: build
	RANKS=$(JOBS) studies/thesis.sh

# The test suite built with AddressSanitizer + UBSan (build-sanitize/): any
# memory error or undefined behaviour fails the test it occurs in. Leak checks
# are off: Open MPI and PETSc keep allocations to exit by design; a huge
# allocation returns NULL as it does outside ASan (see fuzz below).
# SANITIZE_LABELS: a ctest label regex (CI: the modules' labels, "core|flow|..."); empty: all.
# SANITIZE_TARGETS: what to build (CI: the module tests and the corpus replays).
SANITIZE_LABELS ?=
SANITIZE_TARGETS ?= all
sanitize: setup
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSALTO_SANITIZE=ON > /dev/null
	@cmake --build build-sanitize -j $(JOBS) --target $(SANITIZE_TARGETS)
	cd build-sanitize && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
	  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) $(if $(SANITIZE_LABELS),-L "$(SANITIZE_LABELS)")

# libFuzzer on the case reader and the HDF5 readers (build-fuzz/, clang with
# ASan + UBSan), FUZZ_SECONDS each, starting from the seed corpora in
# tests/fuzz/corpus (copied: the repository's corpus is not grown). A crash
# leaves its input as build-fuzz/crash-*; add it to the corpus once fixed.
# allocator_may_return_null: a corrupt HDF5 file can make libhdf5 ask for
# terabytes; outside ASan malloc returns NULL and HDF5 reports an error (our
# InputError), so the fuzzer must see the same, not an ASan abort.
FUZZ_SECONDS ?= 60
# FUZZ_SEED: libFuzzer's seed (0: a new one each run; CI fixes it, so a CI run repeats).
FUZZ_SEED ?= 0
fuzz: setup
	@command -v clang++ > /dev/null || { SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get install -y -qq --no-install-recommends clang; }
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSALTO_FUZZ=ON > /dev/null
	@cmake --build build-fuzz -j $(JOBS) --target fuzz_case_file fuzz_hdf5_inputs
	@for t in case_file hdf5_inputs; do \
	  rm -rf build-fuzz/corpus_$$t && cp -r tests/fuzz/corpus/$$t build-fuzz/corpus_$$t; \
	  [ $$t = case_file ] && cp cases/*.toml cases/hard/*.toml build-fuzz/corpus_$$t/; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  (cd build-fuzz && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
	    ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
	    ./tests/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -seed=$(FUZZ_SEED) \
	    -timeout=10 -rss_limit_mb=4096 corpus_$$t) || exit 1; \
	done

bench: build
	bash bench/run_flow_bench.sh

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

format-check: setup
	clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')

# The habits CI holds the tree to besides formatting (docs/developer-guide.md):
# no function in src/ over 60 lines, includes that keep the modules' layering,
# spelling, a manual whose links resolve and that states what is, and commit
# subjects of at most 72 characters.
lint: spell
	/usr/bin/python3 tools/function_lengths.py --max 60 $$(git ls-files 'src/*.cpp' 'src/*.hpp')
	/usr/bin/python3 tools/check_layers.py
	/usr/bin/python3 tools/check_docs.py
	bash tools/check_commit_subjects.sh

# codespell over what people read; .codespell-ignore holds the words that are
# right (variable names, the thesis's Spanish quotations).
spell: setup
	codespell --ignore-words=.codespell-ignore --skip='*.png,*.h5,*.csv,*.json,corpus' \
	  README.md CONTRIBUTING.md CHANGELOG.md docs src tests tools bench studies cases Makefile CMakeLists.txt

# clang-tidy with .clang-tidy over src/ (compile_commands.json of build/); in CI,
# about 3 minutes on 2 cores. A function over 60 lines is an error; the other
# checks and the compiler's own warnings (GCC's ivdep pragmas are unknown to
# clang) only warn.
tidy: build
	@command -v clang-tidy > /dev/null || { SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update -qq && $$SUDO apt-get install -y -qq --no-install-recommends clang-tidy; }
	git ls-files 'src/*.cpp' | xargs -P $(JOBS) -n 6 clang-tidy -p $(BUILD_DIR) --quiet \
	  --extra-arg=-Wno-error --extra-arg=-Wno-unknown-pragmas

# docs/case-keys.md's table again from the schema (test_docs fails when they differ).
keys-page: build
	sed -i '/^<!-- generated: /q' docs/case-keys.md
	$(BUILD_DIR)/salto keys >> docs/case-keys.md

clean:
	rm -rf $(BUILD_DIR)
