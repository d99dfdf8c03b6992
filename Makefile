# capsule: one plain Makefile. Flags per back end come from pkg-config.
# Targets: all lib run test bench asan fuzz fuzz-run valgrind install uninstall clean deps
CC      ?= cc
BUILD   ?= build
PREFIX  ?= /usr/local
DESTDIR ?=
MANDIR  ?= $(PREFIX)/share/man
BASHCOMPDIR ?= $(PREFIX)/share/bash-completion/completions
DOCDIR  ?= $(PREFIX)/share/doc/capsule
OPT     ?= -O3 -g
WERROR  ?= -Werror
CFLAGS  ?= $(OPT)
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra -Wpedantic $(WERROR)
SAN     ?=
CFLAGS  += $(SAN)
LDFLAGS += $(SAN)

# OSMesa's headers are needed to build, its library only when a 3D figure is drawn: render/
# gl3d_load.c opens it with dlopen, so no command links libOSMesa (and its libLLVM) at start-up.
PKGS_RENDER := cairo osmesa libpng
PKGS_APP    := ncursesw inih
RENDER_CFLAGS = $(shell pkg-config --cflags $(PKGS_RENDER) 2>/dev/null)
RENDER_LIBS   = $(shell pkg-config --libs cairo libpng 2>/dev/null) -ldl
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

# The layers, lowest first (STYLE.md: app -> render -> core, and app/ by family): each sees only
# the headers of its own folder and the layers below it, so a wrong include fails the build, and
# scripts/layers.sh links each layer's archive with only the layers below it, so a call upward
# fails `make` at link level too. app/cmd holds the commands, main and the command table;
# app/mpi is build/capsule-mpi's alone (make mpi).
LAYERS      := core render preset cli lib fig report tui cmd
DIR_core    := core
DIR_render  := render
DIR_preset  := app/preset
DIR_cli     := app/cli
DIR_lib     := lib
DIR_fig     := app/fig
DIR_report  := app/report
DIR_tui     := app/tui
DIR_cmd     := app/cmd
BELOW_core   :=
BELOW_render := core
BELOW_preset := render core
BELOW_cli    := preset render core
BELOW_lib    := cli preset render core
BELOW_fig    := cli preset render core
BELOW_report := fig cli preset render core
BELOW_tui    := fig cli preset render core
BELOW_cmd    := tui report fig cli preset render core
INC_OF       = $(foreach l,$(1) $(BELOW_$(1)),-I$(DIR_$(l)))
XCFLAGS_core   :=
XCFLAGS_render  = $(RENDER_CFLAGS)
XCFLAGS_preset  = $(APP_CFLAGS)
ALL_INC    := $(call INC_OF,cmd)
MPI_INC    := -Iapp/mpi $(ALL_INC)

