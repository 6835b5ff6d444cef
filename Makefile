# seatsim - one non-recursive GNU Makefile.
#   make            build every program into bin/ (installs missing Debian
#                   packages first, see `make deps`)
#   make test       unit tests, command-line golden tests, TUI tests, and
#                   every command of README.md's ```sh blocks
#   make run        the main job: the paper's section 3 into results/
#   make bench      throughput, memory and start-up figures (bench-growth:
#                   the README's growth table; bench-zip: the compressors)
#   make fuzz       libFuzzer targets on the readers (FUZZ_SECONDS each)
#   make asan       rebuild with -fsanitize=address,undefined into build-asan/
#   make man        the man pages into build/man (help2man over --help)
#   make readme     README.md's "Every program's --help" from the programs
#   make install    PREFIX=/usr/local DESTDIR= (programs, pages, data, docs)
#   make clean
# V=1 shows full commands.

PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
MANDIR  ?= $(PREFIX)/share/man
DATADIR ?= $(PREFIX)/share/seatsim
DOCDIR  ?= $(PREFIX)/share/doc/seatsim
CC      ?= cc
CFLAGS  ?= -O2 -g
B       ?= build
BIN     ?= bin
FUZZ_SECONDS ?= 60

# Debian/Ubuntu packages the build, the tests and the figures need.
DEB_PKGS = build-essential pkg-config libcsv-dev libhdf5-dev hdf5-tools \
           zlib1g-dev libgsl-dev libncurses-dev gnuplot-nox tmux valgrind \
           python3-h5py help2man python3-pandas miller \
           netcdf-bin python3-xarray python3-netcdf4 parallel libdeflate-dev \
           hyperfine libdouble-conversion-dev
# make fuzz also needs clang and its libFuzzer runtime.
FUZZ_PKGS = clang libclang-rt-14-dev

WARN = -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes \
       -Wmissing-prototypes -Wformat=2 -Wno-format-nonliteral \
       -Wno-missing-field-initializers

Q = @
ifeq ($(V),1)
Q =
endif

SRC_DIRS = stages/common stages/cli stages/segment stages/forces \
           stages/contact stages/compare stages/material stages/wholeseat stages/chain \
           stages/driver \
           formats \
           pipeline tui
