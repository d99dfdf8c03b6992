# capsule: one plain Makefile. Flags per back end come from pkg-config.
# Targets: all run test bench asan fuzz fuzz-run valgrind install uninstall clean deps
CC      ?= cc
BUILD   ?= build
PREFIX  ?= /usr/local
DESTDIR ?=
MANDIR  ?= $(PREFIX)/share/man
BASHCOMPDIR ?= $(PREFIX)/share/bash-completion/completions
OPT     ?= -O3 -g
WERROR  ?= -Werror
CFLAGS  ?= $(OPT)
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra -Wpedantic $(WERROR)
SAN     ?=
CFLAGS  += $(SAN)
LDFLAGS += $(SAN)

# OSMesa's headers are needed to build, its library only when a 3D figure is drawn: render/
# gl3d_load.c opens it with dlopen, so no command links libOSMesa (and its libLLVM) at start-up.
PKGS_RENDER := cairo osmesa
PKGS_APP    := ncursesw inih
RENDER_CFLAGS = $(shell pkg-config --cflags $(PKGS_RENDER) 2>/dev/null)
RENDER_LIBS   = $(shell pkg-config --libs cairo 2>/dev/null) -ldl
APP_CFLAGS    = $(shell pkg-config --cflags $(PKGS_APP) 2>/dev/null)
APP_LIBS      = $(shell pkg-config --libs $(PKGS_APP) 2>/dev/null)
CMOCKA_CFLAGS = $(shell pkg-config --cflags cmocka 2>/dev/null)
CMOCKA_LIBS   = $(shell pkg-config --libs cmocka 2>/dev/null)

# Before anything is parsed further: the dependency check (scripts/deps.sh installs what is
# missing with apt-get as root, else prints the command). The 3D figures need OSMesa: without
# it, stop here with the package to install.
ifeq ($(filter clean deps uninstall,$(MAKECMDGOALS)),)
ifneq ($(shell scripts/deps.sh 1>&2 && echo yes),yes)
$(error build dependencies are missing (see the deps: line above; as root, make deps installs them))
endif
ifneq ($(shell pkg-config --exists osmesa 2>/dev/null && echo yes),yes)
$(error OSMesa (pkg-config osmesa) not found: install libosmesa6-dev (sudo apt-get install libosmesa6-dev, or make deps))
endif
endif

# Each folder sees only the headers it may use (STYLE.md: app -> render -> core), so a wrong
# include fails the build instead of the layering.
CORE_INC   := -Icore
RENDER_INC := -Irender -Icore
APP_INC    := -Iapp -Irender -Icore

