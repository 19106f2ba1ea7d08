# SPDX-License-Identifier: GPL-3.0-or-later
# libsqwell - plain Makefile (GNU make).  `make help` lists the targets.

# The version lives in include/sqwell.h only; read it at parse time.
sqw_version_part = $(shell sed -n 's/^[[:blank:]]*.define SQW_VERSION_$(1)[[:blank:]]\{1,\}\([0-9]\{1,\}\).*/\1/p' include/sqwell.h)
VERSION_MAJOR := $(call sqw_version_part,MAJOR)
VERSION_MINOR := $(call sqw_version_part,MINOR)
VERSION_PATCH := $(call sqw_version_part,PATCH)
VERSION  := $(VERSION_MAJOR).$(VERSION_MINOR).$(VERSION_PATCH)
# The soname's version: the major version from 1.0 on; before 1.0 every
# minor version may change the ABI, so it is 0.MINOR (libsqwell.so.0.5),
# and a program linked against 0.1 is refused by 0.2's loader instead of
# misreading its structs.
SOMAJOR  := $(if $(filter 0,$(VERSION_MAJOR)),0.$(VERSION_MINOR),$(VERSION_MAJOR))
ifneq ($(words $(VERSION_MAJOR) $(VERSION_MINOR) $(VERSION_PATCH)),3)
$(error cannot read SQW_VERSION_MAJOR/MINOR/PATCH from include/sqwell.h)
endif
PREFIX   ?= /usr/local
DESTDIR  ?=
LIBDIR   ?= $(PREFIX)/lib
INCDIR   ?= $(PREFIX)/include
BINDIR   ?= $(PREFIX)/bin
PCDIR    ?= $(LIBDIR)/pkgconfig
MANDIR   ?= $(PREFIX)/share/man
DOCDIR   ?= $(PREFIX)/share/doc/libsqwell

CC       ?= cc
OPT      ?= -O2 -g
SAN      ?=
# -Werror is for us (make check, the sanitizer runs, CI: they pass
# WERROR=1), not for a packager whose newer compiler warns about more.
WERROR   ?=
WARN     := -Wall -Wextra $(if $(filter 1,$(WERROR)),-Werror)
CFLAGS   ?=
LDFLAGS  ?=
# Recursive (=) so that pkg-config is asked only when a rule runs, after
# `make deps` has had the chance to install it.
GSL_CFLAGS = $(shell pkg-config --cflags gsl 2>/dev/null)
GSL_LIBS   = $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas -lm)

ALL_CFLAGS = -std=c11 -D_XOPEN_SOURCE=700 $(WARN) $(OPT) $(SAN) -Iinclude $(GSL_CFLAGS) $(CFLAGS)
LDFLAGS += $(SAN)
LIB_CFLAGS = $(ALL_CFLAGS) -Ilib -fPIC -fvisibility=hidden -DSQW_BUILDING_LIBRARY

B        ?= build
LIB_SRC  := $(wildcard lib/*/*.c)
LIB_OBJ  := $(LIB_SRC:lib/%.c=$(B)/lib/%.o)
CLI_SRC  := $(wildcard cli/*.c)
TEST_SRC := $(wildcard tests/*/test_*.c) tests/theory/oracle_inner.c cli/fmt.c
HDR      := include/sqwell.h include/sqwell_md.h include/sqwell_cluster.h lib/internal.h \
            lib/md/md_internal.h lib/md/md_bc.h lib/md/md_runs.h

STATIC   := $(B)/libsqwell.a
SHARED   := $(B)/libsqwell.so.$(VERSION)
SONAME   := libsqwell.so.$(SOMAJOR)
CLI      := $(B)/sqwell
TESTBIN  := $(B)/tests/test_sqwell
REFGEN   := $(B)/tests/refgen
DSMC     := $(B)/tests/oracle/dsmc_usf

.PHONY: all lib cli deps run check tests install uninstall clean reference help bench \
        check-asan check-tsan check-valgrind fuzz fuzz-merge figures check-figures check-abi abi-baseline \
        print-version python-check bench-md bench-ckpt validate paper bench-fmt python install-python mpi check-mpi bench-peer mutate mutate-check atlas dsmc