ALL_SRC  = $(foreach d,$(SRC_DIRS),$(wildcard $(d)/*.c))
# A file named seat-NAME.c holds the main() of program seat-NAME.
MAIN_SRC = $(filter %.c,$(foreach f,$(ALL_SRC),$(if $(filter seat-%,$(notdir $(f))),$(f))))
LIB_SRC  = $(filter-out $(MAIN_SRC),$(ALL_SRC))
# The one C++ file, a C interface to double-conversion (formats/dtoa_dc.cc).
CXX_SRC  = $(foreach d,$(SRC_DIRS),$(wildcard $(d)/*.cc))
PROGS    = $(sort $(patsubst seat-%.c,$(BIN)/seat-%,$(notdir $(MAIN_SRC))))
LIB_OBJ  = $(LIB_SRC:%.c=$(B)/%.o) $(CXX_SRC:%.cc=$(B)/%.o)
# The layers, bottom up (README.md, "Layers"): each may use only itself and
# the layers below it; one static archive each, linked top layer first.
LAYER_DIRS_foundation = stages/common
LAYER_DIRS_formats    = formats
LAYER_DIRS_app        = stages/cli pipeline tui
LAYER_DIRS_stages     = $(filter-out $(LAYER_DIRS_foundation) \
                          $(LAYER_DIRS_app),$(filter stages/%,$(SRC_DIRS)))
LAYERS   = foundation formats stages app
layer_obj = $(filter $(foreach d,$(LAYER_DIRS_$(1)),$(B)/$(d)/%),$(LIB_OBJ))
ifneq ($(filter-out $(foreach l,$(LAYERS),$(call layer_obj,$(l))),$(LIB_OBJ)),)
$(error objects in no layer (add their folder to a LAYER_DIRS_): $(filter-out $(foreach l,$(LAYERS),$(call layer_obj,$(l))),$(LIB_OBJ)))
endif
LAYER_LIB = $(foreach l,app stages formats foundation,$(B)/libseat-$(l).a)
LIB      = $(LAYER_LIB)
TEST_SRC = $(wildcard tests/unit/test_*.c)
TESTS    = $(TEST_SRC:tests/unit/%.c=$(B)/tests/%)
FUZZ_SRC = $(wildcard tests/fuzz/fuzz_*.c)

NODEPS_GOALS = clean deps deps-check help
ifeq ($(filter $(NODEPS_GOALS),$(MAKECMDGOALS)),)
-include $(B)/config.mk
endif

INC = $(addprefix -I,$(SRC_DIRS))
ALL_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L -DSEAT_DATADIR='"$(DATADIR)"' -ffp-contract=off $(WARN) \
             $(INC) $(GSL_CFLAGS) $(HDF5_CFLAGS) $(CPPFLAGS) $(CFLAGS) -MMD -MP
# C++ without exceptions or RTTI: formats/dtoa_dc.cc calls one function of
# double-conversion.  The library is linked statically, with the one piece
# of the C++ runtime it uses (the guard of a function-local static): the
# shared libdouble-conversion would load libstdc++ and libgcc_s into every
# program and cost about 1.8 million instructions of start-up.
ALL_CXXFLAGS = -std=c++11 -fno-exceptions -fno-rtti -Wall -Wextra -Werror \
               -Wshadow $(INC) $(CPPFLAGS) $(CFLAGS) -MMD -MP
DC_STATIC  = -Wl,-Bstatic $(DC_LIBS) -lstdc++ -lgcc_eh -Wl,-Bdynamic
LDLIBS_ALL = $(HDF5_LIBS) -lcsv $(GSL_LIBS) $(DEFLATE_LIBS) $(ZLIB_LIBS) \
             $(CURSES_LIBS) $(DC_STATIC) -lm -lpthread
# libFuzzer brings its own C++ runtime: the shared library there.
LDLIBS_FUZZ = $(subst $(DC_STATIC),$(DC_LIBS),$(LDLIBS_ALL))
# Start-up: a program loads only the shared libraries it calls (a program
# without a curses screen no ncurses), and HDF5 is linked from its static
# archive when there is one: the shared libhdf5 loads curl, gnutls,
# Kerberos and LDAP at every start (about 35 libraries, 6-9 ms of each
# run's start; README "Benchmark") for the S3 driver no program uses.
# (make asan links the shared one: tests/tools/lsan.supp names it.)
HDF5_STATIC ?= 1
LINK_FLAGS = -Wl,--as-needed

.PHONY: all test check run bench bench-growth bench-zip fuzz asan install uninstall clean deps \
        deps-check help golden calibrate check-layers man readme
.DELETE_ON_ERROR:

all: $(PROGS) man

# --- dependencies -----------------------------------------------------------
# config.mk records the pkg-config flags; making it first checks that every
# dependency is there and installs the missing ones (make deps).
$(B)/config.mk: Makefile
	$(Q)mkdir -p $(B)
	$(Q)$(MAKE) -s deps-check 2>/dev/null || $(MAKE) -s deps
	$(Q){ echo "GSL_CFLAGS := $$(pkg-config --cflags gsl)"; \
	  echo "GSL_LIBS := $$(pkg-config --libs gsl)"; \
	  echo "HDF5_CFLAGS := $$(pkg-config --cflags hdf5)"; \
	  h5=$$(pkg-config --libs-only-L hdf5 | sed "s/^ *-L//; s/ .*//"); \
	  if [ "$(HDF5_STATIC)" = 1 ] && [ -f "$$h5/libhdf5.a" ] && [ -f "$$h5/libhdf5_hl.a" ]; then \
	    echo "HDF5_LIBS := $$h5/libhdf5_hl.a $$h5/libhdf5.a -lsz -lz -lcurl -lcrypto -ldl -lm"; \
	  else \
	    echo "HDF5_LIBS := $$(pkg-config --libs hdf5) -lhdf5_hl"; \
	  fi; \
	  echo "DEFLATE_LIBS := $$(pkg-config --libs libdeflate 2>/dev/null || echo -ldeflate)"; \
	  echo "ZLIB_LIBS := $$(pkg-config --libs zlib)"; \
	  echo "CURSES_CFLAGS := $$(pkg-config --cflags ncursesw)"; \
	  echo "CURSES_LIBS := $$(pkg-config --libs ncursesw)"; \
	  echo "DC_LIBS := $$(pkg-config --libs double-conversion)"; } > $@.tmp
	$(Q)mv $@.tmp $@

# On Debian every package of DEB_PKGS must be installed (dpkg-query);
# elsewhere the libraries and tools are looked for directly.
deps-check:
	@if command -v dpkg-query >/dev/null 2>&1; then \
	  for p in $(DEB_PKGS); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || { echo "missing: Debian package $$p" >&2; exit 1; }; \
	  done; \
	fi
	@pkg-config --exists gsl hdf5 zlib ncursesw double-conversion || { echo "missing: a pkg-config module of gsl hdf5 zlib ncursesw double-conversion" >&2; exit 1; }
	@printf '#include <libdeflate.h>\nint main(void){return 0;}\n' | $(CC) -x c - -o /dev/null -ldeflate 2>/dev/null || { echo "missing: libdeflate (libdeflate.h, -ldeflate)" >&2; exit 1; }
	@printf '#include <csv.h>\nint main(void){return 0;}\n' | $(CC) -x c - -o /dev/null -lcsv 2>/dev/null || { echo "missing: libcsv (csv.h, -lcsv)" >&2; exit 1; }
	@for t in h5dump gnuplot tmux help2man; do command -v $$t >/dev/null || { echo "missing: $$t" >&2; exit 1; }; done

deps:
	@if command -v apt-get >/dev/null 2>&1; then \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi; \
	  echo "make deps: installing $(DEB_PKGS)" >&2; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $(DEB_PKGS) >&2; \
	else \
	  echo "make deps: not a Debian/Ubuntu machine; install: a C11 compiler, pkg-config," >&2; \
	  echo "  libcsv, HDF5 (serial, with the high-level library and h5dump), zlib," >&2; \
	  echo "  libdeflate, GSL," >&2; \
	  echo "  ncursesw, gnuplot (with the pngcairo terminal) and tmux" >&2; exit 1; \
	fi

# --- build ------------------------------------------------------------------
$(B)/tui/%.o: ALL_CFLAGS += $(CURSES_CFLAGS)

$(B)/%.o: %.c $(B)/config.mk
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) -c -o $@ $<

$(B)/%.o: %.cc $(B)/config.mk
	@mkdir -p $(dir $@)
	$(Q)$(CXX) $(ALL_CXXFLAGS) -c -o $@ $<

# Installed programs look for their data in DATADIR: rebuild cli.o when it
# changes (make PREFIX=/usr install after a plain make).
$(B)/datadir.txt: FORCE
	@mkdir -p $(B)
	@echo '$(DATADIR)' | cmp -s - $@ || echo '$(DATADIR)' > $@
$(B)/stages/cli/cli.o: $(B)/datadir.txt
FORCE:

define LAYER_RULE
$(B)/libseat-$(1).a: $$(call layer_obj,$(1))
	$$(Q)rm -f $$@
	$$(Q)$$(AR) rcs $$@ $$^
endef
$(foreach l,$(LAYERS),$(eval $(call LAYER_RULE,$(l))))

$(BIN)/seat-%: $(B)/objmain/seat-%.o $(LIB)
	@mkdir -p $(BIN)
	$(Q)$(CC) $(LDFLAGS) $(LINK_FLAGS) $(CFLAGS) -o $@ $< $(LIB) $(LDLIBS_ALL)

# Program mains live beside their library; find each by name.
define MAIN_RULE
$(B)/objmain/$(basename $(notdir $(1))).o: $(1) $(B)/config.mk
	@mkdir -p $$(dir $$@)
	$$(Q)$$(CC) $$(ALL_CFLAGS) $(if $(filter tui/%,$(1)),$$(CURSES_CFLAGS)) -c -o $$@ $$<
endef
$(foreach f,$(MAIN_SRC),$(eval $(call MAIN_RULE,$(f))))

$(B)/tests/%: tests/unit/%.c $(LIB) tests/unit/check.h $(B)/config.mk
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) $(LINK_FLAGS) -Itests/unit -o $@ $< $(LIB) $(LDLIBS_ALL)

