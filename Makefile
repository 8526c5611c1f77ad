# coaster - top-level Makefile. Build products go to $(BUILD)/.
CC      ?= cc
CXX     ?= c++
PREFIX  ?= /usr/local
DESTDIR ?=
BUILD   ?= build
CFLAGS  ?= -O2 -g
LDFLAGS ?=
PKG_CONFIG ?= pkg-config
LIBDIR  ?= $(PREFIX)/lib
INCDIR  ?= $(PREFIX)/include
DATADIR ?= $(PREFIX)/share/coaster
MANDIR  ?= $(PREFIX)/share/man
BINDIR  ?= $(PREFIX)/bin

VERSION := $(shell sed -n 's/^\#define COASTER_VERSION "\(.*\)"/\1/p' lib/coaster.h)
# Float arithmetic done in float (FLT_EVAL_METHOD 0), or results differ between targets: the
# flag that gives it where $(CC) needs one (gcc on s390x, i386's x87), for every compile and in
# coaster.pc; coaster.h refuses a build without it (docs/embedded.md, "Bit-identical").
FLOAT_FLAGS := $(shell CC='$(CC)' tools/float-flags -std=c99 $(CFLAGS))
WARN    := $(strip -std=c99 $(FLOAT_FLAGS) -pedantic -Wall -Wextra -Werror)
# sqrtf without errno lets it compile to one instruction (and vectorise).
# -std=c99 implies -ffp-contract=off: no fused multiply-add, so every target rounds alike (a
# fused M4F build differs on 22 of the check's 23 lines: make target-check proves it). Say it
# explicitly too, and coaster.pc passes it to every user (lib/internal.h holds it as well).
# Sizes are chosen at run time since 0.4 (coaster_track_desc): no capacity is compiled in.
LIBFLAGS := $(WARN) -fno-math-errno -ffp-contract=off -fPIC -fvisibility=hidden -DCOASTER_BUILD -Ilib

