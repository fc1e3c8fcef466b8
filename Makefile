# Thin wrapper: every target installs what it needs (as root), configures and builds Release.
MAKEFLAGS += --no-print-directory
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps build test sanitize-build check-sanitize fuzz reproduce claims golden bench bench-peer clean

deps:
	@scripts/install_deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@# One OpenMP thread per test process: ctest runs $(JOBS) at once, and spinning OpenMP teams
	@# oversubscribing two cores made the suite 3x slower.
	cd $(BUILD) && OMP_NUM_THREADS=1 ctest --output-on-failure -j $(JOBS)

# AddressSanitizer + UndefinedBehaviorSanitizer (clang-14, -O1, Eigen's bounds checks on), in
# its own folder: the unit and conformance tests and the fuzz corpus replays
# (scripts/check_sanitize.sh says what stays out). The same build holds the libFuzzer targets.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_ENV = OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
sanitize-build: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMERL_SANITIZE=ON -DCMERL_FUZZ=ON \
	  -DBUILD_BENCHMARKS=OFF -DWITH_PYTHON=OFF $(CMAKE_FLAGS) > $(SANITIZE_BUILD).configure.log 2>&1 \
	  || (cat $(SANITIZE_BUILD).configure.log; exit 1)
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)

check-sanitize: sanitize-build
	scripts/check_sanitize.sh $(SANITIZE_BUILD) $(JOBS)

# Each libFuzzer target for FUZZ_SECONDS (default 600), from its committed corpus
# (tests/fuzz/corpus/<target>); new inputs that add coverage go to out/fuzz/<target>, crashes to
# out/fuzz/crashes. FUZZ_TARGETS to pick some.
FUZZ_SECONDS ?= 600
FUZZ_TARGETS ?= config_fuzz experiment_fuzz dataset_fuzz checkpoint_fuzz results_fuzz
fuzz: sanitize-build
	@mkdir -p out/fuzz/crashes
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p out/fuzz/$$t; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  $(SANITIZE_ENV) $(SANITIZE_BUILD)/cmerl_$$t out/fuzz/$$t tests/fuzz/corpus/$$t \
	    -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
	    -artifact_prefix=out/fuzz/crashes/$$t- -print_final_stats=1 > out/fuzz/$$t.log 2>&1; \
	  status=$$?; tail -n 14 out/fuzz/$$t.log; [ $$status -eq 0 ] || exit 1; \
	done

# PROFILE=full for the thesis's scale. Every core by default: one run per core, the OpenMP
# threads shared between them (one each on these 2-core machines); REPRODUCE_JOBS=1 for one run
# with all the threads.
PROFILE ?= quick
REPRODUCE_JOBS ?= $(JOBS)
# First the committed evidence (data/results: the report and the claims in under a minute, in
# out/reports/store), then the standalone figures, so that the report's index (written last)
# shows them, then the profile's runs: each seed that is also in the store, made by the same
# build, must give the same bytes, and the report flags every one that does not.
reproduce: build
	$(BUILD)/cmerl report --results data/results --profile $(PROFILE) --out out/reports/store
	$(BUILD)/cmerl regression --out out/reports
	$(BUILD)/cmerl group-norms --out out/reports
	$(BUILD)/cmerl sparsify-basis --out out/reports
	$(BUILD)/cmerl reproduce --profile $(PROFILE) --jobs $(REPRODUCE_JOBS) --results results --reports out/reports

# docs/claims.md from the claims registry and the evidence store (a test fails when it is stale).
claims: build
	$(BUILD)/cmerl claims --results data/results --format markdown > docs/claims.md.tmp
	@mv docs/claims.md.tmp docs/claims.md
	scripts/readme_headline.sh $(BUILD)/cmerl . > README.md.tmp
	@mv README.md.tmp README.md
	@echo "wrote docs/claims.md and README.md's headline table"

# Regenerates data/reference/golden/*.csv from the current code (single-threaded: the command
# re-executes itself so). Only after a deliberate change of returns; docs/reproduce.md says when.
golden: build
	$(BUILD)/cmerl golden --write

# The JSON and the page (out/bench/index.html): each time beside its floor from this run's
# GEMM peak and stream bandwidth. OpenBLAS's own core detection, as the tests use it.
# Built for this CPU (-march=native) in its own folder: the default build is portable
# (x86-64-v3), which is what installs and the goldens want.
BENCH_BUILD ?= build-native
bench: deps
	@cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DCMERL_ARCH=native -DBUILD_TESTING=OFF -DWITH_PYTHON=OFF $(CMAKE_FLAGS) > $(BENCH_BUILD).configure.log 2>&1 || (cat $(BENCH_BUILD).configure.log; exit 1)
	@cmake --build $(BENCH_BUILD) -j $(JOBS) --target cmerl_bench cmerl_bench_report
	@mkdir -p out/bench
	$(BENCH_BUILD)/cmerl_bench --benchmark_out=out/bench/bench.json --benchmark_out_format=json
	$(BENCH_BUILD)/cmerl_bench_report out/bench/bench.json out/bench

# cmerl against a NumPy/SciPy prototype of the same loop (bench/peer/), one thread each, one
# after the other: seconds per iteration and stage, ratios, and both runs' returns; and cmerl
# against its floor, the run's arithmetic at one core's peaks measured first (floor.py).
# PEER_ITERATIONS=35 reaches n = 7000 (the peer then takes hours).
PEER_ITERATIONS ?= 14
# Seeds 1..PEER_SEEDS on both sides: their random streams differ, so returns are compared as seed means.
PEER_SEEDS ?= 3
bench-peer: build
	@rm -rf out/bench-peer && mkdir -p out/bench-peer
	@OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 /usr/bin/python3 bench/peer/floor.py out/bench-peer/floor.json
	@for seed in $$(seq 1 $(PEER_SEEDS)); do \
	  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 $(BUILD)/cmerl run --config bench/peer/cart_pole_cme_schur.yaml --set iterations=$(PEER_ITERATIONS) --set seed=$$seed --out out/bench-peer/cmerl_seed$$seed || exit 1; \
	  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/peer/cme_schur_peer.py bench/peer/cart_pole_cme_schur.yaml --iterations $(PEER_ITERATIONS) --seed $$seed --out out/bench-peer/peer_seed$$seed.csv || exit 1; \
	done
	@/usr/bin/python3 bench/peer/compare.py out/bench-peer | tee out/bench-peer/comparison.txt

clean:
	rm -rf $(BUILD) $(BUILD).configure.log $(BENCH_BUILD) $(BENCH_BUILD).configure.log $(SANITIZE_BUILD) $(SANITIZE_BUILD).configure.log