-include $(LIB_OBJ:.o=.d) $(patsubst %.c,$(B)/objmain/%.d,$(notdir $(MAIN_SRC)))

# --- tests ------------------------------------------------------------------
# Every command of README.md's ```sh blocks is a test too (README_TEST).
README_TEST = tests/tools/readme_examples.py
test check: all $(TESTS) check-layers
	$(Q)BIN=$(abspath $(BIN)) sh tests/run $(TESTS) $(README_TEST)

golden: all $(TESTS)
	$(Q)UPDATE=1 BIN=$(abspath $(BIN)) sh tests/run $(TESTS)

# The stage libraries compute: none of their objects may print, open files
# or exit (formats/, cli/ and the mains may).  And no layer may use one
# above it (tests/tools/check_layers.sh: symbols by nm, headers by the .d
# files); CHECK_LAYERS_EXTRA_formats = OBJ... adds objects to the formats
# layer (tests/cli/layers/check.t adds a bad one).
MODEL_OBJ = $(call layer_obj,foundation) $(call layer_obj,stages)
CHECK_LAYERS_ARGS = $(foreach l,$(LAYERS),$(l) $(call layer_obj,$(l)) $(CHECK_LAYERS_EXTRA_$(l)) --)
check-layers: $(LIB_OBJ)
	$(Q)bad=$$(for o in $(MODEL_OBJ); do nm -u $$o | grep -Ew '(f?printf|puts|fputs|fopen|fwrite|exit|abort|H5[A-Za-z_0-9]*|csv_[a-z_]*)' | sed "s|^|$$o: |"; done); \
	if [ -n "$$bad" ]; then echo "$$bad"; echo "check-layers: a stage library calls I/O or exit (above)"; exit 1; fi
	$(Q)sh tests/tools/check_layers.sh $(CHECK_LAYERS_ARGS)