all: lib cli

help:
	@echo "make          build $(STATIC), $(SHARED) and $(CLI)"
	@echo "make run      install missing packages, build, print the main job"
	@echo "make check    install missing packages, build, run every test"
	@echo "  one C suite: make tests && build/tests/test_sqwell SUITE (--list names them);"
	@echo "  one CLI script: sh tests/md/cli_md.sh build/sqwell (tests/run.sh lists them)"
	@echo "  SQW_TEST_JOBS=J suites side by side (tests/run.sh: 2), SQW_TEST_SCALE=0.1 shorter runs"
	@echo "make python-check  the Python package's tests alone (python/, docs/python.md)"
	@echo "make install  PREFIX=$(PREFIX) DESTDIR=...; make uninstall (docs/building.md)"
	@echo "WERROR=1      add -Werror (make check and the sanitizer runs do)"
	@echo "make figures  PNG figures into build/figures/ (gnuplot); make check-figures checks them"
	@echo "make bench    plain against fast path, one run, ratios (about a minute)"
	@echo "make bench-fmt the CLI's %g formatter against snprintf (seconds)"
	@echo "make bench-md MD engine speed, paper's system, N = 1372 ... 7e5 (LARGE=1: 1e6)"
	@echo "make bench-ckpt checkpoint write and read at N = 10^6 (seconds)"
	@echo "make bench-peer MD engine against Smallenburg's EDMD codes (about 10 min)"
	@echo "make validate long MD validation runs and theory beside simulation (minutes)"
	@echo "make paper    the paper's simulation section into build/paper/ (~11 min; QUICK=1: ~20 s; docs/paper.md)"
	@echo "make reference  regenerate tests/reference_integrals.txt (slow)"
	@echo "make mpi      build/sqwell-mpi, sweeps over MPI (installs Open MPI); make check-mpi tests it"
	@echo "make mutate   mutation testing of lib/ (scripts/mutate/; ~10 min; QUICK=1, ONLY=id,id)"
	@echo "make mutate-check  only that the mutants' snippets still occur once (seconds)"
	@echo "make atlas    MD ensembles against every theory variant (docs/atlas.md; ~30 min; SUBSET=full)"
	@echo "make dsmc     the DSMC oracle's long self-tests, then DSMC beside MD and Grad (docs/atlas.md; ~20 min)"

lib: $(STATIC) $(SHARED) $(B)/libsqwell.so $(B)/$(SONAME)
cli: $(CLI)

$(B)/lib/%.o: lib/%.c $(HDR)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(SHARED): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) $(LDFLAGS) -o $@ $^ $(GSL_LIBS) -lm -pthread

$(B)/$(SONAME): $(SHARED)
	ln -sf libsqwell.so.$(VERSION) $@
$(B)/libsqwell.so: $(B)/$(SONAME)
	ln -sf $(SONAME) $@