CORE_SRC   := $(wildcard core/*.c)
RENDER_SRC := $(wildcard render/*.c)
# app/mpi*.c belong to build/capsule-mpi alone (make mpi): the plain binary does not link MPI
APP_SRC    := $(filter-out app/mpi%.c,$(wildcard app/*.c))
MPI_SRC    := $(wildcard app/mpi*.c)
TEST_SRC   := $(wildcard tests/test_*.c)
CORE_OBJ   := $(CORE_SRC:%.c=$(BUILD)/%.o)
RENDER_OBJ := $(RENDER_SRC:%.c=$(BUILD)/%.o)
APP_OBJ    := $(APP_SRC:%.c=$(BUILD)/%.o)
APP_LIB_OBJ := $(filter-out $(BUILD)/app/main.o,$(APP_OBJ))
TEST_BIN   := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
MPI_OBJ    := $(MPI_SRC:%.c=$(BUILD)/mpi/%.o)
MPICC      ?= mpicc
LIBS_ALL    = $(APP_LIBS) $(RENDER_LIBS) -lpthread -lm
# The sanitizer build only: LeakSanitizer's default suppressions (tests/lsan_hook.c) linked
# into every binary, for runs that do not see LSAN_OPTIONS (the e2e test's env -i).
SAN_OBJ    := $(if $(SAN),$(BUILD)/tests/lsan_hook.o)

.PHONY: all run test unit golden e2e bench asan fuzz fuzz-run valgrind install uninstall clean deps mpi FORCE
all: $(BUILD)/.deps $(BUILD)/capsule $(BUILD)/capsule.1

$(BUILD)/.deps: scripts/deps.sh
	@mkdir -p $(BUILD)
	@scripts/deps.sh
	@touch $@
deps:
	@scripts/deps.sh

$(BUILD)/core/%.o: core/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(CORE_INC) -MMD -MP -c $< -o $@
$(BUILD)/render/%.o: render/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(RENDER_INC) $(RENDER_CFLAGS) -MMD -MP -c $< -o $@
$(BUILD)/app/%.o: app/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(APP_INC) $(APP_CFLAGS) $(RENDER_CFLAGS) -MMD -MP -c $< -o $@
$(BUILD)/app/preset.o $(BUILD)/app/manpage.o: CFLAGS += -DPRESET_DIR='"$(PREFIX)/share/capsule/presets"'

# The version (scripts/version.sh: git describe, else VERSION) goes into build/version.h, which
# is rewritten only when it changes, so that a new version rebuilds app/version.o alone.
$(BUILD)/version.h: FORCE
	@mkdir -p $(BUILD)
	@scripts/version.sh >$@.tmp && if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
$(BUILD)/app/version.o: $(BUILD)/version.h
$(BUILD)/app/version.o: CFLAGS += -I$(BUILD)
FORCE:
$(BUILD)/tests/%.o: tests/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(APP_INC) $(CMOCKA_CFLAGS) $(APP_CFLAGS) $(RENDER_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/libcore.a: $(CORE_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(BUILD)/librender.a: $(RENDER_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(BUILD)/libapp.a: $(APP_LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/capsule: $(BUILD)/app/main.o $(SAN_OBJ) $(BUILD)/libapp.a $(BUILD)/librender.a $(BUILD)/libcore.a
	$(CC) $(LDFLAGS) -o $@ $^ $(LIBS_ALL)

# build/capsule-mpi: capsule sweep|map over MPI ranks (Debian's OpenMPI: libopenmpi-dev and
# openmpi-bin, which scripts/deps.sh installs); the same libraries, its own main and engines.
$(BUILD)/mpi/app/%.o: app/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(MPICC) $(CFLAGS) $(APP_INC) $(APP_CFLAGS) $(RENDER_CFLAGS) -MMD -MP -c $< -o $@
$(BUILD)/capsule-mpi: $(MPI_OBJ) $(SAN_OBJ) $(BUILD)/libapp.a $(BUILD)/librender.a $(BUILD)/libcore.a
	$(MPICC) $(LDFLAGS) -o $@ $^ $(LIBS_ALL)
mpi: $(BUILD)/capsule-mpi

# capsule(1), from the same tables as --help (capsule manpage)
$(BUILD)/capsule.1: $(BUILD)/capsule
	$(BUILD)/capsule manpage >$@.tmp && mv $@.tmp $@

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(SAN_OBJ) $(BUILD)/libapp.a $(BUILD)/librender.a $(BUILD)/libcore.a
	$(CC) $(LDFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(LIBS_ALL)

run: all
	$(BUILD)/capsule tui --preset table1-ps1

# unit tests (cmocka), golden CLI tests, the terminal end-to-end test
test: all $(BUILD)/capsule-mpi $(TEST_BIN)
	@scripts/run-tests.sh $(BUILD)

bench: all $(BUILD)/capsule-mpi
	@scripts/bench.sh $(BUILD)

# fontconfig (through cairo's text) keeps process-wide caches that LeakSanitizer reports
asan:
	LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp $(MAKE) BUILD=build-asan OPT="-O1 -g -fno-omit-frame-pointer" \
	  SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined" test

# Fuzzing (libFuzzer from Debian's clang and libclang-rt): the preset reader with the round trip,
# --set with the derived-value checks, the option parser. The libraries are built again with
# clang in build-fuzz; fuzz-run runs each harness FUZZ_TIME seconds from the committed seeds
# in fuzz/corpus (new inputs go to build-fuzz/corpus, the committed ones stay as they are).
FUZZ_CC    ?= clang
FUZZ_TIME  ?= 60
FUZZ_NAMES := preset set opt
FUZZ_BIN   := $(FUZZ_NAMES:%=build-fuzz/fuzz_%)
fuzz:
	@scripts/deps.sh clang libclang-rt-dev
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) OPT="-O1 -g -fno-omit-frame-pointer" \
	  SAN="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
	  build-fuzz/libapp.a build-fuzz/librender.a build-fuzz/libcore.a
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) $(FUZZ_BIN)
build-fuzz/fuzz_%: fuzz/fuzz_%.c build-fuzz/libapp.a build-fuzz/librender.a build-fuzz/libcore.a
	$(FUZZ_CC) -O1 -g -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra $(WERROR) \
	  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined $(APP_INC) \
	  $(APP_CFLAGS) $(RENDER_CFLAGS) $< build-fuzz/libapp.a build-fuzz/librender.a \
	  build-fuzz/libcore.a $(LIBS_ALL) -o $@
fuzz-run: fuzz
	@for n in $(FUZZ_NAMES); do \
	  mkdir -p build-fuzz/corpus/$$n && \
	  echo "fuzz $$n: $(FUZZ_TIME) s" && \
	  CAPSULE_PRESET_DIR=$(CURDIR)/presets build-fuzz/fuzz_$$n -max_total_time=$(FUZZ_TIME) \
	    -close_fd_mask=3 -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	    build-fuzz/corpus/$$n fuzz/corpus/$$n 2>build-fuzz/fuzz_$$n.log || \
	    { tail -60 build-fuzz/fuzz_$$n.log; echo "fuzz $$n: FAILED"; exit 1; }; \
	  grep -E "^stat::number_of_executed_units|^Done" build-fuzz/fuzz_$$n.log; \
	done; echo "fuzz: $(FUZZ_NAMES) ran $(FUZZ_TIME) s each, no failure"

# valgrind over a few commands (memcheck: errors and definite leaks fail); see scripts/valgrind.sh
valgrind: all
	@scripts/deps.sh valgrind
	@scripts/valgrind.sh $(BUILD)

# The binary finds its presets from its own path (PREFIX/bin/../share/capsule/presets), so a
# PREFIX given only here, or a DESTDIR staging, needs no rebuild.
install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/capsule/presets \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(BASHCOMPDIR)
	install -m 755 $(BUILD)/capsule $(DESTDIR)$(PREFIX)/bin/capsule
	install -m 644 presets/*.ini $(DESTDIR)$(PREFIX)/share/capsule/presets/
	install -m 644 $(BUILD)/capsule.1 $(DESTDIR)$(MANDIR)/man1/capsule.1
	install -m 644 app/capsule.bash $(DESTDIR)$(BASHCOMPDIR)/capsule

# What install put there, and its own directories once they are empty.
uninstall:
	rm -f $(DESTDIR)$(PREFIX)/bin/capsule $(DESTDIR)$(MANDIR)/man1/capsule.1 \
	  $(DESTDIR)$(BASHCOMPDIR)/capsule \
	  $(addprefix $(DESTDIR)$(PREFIX)/share/capsule/presets/,$(notdir $(wildcard presets/*.ini)))
	rmdir $(DESTDIR)$(PREFIX)/share/capsule/presets $(DESTDIR)$(PREFIX)/share/capsule 2>/dev/null || true

clean:
	rm -rf build build-asan build-fuzz

# a change of flags in this file rebuilds everything (objects do not go stale at -O2 under -O3)
$(CORE_OBJ) $(RENDER_OBJ) $(APP_OBJ): Makefile

-include $(wildcard $(BUILD)/*/*.d) $(wildcard $(BUILD)/mpi/*/*.d)