# LeakSanitizer leaves out memory HDF5 keeps (tests/tools/lsan.supp says why).
asan:
	$(Q)LSAN_OPTIONS="suppressions=$(CURDIR)/tests/tools/lsan.supp:print_suppressions=0" \
	  $(MAKE) B=build-asan BIN=build-asan/bin HDF5_STATIC=0 CFLAGS="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" LDFLAGS="-fsanitize=address,undefined" test

# --- main job, benchmark, fuzzing -------------------------------------------
run: all
	$(Q)PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/seat-pipeline paper --datasets datasets -o results/paper.h5 --figures results

bench: all
	$(Q)sh tests/tools/bench.sh $(BIN)

# The README's growth table (cases/s and peak memory against the sweep size
# and the grid), and the compressors compared on the archive's own data.
bench-growth: all
	$(Q)GROWTH=1 sh tests/tools/bench.sh $(BIN)

bench-zip: all $(B)/zip_measure
	$(Q)rm -rf $(B)/zipdata && mkdir -p $(B)/zipdata
	$(Q)$(BIN)/seat-pipeline --body paper,male-p50,male-p95 --posture normal,erected --recline 90:180:1 --tilt 0.3:0.7:0.1 --friction 0.1:0.5:0.1 --no-maps -q --no-progress -o $(B)/zipdata/bench-sweep.h5
	$(Q)$(BIN)/seat-pipeline --body paper --recline 90:180:0.005 --no-maps -q --no-progress -o $(B)/zipdata/no-repeats.h5
	$(Q)$(BIN)/seat-pipeline --body paper,male-p50,male-p95 --posture normal,erected --recline 90:180:3 --tilt 0.3:0.7:0.1 --friction 0.1:0.5:0.1 --grid-mm 5 -q --no-progress -o $(B)/zipdata/maps-5mm.h5
	$(Q)$(B)/zip_measure -r 5 $(B)/zipdata/bench-sweep.h5 $(B)/zipdata/no-repeats.h5 $(B)/zipdata/maps-5mm.h5
	$(Q)rm -rf $(B)/zipdata