SRC_OF      = $(wildcard $(DIR_$(1))/*.c)
LIB_OF      = $(BUILD)/lib$(1).a
CORE_SRC   := $(call SRC_OF,core)
CORE_OBJ   := $(CORE_SRC:%.c=$(BUILD)/%.o)
LAYER_OBJ   = $(filter-out $(BUILD)/app/cmd/main.o,$(patsubst %.c,$(BUILD)/%.o,$(call SRC_OF,$(1))))
ALL_OBJ    := $(foreach l,$(LAYERS),$(patsubst %.c,$(BUILD)/%.o,$(call SRC_OF,$(l))))
MPI_SRC    := $(wildcard app/mpi/*.c)
TEST_SRC   := $(wildcard tests/test_*.c)
TEST_BIN   := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
MPI_OBJ    := $(MPI_SRC:%.c=$(BUILD)/mpi/%.o)
MPICC      ?= mpicc
# the archives, highest layer first, as the linker reads them
LIBS_INT    = $(foreach l,cmd tui report fig cli preset render core,$(call LIB_OF,$(l)))
LIBS_ALL    = $(APP_LIBS) $(RENDER_LIBS) -lpthread -lm
# The sanitizer build only: LeakSanitizer's default suppressions (tests/lsan_hook.c) linked
# into every binary, for runs that do not see LSAN_OPTIONS (the e2e test's env -i).
SAN_OBJ    := $(if $(SAN),$(BUILD)/tests/lsan_hook.o)

.PHONY: all lib run test unit golden e2e bench asan fuzz fuzz-run valgrind install uninstall clean deps mpi layers FORCE
all: $(BUILD)/.deps $(BUILD)/capsule $(BUILD)/capsule.1 $(BUILD)/layers.ok

$(BUILD)/.deps: scripts/deps.sh
	@mkdir -p $(BUILD)
	@scripts/deps.sh
	@touch $@
deps:
	@scripts/deps.sh

# one compile rule and one archive per layer; the library's layers (PIC_LAYERS) also compiled
# position-independent with hidden symbols into $(BUILD)/pic, without the sanitizers (a program
# or Python loading libcapsule.so has no sanitizer runtime)
LAYER_FLAGS = $(call INC_OF,$(1)) $(if $(filter core,$(1)),,$(if $(filter render,$(1)),$(RENDER_CFLAGS),$(APP_CFLAGS) $(RENDER_CFLAGS)))
PIC_CFLAGS  = $(filter-out -fsanitize%,$(CFLAGS)) -fPIC -fvisibility=hidden
define LAYER_RULES
$(BUILD)/$(DIR_$(1))/%.o: $(DIR_$(1))/%.c | $(BUILD)/.deps
	@mkdir -p $$(dir $$@)
	$$(CC) $$(CFLAGS) $$(call LAYER_FLAGS,$(1)) -MMD -MP -c $$< -o $$@
$(BUILD)/pic/$(DIR_$(1))/%.o: $(DIR_$(1))/%.c | $(BUILD)/.deps
	@mkdir -p $$(dir $$@)
	$$(CC) $$(PIC_CFLAGS) $$(call LAYER_FLAGS,$(1)) -MMD -MP -c $$< -o $$@
$(call LIB_OF,$(1)): $(call LAYER_OBJ,$(1)) $(DIR_$(1))
	@rm -f $$@
	ar rcs $$@ $$(filter %.o,$$^)
$(BUILD)/pic/lib$(1).a: $(patsubst %.c,$(BUILD)/pic/%.o,$(call SRC_OF,$(1)))
	@rm -f $$@
	ar rcs $$@ $$^
endef
$(foreach l,$(LAYERS),$(eval $(call LAYER_RULES,$(l))))
$(BUILD)/app/preset/preset.o $(BUILD)/pic/app/preset/preset.o $(BUILD)/app/cmd/manpage.o: CFLAGS += -DPRESET_DIR='"$(PREFIX)/share/capsule/presets"'

# libcapsule (include/capsule/capsule.h, lib/): the layers below it linked into one object whose
# only global symbols are the public API (ld -r pulls what lib/ uses from the PIC archives,
# objcopy makes the hidden symbols local), then the shared library with its SONAME (the major
# version) and the static archive, both of that object, and capsule.pc for pkg-config.
LIB_VERSION := $(shell tr -d ' \n' <VERSION)
LIB_MAJOR   := $(firstword $(subst ., ,$(LIB_VERSION)))
LIB_SO      := libcapsule.so.$(LIB_VERSION)
PIC_LIBS    := $(foreach l,cli preset render core,$(BUILD)/pic/lib$(l).a)
LIB_SRC     := $(call SRC_OF,lib)
$(BUILD)/lib/%.o $(BUILD)/pic/lib/%.o: CFLAGS += -Iinclude -DCAPSULE_LIB_VERSION='"$(LIB_VERSION)"'
$(BUILD)/pic/capsule.o: $(LIB_SRC:%.c=$(BUILD)/pic/%.o) $(PIC_LIBS)
	$(CC) -r -nostdlib -o $@.tmp $^
	objcopy --localize-hidden $@.tmp $@ && rm -f $@.tmp
$(BUILD)/$(LIB_SO): $(BUILD)/pic/capsule.o
	$(CC) -shared -Wl,-soname,libcapsule.so.$(LIB_MAJOR) -Wl,-z,defs -o $@ $< -Wl,--as-needed \
	  $(filter-out -fsanitize%,$(LDFLAGS)) $(LIBS_ALL)
	ln -sf $(LIB_SO) $(BUILD)/libcapsule.so.$(LIB_MAJOR)
	ln -sf $(LIB_SO) $(BUILD)/libcapsule.so
$(BUILD)/libcapsule.a: $(BUILD)/pic/capsule.o
	@rm -f $@
	ar rcs $@ $<
lib: $(BUILD)/$(LIB_SO) $(BUILD)/libcapsule.a
# capsule.pc for the PREFIX of make install; Requires.private: the libraries libcapsule.so uses
PC_REQUIRES = $(foreach m,cairo png inih,$(if $(shell readelf -d $(BUILD)/$(LIB_SO) | grep "NEEDED.*lib$(m)"),$(subst png,libpng,$(m))))

# The layering, checked on every build: includes (scripts/layers.sh reads them) and links (each
# layer's archive whole, with only the layers below it: an upward call is an undefined symbol).
$(BUILD)/layers.ok: scripts/layers.sh $(foreach l,$(LAYERS),$(call LIB_OF,$(l)))
	@scripts/layers.sh $(BUILD) "$(CC)" "$(LDFLAGS) $(SAN_OBJ_ABS)" "$(LIBS_ALL)" $(foreach l,$(LAYERS),$(l):$(DIR_$(l)):$(subst $(eval) ,+,$(BELOW_$(l))))
	@touch $@
layers: $(BUILD)/layers.ok
SAN_OBJ_ABS = $(if $(SAN),$(CURDIR)/$(BUILD)/tests/lsan_hook.o)
$(BUILD)/layers.ok: $(SAN_OBJ)

# The version (scripts/version.sh: git describe, else VERSION) goes into build/version.h, which
# is rewritten only when it changes, so that a new version rebuilds app/cmd/version.o alone.
$(BUILD)/version.h: FORCE
	@mkdir -p $(BUILD)
	@scripts/version.sh >$@.tmp && if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
$(BUILD)/app/cmd/version.o: $(BUILD)/version.h
$(BUILD)/app/cmd/version.o: CFLAGS += -I$(BUILD)
FORCE:
$(BUILD)/tests/%.o: tests/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(ALL_INC) $(CMOCKA_CFLAGS) $(APP_CFLAGS) $(RENDER_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/capsule: $(BUILD)/app/cmd/main.o $(SAN_OBJ) $(LIBS_INT)
	$(CC) $(LDFLAGS) -o $@ $^ $(LIBS_ALL)

# build/capsule-mpi: capsule sweep|map|basins over MPI ranks (Debian's OpenMPI: libopenmpi-dev
# and openmpi-bin, which scripts/deps.sh installs); the same libraries, its own main and engines.
$(BUILD)/mpi/app/mpi/%.o: app/mpi/%.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(MPICC) $(CFLAGS) $(MPI_INC) $(APP_CFLAGS) $(RENDER_CFLAGS) -MMD -MP -c $< -o $@
$(BUILD)/capsule-mpi: $(MPI_OBJ) $(SAN_OBJ) $(LIBS_INT)
	$(MPICC) $(LDFLAGS) -o $@ $^ $(LIBS_ALL)
mpi: $(BUILD)/capsule-mpi

# capsule(1), from the same tables as --help (capsule manpage)
$(BUILD)/capsule.1: $(BUILD)/capsule
	$(BUILD)/capsule manpage >$@.tmp && mv $@.tmp $@

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(SAN_OBJ) $(LIBS_INT)
	$(CC) $(LDFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(LIBS_ALL)

# What an MPI rank receives (app/mpi/mpi_wire.c) is plain C: its unit test (and fuzz harness)
# build it with the plain compiler, without MPI.
$(BUILD)/wire/mpi_wire.o: app/mpi/mpi_wire.c | $(BUILD)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Iapp/mpi -Icore -MMD -MP -c $< -o $@
$(BUILD)/tests/test_mpi_wire.o: CFLAGS += -Iapp/mpi
$(BUILD)/tests/test_mpi_wire: $(BUILD)/wire/mpi_wire.o

run: all
	$(BUILD)/capsule tui --preset table1-ps1

# unit tests (cmocka), golden CLI tests, the terminal end-to-end test
test: all lib $(BUILD)/capsule-mpi $(TEST_BIN)
	@scripts/run-tests.sh $(BUILD)

bench: all $(BUILD)/capsule-mpi $(BUILD)/tests/test_landing
	@scripts/bench.sh $(BUILD)

# fontconfig (through cairo's text) keeps process-wide caches that LeakSanitizer reports
asan:
	LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp $(MAKE) BUILD=build-asan OPT="-O1 -g -fno-omit-frame-pointer" \
	  SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined" test

# Fuzzing (libFuzzer from Debian's clang and libclang-rt): the preset reader with the round trip,
# --set with the derived-value checks, the option parser, the grid axes NAME:FROM:TO:N, the
# continuation options (capsule continue's prologue) and what an MPI rank receives (the hellos
# and the results of each engine, app/mpi/mpi_wire.c, which needs no MPI). The libraries are
# built again with clang in build-fuzz; fuzz-run runs each harness FUZZ_TIME seconds from the
# committed seeds in fuzz/corpus (new inputs go to build-fuzz/corpus, the committed ones stay as
# they are); a basins rank's results are larger than the other inputs: 16 kB for mpi.
FUZZ_CC    ?= clang
FUZZ_TIME  ?= 60
FUZZ_NAMES := preset set opt axis cont mpi
FUZZ_BIN   := $(FUZZ_NAMES:%=build-fuzz/fuzz_%)
FUZZ_LIBS  := $(foreach l,cmd tui report fig cli preset render core,build-fuzz/lib$(l).a)
fuzz:
	@scripts/deps.sh clang libclang-rt-dev
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) OPT="-O1 -g -fno-omit-frame-pointer" \
	  SAN="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
	  $(FUZZ_LIBS)
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) $(FUZZ_BIN)
FUZZ_LINK   = $(FUZZ_CC) -O1 -g -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra \
  $(WERROR) -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined $(ALL_INC) \
  $(APP_CFLAGS) $(RENDER_CFLAGS)
build-fuzz/fuzz_%: fuzz/fuzz_%.c fuzz/fuzz_input.h $(FUZZ_LIBS)
	$(FUZZ_LINK) $< $(FUZZ_LIBS) $(LIBS_ALL) -o $@
build-fuzz/fuzz_mpi: fuzz/fuzz_mpi.c app/mpi/mpi_wire.c $(FUZZ_LIBS)
	$(FUZZ_LINK) -Iapp/mpi $(filter %.c,$^) $(FUZZ_LIBS) $(LIBS_ALL) -o $@
fuzz-run: fuzz
	@for n in $(FUZZ_NAMES); do \
	  mkdir -p build-fuzz/corpus/$$n && \
	  echo "fuzz $$n: $(FUZZ_TIME) s" && \
	  case $$n in mpi) len=16384 ;; *) len=4096 ;; esac && \
	  CAPSULE_PRESET_DIR=$(CURDIR)/presets build-fuzz/fuzz_$$n -max_total_time=$(FUZZ_TIME) \
	    -close_fd_mask=3 -max_len=$$len -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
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
PYDIR   ?= $(PREFIX)/lib/python3/dist-packages
install: all lib
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/capsule/presets \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(BASHCOMPDIR) $(DESTDIR)$(PREFIX)/include/capsule \
	  $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PYDIR)/capsule
	install -m 644 include/capsule/*.h $(DESTDIR)$(PREFIX)/include/capsule/
	install -m 755 $(BUILD)/$(LIB_SO) $(DESTDIR)$(PREFIX)/lib/$(LIB_SO)
	ln -sf $(LIB_SO) $(DESTDIR)$(PREFIX)/lib/libcapsule.so.$(LIB_MAJOR)
	ln -sf $(LIB_SO) $(DESTDIR)$(PREFIX)/lib/libcapsule.so
	install -m 644 $(BUILD)/libcapsule.a $(DESTDIR)$(PREFIX)/lib/libcapsule.a
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(LIB_VERSION)|' -e 's|@REQUIRES@| $(PC_REQUIRES)|' \
	  scripts/capsule.pc.in >$(DESTDIR)$(PREFIX)/lib/pkgconfig/capsule.pc
	install -m 644 python/capsule/*.py $(DESTDIR)$(PYDIR)/capsule/
	install -m 755 $(BUILD)/capsule $(DESTDIR)$(PREFIX)/bin/capsule
	install -m 644 presets/*.ini $(DESTDIR)$(PREFIX)/share/capsule/presets/
	install -m 644 $(BUILD)/capsule.1 $(DESTDIR)$(MANDIR)/man1/capsule.1
	install -m 644 app/cmd/capsule.bash $(DESTDIR)$(BASHCOMPDIR)/capsule
	install -d $(DESTDIR)$(DOCDIR)
	install -m 644 docs/MODEL.md $(DESTDIR)$(DOCDIR)/MODEL.md

# What install put there, and its own directories once they are empty.
uninstall:
	rm -f $(DESTDIR)$(PREFIX)/bin/capsule $(DESTDIR)$(MANDIR)/man1/capsule.1 \
	  $(DESTDIR)$(BASHCOMPDIR)/capsule $(DESTDIR)$(DOCDIR)/MODEL.md \
	  $(addprefix $(DESTDIR)$(PREFIX)/share/capsule/presets/,$(notdir $(wildcard presets/*.ini))) \
	  $(addprefix $(DESTDIR)$(PREFIX)/include/capsule/,$(notdir $(wildcard include/capsule/*.h))) \
	  $(addprefix $(DESTDIR)$(PREFIX)/lib/,libcapsule.so libcapsule.so.$(LIB_MAJOR) $(LIB_SO) \
	    libcapsule.a pkgconfig/capsule.pc) \
	  $(addprefix $(DESTDIR)$(PYDIR)/capsule/,$(notdir $(wildcard python/capsule/*.py)))
	rm -rf $(DESTDIR)$(PYDIR)/capsule/__pycache__
	rmdir $(DESTDIR)$(PREFIX)/share/capsule/presets $(DESTDIR)$(PREFIX)/share/capsule \
	  $(DESTDIR)$(DOCDIR) $(DESTDIR)$(PREFIX)/include/capsule $(DESTDIR)$(PYDIR)/capsule \
	  2>/dev/null || true

clean:
	rm -rf build build-asan build-fuzz

# a change of flags in this file rebuilds everything (objects do not go stale at -O2 under -O3)
$(ALL_OBJ): Makefile

-include $(wildcard $(BUILD)/*/*.d $(BUILD)/*/*/*.d $(BUILD)/mpi/*/*/*.d $(BUILD)/pic/*/*/*.d)