LIB_SRC := $(wildcard lib/*.c)
LIB_OBJ := $(LIB_SRC:lib/%.c=$(BUILD)/lib/%.o)
LIB_A   := $(BUILD)/libcoaster.a
SONAME  := libcoaster.so.1
LIB_SO  := $(BUILD)/$(SONAME)

# tools/deps installs what is missing, per purpose: `run` (the programs), `check` (the tests, the
# cores, the peers), `ride` (coaster-ride alone, on a Raspberry Pi).
ifneq ($(NO_DEPS),1)
DEPS_STEP = tools/deps
else
DEPS_STEP = true
endif

.PHONY: test coaster-ride docs-figures check-terse help check-opt check-house check-noalloc check-readme check-programs check-install check-clang run-tests
.PHONY: portable-check gpio-check check-gpio-judge target-check all lib programs run check install uninstall clean deps tests golden docs-renders docs-screens bench cross fuzz check-sanitize check-fuzz-regress check-gpio-v2 FORCE
all: lib programs

help:
	@echo 'make run             build and open the viewer (or render offscreen with no display)'
	@echo 'make test            the fast loop (about a minute): unit and program tests but the slow ones'
	@echo 'make coaster-ride    the headless ride alone (a Raspberry Pi: tools/deps ride installs what it needs)'
	@echo 'make check           every test (tools/deps installs what testing needs), as CI runs it before .ci/run adds the VM and cores'
	@echo 'make                 the library (build/libcoaster.a, .so) and the programs in build/'
	@echo 'make lib | programs | tests      just those'
	@echo 'make run-tests       the unit tests;  make check-programs  the programs as users run them'
	@echo 'make check-sanitize  everything under ASan and UBSan;  make check-clang  with clang;  make check-opt  -O0..-Os, gcc and clang'
	@echo 'make target-check    the library on emulated Cortex-M0 and M4F (QEMU);  make cross  their sizes'
	@echo 'make portable-check  the library on s390x, mips, powerpc, aarch64, i386 and tcc: bit-identical or refused'
	@echo 'make gpio-check      the LED through a real kernel GPIO chip in a QEMU VM (downloads Debian kernel packages once)'
	@echo 'make bench           speed against SISL and the report'"'"'s loops;  make fuzz  libFuzzer on the parser'
	@echo 'make install [PREFIX=/usr/local] [DESTDIR=...]  |  make uninstall  |  make clean'
	@echo 'make golden | docs-renders | docs-screens        refresh the golden image and the README pictures, on purpose'
	@echo 'make docs-figures    rewrite docs/embedded.md'"'"'s measured figures (and the README'"'"'s portability line) from a fresh run'

lib: $(LIB_A) $(LIB_SO)

$(BUILD)/lib/%.o: lib/%.c lib/coaster.h lib/internal.h lib/curve.h lib/physics.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(LIBFLAGS) -MMD -MP -c $< -o $@

$(LIB_A): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(LIB_SO): $(LIB_OBJ)
	$(CC) $(CFLAGS) -shared -Wl,-soname,$(SONAME) $(LDFLAGS) -o $@ $^ -lm
	ln -sf $(SONAME) $(BUILD)/libcoaster.so

deps:
	$(DEPS_STEP) check

# ---- programs -------------------------------------------------------------------
FE_FLAGS := $(WARN) -D_POSIX_C_SOURCE=200809L -Ilib -Ifrontends/common
COMMON_SRC := frontends/common/cli.c frontends/common/trackmem.c frontends/common/trackload.c frontends/common/outfile.c frontends/common/guard.c frontends/common/supports.c frontends/common/trackmesh.c frontends/common/report.c
COMMON_SRC += frontends/common/tracksave.c # the viewer's save that keeps the files' text
COMMON_OBJ := $(COMMON_SRC:frontends/%.c=$(BUILD)/fe/%.o) $(BUILD)/fe/datadir.o

# The installed data directory, regenerated whenever DATADIR changes (make install PREFIX=...).
$(BUILD)/fe/datadir.c: FORCE
	@mkdir -p $(@D)
	@echo 'const char coaster_datadir[] = "$(DATADIR)";' > $@.new
	@cmp -s $@.new $@ && rm -f $@.new || mv $@.new $@
$(BUILD)/fe/datadir.o: $(BUILD)/fe/datadir.c
	$(CC) $(CFLAGS) -c $< -o $@
FORCE:

$(BUILD)/fe/%.o: frontends/%.c $(wildcard frontends/common/*.h) lib/coaster.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(FE_FLAGS) $(FE_EXTRA) -MMD -MP -c $< -o $@

# GPIO backend from the installed libgpiod: 1.x -> v1, 2.x -> v2, none -> refuse real chips.
GPIOD_VERSION := $(shell $(PKG_CONFIG) --modversion libgpiod 2>/dev/null)
GPIO_BACKEND ?= $(if $(filter 1.%,$(GPIOD_VERSION)),v1,$(if $(filter 2.%,$(GPIOD_VERSION)),v2,none))
GPIO_LIBS := $(if $(filter none,$(GPIO_BACKEND)),,$(shell $(PKG_CONFIG) --libs libgpiod))
RIDE_SRC := frontends/ride/main.c frontends/ride/led.c frontends/ride/gpio.c frontends/ride/gpio_stub.c frontends/ride/gpio_$(GPIO_BACKEND).c
RIDE_OBJ := $(RIDE_SRC:frontends/%.c=$(BUILD)/fe/%.o)
$(RIDE_OBJ): $(wildcard frontends/ride/*.h)

$(BUILD)/coaster-ride: $(RIDE_OBJ) $(COMMON_OBJ) $(LIB_A)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(RIDE_OBJ) $(COMMON_OBJ) $(LIB_A) $(GPIO_LIBS) -lm

# frontends/common is the programs' process plumbing (flags, files, signals); frontends/scene
# the GL scene. The scene is compiled into each program against the one GL it links (OSMesa or libGL,
# never both: with libGL loaded first, OSMesa renders black without an error).
SCENE_SRC := $(wildcard frontends/scene/*.c)
OSMESA_CFLAGS := $(shell $(PKG_CONFIG) --cflags osmesa libpng 2>/dev/null)
OSMESA_LIBS := $(shell $(PKG_CONFIG) --libs osmesa libpng 2>/dev/null)
GL_CFLAGS := $(shell $(PKG_CONFIG) --cflags glfw3 gl libpng 2>/dev/null)
GL_LIBS := $(shell $(PKG_CONFIG) --libs glfw3 gl libpng 2>/dev/null)
RENDER_SRC := frontends/render/main.c
VIEW_SRC := frontends/view/main.c frontends/view/glut.c frontends/view/script.c frontends/view/edit.c

# One rule for both GL programs: $(1) the name (render, view), $(2) its own sources,
# $(3) the GL's compile flags, $(4) its libraries.
define gl_program
$(1)_OBJ := $$(patsubst frontends/$(1)/%.c,$$(BUILD)/fe/$(1)/%.o,$(2)) $$(SCENE_SRC:frontends/scene/%.c=$$(BUILD)/fe/$(1)/%.o)
$$(BUILD)/fe/$(1)/%.o: frontends/scene/%.c
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS) $$(FE_FLAGS) -Ifrontends/scene $(3) -MMD -MP -c $$< -o $$@
$$(BUILD)/fe/$(1)/%.o: frontends/$(1)/%.c
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS) $$(FE_FLAGS) -Ifrontends/scene $(3) -MMD -MP -c $$< -o $$@
$$(BUILD)/coaster-$(1): $$($(1)_OBJ) $$(COMMON_OBJ) $$(LIB_A)
	$$(CC) $$(CFLAGS) $$(LDFLAGS) -o $$@ $$($(1)_OBJ) $$(COMMON_OBJ) $$(LIB_A) $(4) -lm
endef
$(eval $(call gl_program,render,$(RENDER_SRC),$(OSMESA_CFLAGS),$(OSMESA_LIBS)))
$(eval $(call gl_program,view,$(VIEW_SRC),$(GL_CFLAGS),$(GL_LIBS)))

# coaster-prebuild (tools/prebuild): track files to a const built track in C, for flash.
$(BUILD)/tools/prebuild.o: tools/prebuild/main.c $(wildcard frontends/common/*.h) lib/coaster.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(FE_FLAGS) -MMD -MP -c $< -o $@
$(BUILD)/coaster-prebuild: $(BUILD)/tools/prebuild.o $(COMMON_OBJ) $(LIB_A)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(COMMON_OBJ) $(LIB_A) -lm

# coaster-track: a track's tool (random, info, smooth, NoLimits 2 CSV and OBJ export, import).
TRACK_SRC := $(wildcard frontends/track/*.c)
TRACK_OBJ := $(TRACK_SRC:frontends/%.c=$(BUILD)/fe/%.o)
$(TRACK_OBJ): $(wildcard frontends/track/*.h)
$(BUILD)/coaster-track: $(TRACK_OBJ) $(COMMON_OBJ) $(LIB_A)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(TRACK_OBJ) $(COMMON_OBJ) $(LIB_A) -lm

# The ride alone, for a Raspberry Pi: needs only a C compiler, make, pkg-config and libgpiod-dev.
coaster-ride: $(BUILD)/coaster-ride

PROGRAMS := $(BUILD)/coaster-ride $(BUILD)/coaster-render $(BUILD)/coaster-view $(BUILD)/coaster-prebuild $(BUILD)/coaster-track
programs: $(PROGRAMS)

# ---- tests ------------------------------------------------------------------
CMOCKA_CFLAGS := $(shell $(PKG_CONFIG) --cflags cmocka 2>/dev/null)
CMOCKA_LIBS   := $(shell $(PKG_CONFIG) --libs cmocka 2>/dev/null || echo -lcmocka)
TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
TEST_FLAGS := $(WARN) -D_POSIX_C_SOURCE=200809L -Ilib -Itests $(CMOCKA_CFLAGS)

$(BUILD)/tests/%: tests/%.c tests/helpers.h tests/report.h $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(TEST_FLAGS) $< -o $@ $(LIB_A) $(CMOCKA_LIBS) -lm


# nl2 tests: the NoLimits 2 CSV round trip links coaster-track's NL2 code (and the outfile it
# writes through) into the test.
NL2_SRC := frontends/track/nl2.c frontends/track/nl2csv.c frontends/track/fit.c
NL2_COMMON := frontends/common/outfile.c frontends/common/cli.c frontends/common/trackmem.c
$(BUILD)/tests/test_nl2: tests/test_nl2.c $(NL2_SRC) $(NL2_COMMON) $(wildcard frontends/track/*.h) tests/helpers.h $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(TEST_FLAGS) -Ifrontends/track -Ifrontends/common $< $(NL2_SRC) $(NL2_COMMON) -o $@ $(LIB_A) $(CMOCKA_LIBS) -lm

tests: $(TEST_BIN)

# The library must not allocate, print, touch files or exit; the check itself is tested
# on a probe object that does allocate, so it cannot silently pass.
check-noalloc: $(LIB_OBJ) $(LIB_SO)
	tools/check-noalloc $(LIB_OBJ) -- $(LIB_SO)
	CC="$(CC)" tools/check-noalloc --self-test $(LIB_OBJ)

# The house rules, each proven on a probe that breaks it: no program or tool reads a private
# field; the library's files call one another one way; no function over the size guide.
check-house: $(LIB_OBJ)
	CC="$(CC)" tools/check-house $(LIB_OBJ)

# The library guide's example is compiled and run, so it cannot rot.
$(BUILD)/readme_example.c: docs/library.md
	@mkdir -p $(@D)
	awk '/<!-- example:begin -->/{f=1;next} /<!-- example:end -->/{f=0} f && !/^```/' docs/library.md > $@

$(BUILD)/readme_example: $(BUILD)/readme_example.c $(LIB_A)
	$(CC) $(CFLAGS) $(WARN) -Ilib $< -o $@ $(LIB_A) -lm

check-readme: $(BUILD)/readme_example
	cd $(CURDIR) && ./$(BUILD)/readme_example

run-tests: $(TEST_BIN)
	@set -e; for t in $(TEST_BIN); do echo "== $$t"; case $$t in /*) $$t;; *) ./$$t;; esac; done

# The fast loop: every unit test but the soak, and the program tests but those marked slow
# (tests/programs/harness.py), two at a time, the longest first. make check runs them all.
QUICK_TEST_BIN := $(filter-out %/test_soak,$(TEST_BIN))
test:
	$(MAKE) --no-print-directory NO_DEPS=1 -s all tests
	@BUILD=$(BUILD) tools/quick-test $(sort $(filter %/test_edit.py %/test_view.py %/test_hostile.py %/test_ride.py %/test_render.py,$(PROGRAM_TESTS))) \
	    $(filter-out %/test_edit.py %/test_view.py %/test_hostile.py %/test_ride.py %/test_render.py,$(PROGRAM_TESTS)) $(QUICK_TEST_BIN)

# The programs as users run them (python3, standard library only).
PROGRAM_TESTS := $(wildcard tests/programs/test_*.py)
check-programs: programs
	@set -e; for t in $(PROGRAM_TESTS); do echo "== $$t"; BUILD=$(BUILD) python3 $$t; done

# The libgpiod v2 backend compiles here too, against the v2 declarations (Debian 12 ships 1.x).
check-gpio-v2:
	$(CC) $(FE_FLAGS) -Itests/compat/gpiod-v2 -fsyntax-only frontends/ride/gpio_v2.c
	@echo "check-gpio-v2: the libgpiod v2 backend compiles"

# Fuzz regressions and seeds replayed through both fuzz targets' bodies.
FUZZ_FILES := $(wildcard data/track-*.txt tests/fuzz/seeds/* tests/fuzz/regressions/*)
$(BUILD)/fuzz-regress: tests/fuzz/regress.c tests/fuzz/targets.h $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(WARN) -Ilib $< -o $@ $(LIB_A) -lm
check-fuzz-regress: $(BUILD)/fuzz-regress
	./$(BUILD)/fuzz-regress $(FUZZ_FILES)

# libFuzzer (clang): the parser, and parse -> format -> parse. Crashes are kept in
# $(BUILD)/fuzz/ and should be copied to tests/fuzz/regressions/ once fixed.
FUZZ_SECONDS ?= 60
fuzz:
	BUILD=$(BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) tools/fuzz

# The library, the programs and every test with AddressSanitizer and UBSan; any report fails.
SAN_FLAGS := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
SAN_ENV := ASAN_OPTIONS=exitcode=86:detect_leaks=1:strict_string_checks=1 UBSAN_OPTIONS=halt_on_error=1:exitcode=87:print_stacktrace=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
	COASTER_VIEW_ASAN_OPTIONS=exitcode=86:detect_leaks=0
check-sanitize:
	$(MAKE) --no-print-directory NO_DEPS=1 BUILD=$(BUILD)/san CFLAGS="$(SAN_FLAGS)" LDFLAGS="-fsanitize=address,undefined" all tests
	$(SAN_ENV) $(MAKE) --no-print-directory NO_DEPS=1 BUILD=$(BUILD)/san CFLAGS="$(SAN_FLAGS)" LDFLAGS="-fsanitize=address,undefined" run-tests check-programs check-fuzz-regress
	@echo "check-sanitize: all passed"

# The library, the programs and the tests at every optimisation level with gcc and clang,
# warnings as errors (gcc -O3 finds what -O2 does not).
OPT_LEVELS := -O0 -O1 -O2 -O3 -Os
check-opt:
	@set -e; for cc in gcc clang; do for o in $(OPT_LEVELS); do echo "check-opt: $$cc $$o"; \
	    $(MAKE) --no-print-directory -s NO_DEPS=1 BUILD=$(BUILD)/opt/$$cc$$o CC=$$cc CFLAGS="$$o" lib programs tests; done; done
	@echo "check-opt: gcc and clang at $(OPT_LEVELS): warning-free"

# The library as a firmware may build it, without message text (COASTER_NO_MESSAGES), warning-free
# with gcc and clang (make target-check links and measures it on the cores).
check-terse:
	@for cc in gcc clang; do for f in $(LIB_SRC); do $$cc $(WARN) -fno-math-errno -ffp-contract=off -DCOASTER_BUILD -Ilib \
	    -DCOASTER_NO_MESSAGES -O2 -c $$f -o /dev/null || exit 1; done; done; echo "check-terse: the library builds without message text, gcc and clang"

# Everything once more with clang, warnings as errors.
check-clang:
	$(MAKE) --no-print-directory BUILD=$(BUILD)/clang CC=clang NO_DEPS=1 all tests run-tests

check: deps
	$(MAKE) --no-print-directory NO_DEPS=1 all tests
	$(MAKE) --no-print-directory NO_DEPS=1 check-noalloc check-house check-terse check-gpio-v2 check-gpio-judge run-tests check-fuzz-regress check-programs check-readme check-install check-clang
	@if command -v qemu-system-arm >/dev/null 2>&1 && command -v arm-none-eabi-gcc >/dev/null 2>&1; then \
	    $(MAKE) --no-print-directory NO_DEPS=1 target-check; \
	else echo "check: qemu-system-arm or arm-none-eabi-gcc missing: target-check skipped (tools/deps installs them)"; fi
	@echo "check: all passed"

# ---- install ------------------------------------------------------------------
coaster.pc.in: ;
$(BUILD)/coaster.pc: coaster.pc.in lib/coaster.h FORCE
	sed -e 's|@PREFIX@|$(PREFIX)|; s|@LIBDIR@|$(LIBDIR)|; s|@INCDIR@|$(INCDIR)|; s|@VERSION@|$(VERSION)|; s|@DATADIR@|$(DATADIR)|; s| *@FLOAT@|$(if $(FLOAT_FLAGS), $(FLOAT_FLAGS),)|' $< > $@

install: all $(BUILD)/coaster.pc
	$(MAKE) --no-print-directory NO_DEPS=1 programs
	install -d $(DESTDIR)$(INCDIR) $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(DATADIR)
	install -m 644 lib/coaster.h $(DESTDIR)$(INCDIR)/coaster.h
	install -m 644 $(LIB_A) $(DESTDIR)$(LIBDIR)/libcoaster.a
	install -m 755 $(LIB_SO) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libcoaster.so
	install -m 644 $(BUILD)/coaster.pc $(DESTDIR)$(LIBDIR)/pkgconfig/coaster.pc
	install -m 644 data/track-1.txt data/track-2.txt data/track-3.txt data/teapot.bpt $(DESTDIR)$(DATADIR)/
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1
	install -m 755 $(PROGRAMS) $(DESTDIR)$(BINDIR)/
	install -m 644 $(PROGRAMS:$(BUILD)/%=man/%.1) $(DESTDIR)$(MANDIR)/man1/
	install -m 755 tools/plot-ride $(DESTDIR)$(BINDIR)/coaster-plot
	install -m 644 man/coaster-plot.1 $(DESTDIR)$(MANDIR)/man1/
	install -d $(DESTDIR)$(MANDIR)/man5
	install -m 644 man/coaster-track.5 $(DESTDIR)$(MANDIR)/man5/

uninstall:
	rm -f $(DESTDIR)$(INCDIR)/coaster.h $(DESTDIR)$(LIBDIR)/libcoaster.a $(DESTDIR)$(LIBDIR)/$(SONAME) \
	      $(DESTDIR)$(LIBDIR)/libcoaster.so $(DESTDIR)$(LIBDIR)/pkgconfig/coaster.pc
	rm -f $(PROGRAMS:$(BUILD)/%=$(DESTDIR)$(BINDIR)/%) $(PROGRAMS:$(BUILD)/%=$(DESTDIR)$(MANDIR)/man1/%.1) \
	      $(DESTDIR)$(MANDIR)/man5/coaster-track.5
	rm -f $(DESTDIR)$(BINDIR)/coaster-plot $(DESTDIR)$(MANDIR)/man1/coaster-plot.1
	rm -f $(DESTDIR)$(DATADIR)/track-1.txt $(DESTDIR)$(DATADIR)/track-2.txt $(DESTDIR)$(DATADIR)/track-3.txt \
	      $(DESTDIR)$(DATADIR)/teapot.bpt
	-rmdir $(DESTDIR)$(DATADIR) 2>/dev/null

# Install into a scratch tree and build a C and a C++ program against it via pkg-config.
check-install:
	@rm -rf $(BUILD)/stage
	$(MAKE) --no-print-directory NO_DEPS=1 install DESTDIR=$(CURDIR)/$(BUILD)/stage PREFIX=/usr
	BUILD=$(BUILD) CC="$(CC)" CXX="$(CXX)" tools/check-install $(CURDIR)/$(BUILD)/stage

# ---- embedded and benchmarks ----------------------------------------------------------
cross:
	BUILD=$(BUILD) tools/cross

# The LED through a real kernel: gpio-sim in a QEMU VM booted from Debian's kernel (needs
# Debian's archive; about 230 MB downloaded once into $(BUILD)/gpio-vm). docs/gpio.md.
gpio-check: programs
	BUILD=$(BUILD) tools/gpio-check

# The GPIO VM's judge on made-up traces (offline, part of make check): a broken LED fails.
check-gpio-judge:
	@mkdir -p $(BUILD)/gpio-vm
	$(CC) -std=c99 -O2 -Wall -Wextra -Werror -o $(BUILD)/gpio-vm/vmcheck-host tools/gpio-vm/vmcheck.c -lm
	python3 tools/gpio-vm/judge_test.py $(BUILD)/gpio-vm/vmcheck-host

# The library on emulated cores (qemu-system-arm): bit-identity with the host, instruction
# counts, linked sizes, stack; fails above the ceilings (docs/embedded.md).
target-check:
	BUILD=$(BUILD) tools/target-check

# The library on other compilers and cores (Debian's cross compilers, qemu-user): the check
# program and the library guide's example, line by line against this host; the unit tests on a
# big-endian core (docs/embedded.md, "Bit-identical").
portable-check: $(BUILD)/readme_example.c $(BUILD)/coaster-prebuild
	BUILD=$(BUILD) tools/portable-check

# The baseline and the peer (SISL, libsisl-dev) are linked into the same binary: one run, same flags.
BENCH_SRC := tools/bench/bench.c tools/bench/peer.c tools/bench/baseline.c
$(BUILD)/bench/bench: $(BENCH_SRC) tools/bench/bench.h tools/bench/baseline.h tools/bench/load.h tests/report.h $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(WARN) -fno-math-errno -ffp-contract=off -Ilib -Itests $(BENCH_SRC) -o $@ $(LIB_A) -lsisl -lm

# The tick, init, build and stack at other capacities (SEGMENTSxSTEPS in the name): the library's
# sources built with the library's flags and those capacities, all three alike.
BENCH_BIG := $(BUILD)/bench/big-32x1000 $(BUILD)/bench/big-300x1000 $(BUILD)/bench/big-300x10000
$(BENCH_BIG): $(BUILD)/bench/big-%: tools/bench/big.c tools/bench/load.h $(LIB_SRC) $(wildcard lib/*.h)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(filter-out -fPIC,$(LIBFLAGS)) -DBIG_SEGMENTS=$(word 1,$(subst x, ,$*)) \
	    -DBIG_STEPS=$(word 2,$(subst x, ,$*)) tools/bench/big.c $(LIB_SRC) -o $@ -lm -pthread

bench: $(BUILD)/bench/bench $(BENCH_BIG) programs
	BUILD=$(BUILD) tools/bench/run

# Build and run the viewer; with no display, render a picture and a short log instead.
# The viewer exits 1 when it cannot open a window (a DISPLAY that does not answer, too): then
# the same scene is drawn offscreen instead.
run:
	$(if $(filter 1,$(NO_DEPS)),true,tools/deps run)
	$(MAKE) --no-print-directory NO_DEPS=1 all
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ] && ./$(BUILD)/coaster-view; then :; else \
	    ./$(BUILD)/coaster-render --camera follow --time 16 --out $(BUILD)/coaster.png && \
	    ./$(BUILD)/coaster-ride --seconds 60 --log $(BUILD)/ride.csv --quiet && \
	    echo "run: no window (no display, or it did not answer), so the scene was drawn offscreen:" && \
	    echo "run:   picture  $(CURDIR)/$(BUILD)/coaster.png" && \
	    echo "run:   ride log $(CURDIR)/$(BUILD)/ride.csv (60 s of the default track)"; fi

# Screenshots of the window for the README, through Xvfb.
docs-screens: programs
	@mkdir -p docs
	for c in free follow ride; do xvfb-run -a -s "-screen 0 1400x900x24" ./$(BUILD)/coaster-view --camera $$c --frames 1200 \
	    --frame-dt 0.0166667 --size 960x540 --aa 8 --screenshot docs/view-$$c.png; done

# The measured figures in docs/embedded.md, rewritten from a fresh run of the tools that measure
# them (tools/docs-figures): run after a change that moves them.
docs-figures: $(BUILD)/readme_example.c $(BUILD)/coaster-prebuild
	@mkdir -p $(BUILD)
	BUILD=$(BUILD) tools/cross > $(BUILD)/figures-cross.log
	BUILD=$(BUILD) tools/target-check > $(BUILD)/figures-target.log
	BUILD=$(BUILD) tools/portable-check > $(BUILD)/figures-portable.log
	BUILD=$(BUILD) tools/bench/float-cost > $(BUILD)/figures-float-cost.log
	tools/docs-figures $(BUILD)/figures-cross.log $(BUILD)/figures-target.log $(BUILD)/figures-portable.log $(BUILD)/figures-float-cost.log

# Refresh the golden image of the default scene, on purpose, after a deliberate change to the scene.
golden: programs
	BUILD=$(BUILD) python3 tests/programs/test_render.py --refresh-golden

# Pictures for the README and docs/: one render per camera, and the designed ride's (the station,
# seed 5's loop and its inverted top, seed 35's supports, the train on the first drop), anti-aliased.
DOCS_RENDER = ./$(BUILD)/coaster-render --size 960x540 --aa 8
docs-renders: programs
	@mkdir -p docs
	for c in follow free ride; do $(DOCS_RENDER) --camera $$c --time 20 --out docs/render-$$c.png; done
	$(DOCS_RENDER) --camera follow --time 2 --out docs/design-station.png
	$(DOCS_RENDER) --random 5 --camera free --time 54.7 --out docs/design-loop.png
	$(DOCS_RENDER) --random 5 --camera ride --time 54.75 --out docs/design-inverted.png
	$(DOCS_RENDER) --random 35 --camera free --time 10 --out docs/design-supports.png
	$(DOCS_RENDER) --camera free --time 23.6 --out docs/design-train.png

clean:
	rm -rf $(BUILD)

# Header dependencies, generated by the compiler (-MMD -MP) beside each object.
-include $(shell find $(BUILD) -path $(BUILD)/gpio-vm -prune -o -type f -name '*.d' -print 2>/dev/null)