$(B)/zip_measure: tests/tools/zip_measure.c $(B)/config.mk
	$(Q)$(CC) $(ALL_CFLAGS) $(LINK_FLAGS) -o $@ $< $(HDF5_LIBS) $(DEFLATE_LIBS) $(ZLIB_LIBS) -lm -lpthread

calibrate: all
	$(Q)$(BIN)/seat-calibrate --datasets datasets -o datasets/spine-segments.csv

FUZZ_CC ?= clang
fuzz: $(B)/config.mk
	$(Q)command -v $(FUZZ_CC) >/dev/null || $(MAKE) -s deps DEB_PKGS="$(FUZZ_PKGS)"
	$(Q)sh tests/tools/fuzz.sh "$(FUZZ_CC)" "$(FUZZ_SECONDS)" "$(INC) $(GSL_CFLAGS) $(HDF5_CFLAGS)" "$(LDLIBS_FUZZ)" "$(LIB_SRC) $(CXX_SRC)"

# --- manual -----------------------------------------------------------------
# A page per program from its --help (help2man, docs/man/make-page.sh) and
# docs/man/seatsim.7 for the stream and the archive.
MAN1 = $(PROGS:$(BIN)/%=$(B)/man/%.1)
MAN7 = $(B)/man/seatsim.7
man: $(MAN1) $(MAN7)

$(B)/man/%.1: $(BIN)/% docs/man/%.h2m docs/man/make-page.sh docs/man/help-filter.sh
	@mkdir -p $(dir $@)
	$(Q)sh docs/man/make-page.sh $< $@

$(B)/man/seatsim.7: docs/man/seatsim.7
	@mkdir -p $(dir $@)
	$(Q)cp $< $@

readme: $(PROGS)
	$(Q)sh docs/man/readme-help.sh $(BIN) README.md

# --- install ----------------------------------------------------------------
install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 \
	  $(DESTDIR)$(MANDIR)/man7 $(DESTDIR)$(DATADIR) $(DESTDIR)$(DOCDIR)
	install -m 755 $(PROGS) $(DESTDIR)$(BINDIR)
	install -m 644 $(MAN1) $(DESTDIR)$(MANDIR)/man1
	install -m 644 $(MAN7) $(DESTDIR)$(MANDIR)/man7
	cp -R datasets/. $(DESTDIR)$(DATADIR)/
	install -m 644 README.md docs/*.md $(DESTDIR)$(DOCDIR)
	cp -R docs/img $(DESTDIR)$(DOCDIR)/

uninstall:
	rm -f $(PROGS:$(BIN)/%=$(DESTDIR)$(BINDIR)/%)
	rm -f $(MAN1:$(B)/man/%=$(DESTDIR)$(MANDIR)/man1/%) $(DESTDIR)$(MANDIR)/man7/seatsim.7
	rm -rf $(DESTDIR)$(DATADIR) $(DESTDIR)$(DOCDIR)

clean:
	rm -rf build build-asan bin results/*.tmp

help:
	@sed -n '2,13p' Makefile