# The CLI links the static library, so build/sqwell runs from the tree.
$(CLI): $(CLI_SRC) $(wildcard cli/*.h) $(STATIC) include/sqwell.h
	$(CC) $(ALL_CFLAGS) -o $@ $(CLI_SRC) $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm -pthread

$(TESTBIN): $(TEST_SRC) tests/harness.h tests/theory/oracle.h cli/fmt.h $(STATIC) $(HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Ilib -Itests -Itests/theory -pthread -o $@ $(TEST_SRC) $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm

BENCH    := $(B)/bench/bench
$(BENCH): bench/bench.c $(STATIC) $(HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Ilib -o $@ $< $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm -pthread

# cli/fmt.c's sqw_fmt_g against snprintf("%.*g"), ns per call (issue 14).
BENCH_FMT := $(B)/bench/bench_fmt
$(BENCH_FMT): bench/bench_fmt.c cli/fmt.c cli/fmt.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Icli -o $@ bench/bench_fmt.c cli/fmt.c $(LDFLAGS) -lm
bench-fmt:
	@$(MAKE) --no-print-directory $(BENCH_FMT) >/dev/null
	@./$(BENCH_FMT)

# Checkpoint write and read at N = 10^6 (docs/md.md "Checkpoint and restart").
BENCH_CKPT := $(B)/bench/bench_ckpt
$(BENCH_CKPT): bench/bench_ckpt.c $(STATIC) $(HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm -pthread
CK ?= $(B)/bench/ck.bin
K ?= 63
bench-ckpt:
	@$(MAKE) --no-print-directory $(BENCH_CKPT) >/dev/null
	@./$(BENCH_CKPT) $(CK) $(K)

BENCH_MD := $(B)/bench/bench_md
$(BENCH_MD): bench/bench_md.c $(STATIC) $(HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm -pthread

# The MD engine's speed on the paper's system at N = 1372, 10976, 87808 and
# 702464 (LARGE=1: 1000188 too); a few minutes of CPU.
bench-md:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory $(BENCH_MD) >/dev/null
	@LARGE=$(LARGE) ./$(BENCH_MD)

# The engine against F. Smallenburg's EDMD codes (built in a scratch folder
# from PEER, default /work/shared/peers/smallenburg-edmd), interleaved,
# REPS=3 repetitions; about 10 min of CPU (SCALE=0.3 for a short run).
BENCH_PEER := $(B)/bench/bench_peer
$(BENCH_PEER): bench/bench_peer.c $(STATIC) $(HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm -pthread

bench-peer:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory $(BENCH_PEER) >/dev/null
	@sh bench/bench_peer.sh $(BENCH_PEER)

# Long MD validation: the statistical suite with 10x longer averages (its
# measured values printed), the ensemble suite 4x longer, the calibration
# of md's error bars (8 seeds at gammadot* = 0.1, tests/md/validate_md.sh),
# then theory beside simulation (build/md/theory_vs_md.csv).  About 45 min
# of CPU; results in docs/md.md.
# The paper's simulation section: runs, fits and figures into
# build/paper/ (docs/paper.md).  QUICK=1: the same pipeline at a tiny scale,
# every file checked ("N passed, M failed"), for CI.
PAPER_TOOLS := $(B)/paper-tools/paper_fit $(B)/paper-tools/paper_stress
$(B)/paper-tools/paper_%: paper/paper_%.c $(STATIC) $(HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm -pthread

paper:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS=gnuplot-nox
	@$(MAKE) --no-print-directory $(CLI) $(PAPER_TOOLS) >/dev/null
	@$(if $(filter 1,$(MPI)),$(MAKE) --no-print-directory mpi >/dev/null)
	@QUICK=$(QUICK) MPI=$(filter 1,$(MPI)) sh paper/run.sh $(CLI) $(B)/paper-tools

validate:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory tests >/dev/null
	@SQW_MD_SCALE=10 SQW_MD_VERBOSE=1 ./$(TESTBIN) md_stats
	@SQW_MD_SCALE=4 SQW_MD_VERBOSE=1 ./$(TESTBIN) md_calib
	@sh tests/md/validate_md.sh $(CLI)
	@sh scripts/md_theory.sh $(CLI)
	@./$(DSMC) check --long

bench:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory $(BENCH) >/dev/null
	@./$(BENCH)

$(REFGEN): tests/refgen/refgen.c
	@mkdir -p $(@D)
	$(CC) -std=c11 $(WARN) -O2 -o $@ $< -lm

# The kinetic equation without closure: a DSMC of uniform shear flow, its
# own code (no lib/), an independent oracle for the atlas (docs/atlas.md).
# Its short self-tests run in make check (tests/run.sh); `make dsmc` runs
# the long ones and writes data/dsmc_atlas.csv and the tables in docs/atlas.md.
$(DSMC): tests/oracle/dsmc_usf.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(LDFLAGS) -lm

dsmc:
	@$(MAKE) --no-print-directory $(DSMC) $(CLI) >/dev/null
	@nice ./$(DSMC) check --long
	@python3 scripts/dsmc_atlas.py --dsmc $(DSMC) --cli $(CLI) --out data/dsmc_atlas.csv --table docs/atlas.md

deps:
	@sh scripts/deps.sh $(EXTRA_DEPS)

# sqwell-mpi: the tool under MPI, for sweeps across machines (docs/sweep.md).
# Optional: nothing else needs MPI; `make mpi` installs Open MPI if missing.
MPI_CLI  := $(B)/sqwell-mpi
mpi:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS="openmpi-bin libopenmpi-dev"
	@$(MAKE) --no-print-directory $(MPI_CLI)
$(MPI_CLI): cli/mpi/main_mpi.c $(filter-out cli/main.c,$(CLI_SRC)) $(wildcard cli/*.h) $(STATIC)
	mpicc $(ALL_CFLAGS) -pthread -o $@ cli/mpi/main_mpi.c $(filter-out cli/main.c,$(CLI_SRC)) \
	  $(STATIC) $(LDFLAGS) $(GSL_LIBS) -lm
# the sweep tests again, with mpirun -n 2 and -n 3 (oversubscribed on 2 cores)
check-mpi: mpi $(CLI)
	@OMPI_MCA_rmaps_base_oversubscribe=1 sh tests/cli_sweep.sh $(CLI) $(MPI_CLI)

run:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory all >/dev/null
	@./$(CLI)

tests: $(TESTBIN) $(CLI) $(DSMC)

check:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS="groff-base python3 python time"
	@$(MAKE) --no-print-directory WERROR=1 tests lib python
	@python3 scripts/mutate/run.py --check
	@SQW_PYTHON_TESTS=1 sh tests/run.sh $(TESTBIN) $(CLI)

# The figures as their own check (CI runs it after make check): each a
# valid PNG, and each data file holds the rows and series its figure draws.
check-figures:
	@$(MAKE) --no-print-directory figures >/dev/null
	@sh tests/figures.sh $(B)/figures

# The Python package (python/, docs/python.md).  Its declarations are
# generated here, at build time, by the C preprocessor over the installed
# headers and checked against the compiler's struct layout
# (python/gen_decls.py); the package reads them, never a header.
# PYTHON: Debian's /usr/bin/python3 (python3-cffi, python3-numpy) if there.
PYTHON   ?= $(if $(wildcard /usr/bin/python3),/usr/bin/python3,python3)
PYDECLS  := $(B)/python/sqwell/_decls.py
PY_SRC   := $(wildcard python/sqwell/*.py)
# build/python/ is also the package staged for pip (`pip install build/python`).
PY_STAGE := $(patsubst python/%,$(B)/python/%,$(PY_SRC) python/pyproject.toml python/README.md \
              python/_sqwell_version.py)
python: $(PYDECLS) $(PY_STAGE)
$(PYDECLS): python/gen_decls.py include/sqwell.h include/sqwell_md.h include/sqwell_cluster.h
	@mkdir -p $(@D)
	$(PYTHON) python/gen_decls.py --cc "$(CC)" --include include --out $@
$(B)/python/%: python/%
	@mkdir -p $(@D)
	cp $< $@

# The pytest suite against build/'s libsqwell.so, declarations and CLI.
python-check:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS=python
	@$(MAKE) --no-print-directory B=build lib cli python >/dev/null
	@sh python/tests/run.sh $(PYTHON)

# The paper's kinetic-theory figures and two more, from the CLI's numbers;
# at other parameters: make figures E=0.95 LAMBDA=1.2 [PHI=0.01]
# (into build/figures/e0.95_lambda1.2_phi0.01/, docs/figures.md).
FIGURE_ARGS = $(if $(E),--e $(E)) $(if $(LAMBDA),--lambda $(LAMBDA)) $(if $(PHI),--phi $(PHI))
figures:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS=gnuplot-nox
	@$(MAKE) --no-print-directory cli >/dev/null
	@sh scripts/figures.sh $(CLI) $(FIGURE_ARGS)

# The atlas (docs/atlas.md): MD seed ensembles against every theory variant
# and Bagnold.  SUBSET=quick (default), dense (hard spheres, phi 0.05) or full; SEEDS, JOBS, SCALE (run
# length factor); TABLE=docs/atlas.md rewrites the published table; MD_FROM=data/atlas_quick.csv
# takes the MD from that stored run and computes only the theory (seconds).
SUBSET ?= quick
SEEDS  ?= 4
JOBS   ?= 2
SCALE  ?= 1
atlas:
	@$(MAKE) --no-print-directory cli >/dev/null
	$(PYTHON) scripts/atlas.py --cli $(CLI) --out $(B)/atlas --subset $(SUBSET) --seeds $(SEEDS) \
	  --jobs $(JOBS) --scale $(SCALE) $(if $(TABLE),--table $(TABLE)) $(if $(MARKER),--marker $(MARKER)) \
	  $(if $(MD_FROM),--md-from $(MD_FROM))

# ABI against the stored baseline abi/libsqwell.so.$(SOMAJOR).abi (libabigail):
# removed symbols and changed types fail, added functions do not.  After a
# deliberate change (a new major version, or 0.x), `make abi-baseline`.
ABI_BASE := abi/libsqwell.so.$(SOMAJOR).abi
check-abi:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS=abigail-tools
	@$(MAKE) --no-print-directory lib >/dev/null
	@if abidiff --no-added-syms --headers-dir1 include --headers-dir2 include \
	     $(ABI_BASE) $(SHARED) >$(B)/abidiff.txt; then echo "abi: no change against $(ABI_BASE)"; \
	 else cat $(B)/abidiff.txt; echo "abi: CHANGED against $(ABI_BASE)"; exit 1; fi
abi-baseline:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS=abigail-tools
	@$(MAKE) --no-print-directory lib >/dev/null
	abidw --no-corpus-path --headers-dir include --out-file $(ABI_BASE) $(SHARED)

# Sanitizer and valgrind runs of the whole suite, each in its own build dir.
ASAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
check-asan:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory WERROR=1 B=build/asan SAN="$(ASAN_FLAGS)" OPT="-O1 -g" tests >/dev/null
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  sh tests/run.sh build/asan/tests/test_sqwell build/asan/sqwell

check-tsan:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory WERROR=1 B=build/tsan SAN="-fsanitize=thread" OPT="-O1 -g" tests >/dev/null
	@TSAN_OPTIONS=halt_on_error=1 ./build/tsan/tests/test_sqwell threads
	@TSAN_OPTIONS=halt_on_error=1 ./build/tsan/tests/test_sqwell md_threads
	@TSAN_OPTIONS=halt_on_error=1 ./build/tsan/tests/test_sqwell md_ensemble

# SQW_MD_SCALE=0.2: md_stats' runs at a fifth of their length, the shortest
# at which its sheared hard-sphere run is not biased by the start beyond
# its error (at 0.1, T came out 3.6 % low against a lower-bound error).
check-valgrind:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS=valgrind
	@$(MAKE) --no-print-directory WERROR=1 tests >/dev/null
	@SQW_MD_SCALE=0.2 SQW_TEST_SCALE=0.05 SQW_RUNNER="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect" \
	  sh tests/run.sh $(TESTBIN) $(CLI)

# libFuzzer harnesses (clang): the CLI (parser and commands, on a pool of
# models) and the API with arbitrary doubles; each runs FUZZ_SECONDS on its
# corpus in fuzz/corpus/, which keeps what it finds (commit it, after
# `make fuzz-merge`).  The work per input is capped (fuzz/*.c, and a lower
# evaluation budget of sqw_evolve_run) so that each harness runs thousands of
# inputs a second; an input slower than FUZZ_TIMEOUT is a finding.
FUZZ_SECONDS ?= 60
FUZZ_TIMEOUT ?= 10
FUZZ_CC      ?= clang
FUZZ_FLAGS   := -std=c11 -D_XOPEN_SOURCE=700 -g -O1 -fsanitize=fuzzer,address,undefined \
                -fno-sanitize-recover=all -Iinclude -Ilib -DSQW_EVOLVE_MAX_EVALS=20000
$(B)/fuzz/fuzz_cli: fuzz/fuzz_cli.c $(LIB_SRC) $(CLI_SRC) $(HDR) $(wildcard cli/*.h)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -pthread -Icli -o $@ fuzz/fuzz_cli.c $(filter-out cli/main.c,$(CLI_SRC)) $(LIB_SRC) $(GSL_LIBS) -lm
$(B)/fuzz/fuzz_api: fuzz/fuzz_api.c $(LIB_SRC) $(HDR)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -o $@ fuzz/fuzz_api.c $(LIB_SRC) $(GSL_LIBS) -lm

fuzz:
	@$(MAKE) --no-print-directory deps EXTRA_DEPS="clang libclang-rt-14-dev"
	@$(MAKE) --no-print-directory $(B)/fuzz/fuzz_cli $(B)/fuzz/fuzz_api >/dev/null
	@for h in cli api; do \
	  echo "fuzz: $$h for $(FUZZ_SECONDS) s"; \
	  if ! ./$(B)/fuzz/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) -timeout=$(FUZZ_TIMEOUT) -rss_limit_mb=2048 \
	       -close_fd_mask=3 -print_final_stats=1 -artifact_prefix=$(B)/fuzz/ fuzz/corpus/$$h >$(B)/fuzz/$$h.log 2>&1; then \
	    tail -n 60 $(B)/fuzz/$$h.log; echo "fuzz: $$h FAILED"; exit 1; fi; \
	  grep -E "stat::(number_of_executed_units|average_exec_per_sec|slowest_unit_time_sec|peak_rss_mb)" \
	    $(B)/fuzz/$$h.log | sed "s/^/fuzz: $$h /"; \
	done; echo "fuzz: no crash, no slow input, no non-finite success"

# Minimises each corpus in place (what the last runs added, merged).
fuzz-merge:
	@$(MAKE) --no-print-directory $(B)/fuzz/fuzz_cli $(B)/fuzz/fuzz_api >/dev/null
	@for h in cli api; do \
	  rm -rf $(B)/fuzz/min_$$h && mkdir -p $(B)/fuzz/min_$$h && \
	  ./$(B)/fuzz/fuzz_$$h -merge=1 -timeout=$(FUZZ_TIMEOUT) -close_fd_mask=3 $(B)/fuzz/min_$$h fuzz/corpus/$$h \
	    >$(B)/fuzz/merge_$$h.log 2>&1 && rm -f fuzz/corpus/$$h/* && cp $(B)/fuzz/min_$$h/* fuzz/corpus/$$h/ && \
	  echo "fuzz-merge: $$h: $$(ls fuzz/corpus/$$h | wc -l) inputs" || { tail $(B)/fuzz/merge_$$h.log; exit 1; }; \
	done

# Mutation testing (scripts/mutate/mutants.txt): each mutant of lib/ applied
# alone in a scratch copy under $TMPDIR, built, and run against its suites
# under a time limit; prints the kill rate and the survivors and fails below
# 90 %.  QUICK=1: the mutants marked quick; ONLY=id,id: those alone.
mutate:
	@python3 scripts/mutate/run.py $(if $(ONLY),--only $(ONLY)) $(if $(filter 1,$(QUICK)),--quick)
# Only that every mutant's snippets still occur once in lib/ (no build; part
# of make check, so a rename that moves an anchor is caught at once).
mutate-check:
	@python3 scripts/mutate/run.py --check

reference: $(REFGEN)
	./$(REFGEN) > tests/reference_integrals.txt

# For tests/version.sh and packagers' scripts.
print-version:
	@echo VERSION=$(VERSION)
	@echo SOMAJOR=$(SOMAJOR)

# Installed with the library: the specification the header cites, the
# other documents, and the licence.
DOCS     := $(wildcard docs/*.md) LICENSE

# The man page gets its version from the header (the source has none).
MAN      := $(B)/sqwell.1
$(MAN): sqwell.1 include/sqwell.h
	@mkdir -p $(@D)
	sed -e '/^\.TH /s/"libsqwell[^"]*"/"libsqwell $(VERSION)"/' sqwell.1 > $@

# sqwell.pc is written at install time: it records this PREFIX, and the
# default LIBDIR and INCDIR relative to it (${prefix}/lib), so that
# `pkg-config --define-prefix` finds a tree that was moved.
PC_LIBDIR = $(if $(filter $(PREFIX)/lib,$(LIBDIR)),$${prefix}/lib,$(LIBDIR))
PC_INCDIR = $(if $(filter $(PREFIX)/include,$(INCDIR)),$${prefix}/include,$(INCDIR))
# The Python package goes to PYTHONDIR (Debian: PREFIX/lib/python3.X/dist-packages,
# on /usr/bin/python3's path for PREFIX=/usr/local) with its declarations and
# the path of the library installed here; skipped with a note when PYTHON
# has no cffi (make deps EXTRA_DEPS=python installs it).
PYTHONDIR ?= $(shell $(PYTHON) -c 'import sys, sysconfig; p = sysconfig.get_path("purelib", "posix_prefix", vars={"base": "$(PREFIX)"}); print(p.replace("site-packages", "dist-packages") if any(x.endswith("dist-packages") for x in sys.path) else p)' 2>/dev/null)
install-python:
	@if $(PYTHON) -c "import cffi" 2>/dev/null && [ -n "$(PYTHONDIR)" ]; then \
	  $(MAKE) --no-print-directory python >/dev/null && \
	  install -d $(DESTDIR)$(PYTHONDIR)/sqwell && \
	  install -m 644 $(PY_SRC) $(DESTDIR)$(PYTHONDIR)/sqwell/ && \
	  { cat $(PYDECLS); echo; echo "LIBRARY = '$(LIBDIR)/$(SONAME)'"; } > $(DESTDIR)$(PYTHONDIR)/sqwell/_decls.py && \
	  chmod 644 $(DESTDIR)$(PYTHONDIR)/sqwell/_decls.py && \
	  echo "install: the Python package sqwell in $(PYTHONDIR)"; \
	else echo "install: no Python package ($(PYTHON) has no cffi: make deps EXTRA_DEPS=python)"; fi

install: lib cli $(MAN)
	install -d $(DESTDIR)$(INCDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(BINDIR) $(DESTDIR)$(PCDIR) \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(DOCDIR)
	install -m 644 $(MAN) $(DESTDIR)$(MANDIR)/man1/sqwell.1
	install -m 644 $(DOCS) $(DESTDIR)$(DOCDIR)/
	install -m 644 include/sqwell.h $(DESTDIR)$(INCDIR)/sqwell.h
	install -m 644 include/sqwell_cluster.h $(DESTDIR)$(INCDIR)/sqwell_cluster.h
	install -m 644 include/sqwell_md.h $(DESTDIR)$(INCDIR)/sqwell_md.h
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/libsqwell.a
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/libsqwell.so.$(VERSION)
	ln -sf libsqwell.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libsqwell.so
	install -m 755 $(CLI) $(DESTDIR)$(BINDIR)/sqwell
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(PC_LIBDIR)|g' -e 's|@INCDIR@|$(PC_INCDIR)|g' \
	  -e 's|@VERSION@|$(VERSION)|g' pkgconfig/sqwell.pc.in \
	  > $(DESTDIR)$(PCDIR)/sqwell.pc
	chmod 644 $(DESTDIR)$(PCDIR)/sqwell.pc
	@$(MAKE) --no-print-directory install-python

uninstall:
	rm -f $(DESTDIR)$(INCDIR)/sqwell.h $(DESTDIR)$(INCDIR)/sqwell_cluster.h $(DESTDIR)$(INCDIR)/sqwell_md.h $(DESTDIR)$(LIBDIR)/libsqwell.a \
	  $(DESTDIR)$(LIBDIR)/libsqwell.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME) \
	  $(DESTDIR)$(LIBDIR)/libsqwell.so $(DESTDIR)$(BINDIR)/sqwell \
	  $(DESTDIR)$(PCDIR)/sqwell.pc $(DESTDIR)$(MANDIR)/man1/sqwell.1 \
	  $(addprefix $(DESTDIR)$(DOCDIR)/,$(notdir $(DOCS)))
	rmdir $(DESTDIR)$(DOCDIR) 2>/dev/null || true
	$(if $(PYTHONDIR),rm -rf $(DESTDIR)$(PYTHONDIR)/sqwell)

clean:
	rm -rf $(B)
