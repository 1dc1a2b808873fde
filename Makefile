# wheelhouse - manoeuvring documents from the ABS Guide's model.
#
#   make            build build/wheelhouse
#   make run        install missing packages (as root), build, run the main job
#                   (results, assessment and poster of the sample in output/)
#   make test       the whole suite, then again under ASan+UBSan
#   make bench      timings and solver counts of the sample's manoeuvres
#   make man        the COMMANDS section of man/wheelhouse.1 from the
#                   command table (make test checks it is up to date)
#   make install    PREFIX=/usr/local DESTDIR= (program, data, man pages)
#   make clean

CC      ?= gcc
PREFIX  ?= /usr/local
BUILD   ?= build

WARN    := -Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes \
           -Wmissing-prototypes -Wno-unused-parameter
OPT     ?= -O2 -g
PKGS    := yaml-0.1 libcjson cairo pangocairo pangoft2 fontconfig spng
CFLAGS_ALL = -std=c17 -D_POSIX_C_SOURCE=200809L $(WARN) $(OPT) -Isrc \
           $(shell pkg-config --cflags $(PKGS) 2>/dev/null) $(CFLAGS)
LIBS    := $(shell pkg-config --libs $(PKGS) 2>/dev/null) \
           -lsundials_cvode -lsundials_kinsol -lsundials_nvecserial \
           -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm
TESTLIBS := $(shell pkg-config --libs cmocka 2>/dev/null)

LIB_SRC  := $(sort $(filter-out src/cli/main.c,$(wildcard src/*/*.c)))
LIB_OBJ  := $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o)
MAIN_OBJ := $(BUILD)/obj/cli/main.o
UNIT_SRC := $(sort $(wildcard tests/unit/test_*.c tests/accept/test_*.c))
UNIT_BIN := $(patsubst tests/%.c,$(BUILD)/tests/%,$(UNIT_SRC))

.PHONY: all deps run test test-build bench install clean golden-update man

all: $(BUILD)/wheelhouse

deps:
	@sh scripts/deps.sh

$(BUILD)/obj/%.o: src/%.c
	@mkdir -p $(dir $@)
	@echo "  CC      $@"
	@$(CC) $(CFLAGS_ALL) -MMD -MP -c $< -o $@

$(BUILD)/wheelhouse: $(MAIN_OBJ) $(LIB_OBJ)
	@echo "  LINK    $@"
	@$(CC) $(CFLAGS_ALL) $(LDFLAGS) -o $@ $^ $(LIBS)

$(BUILD)/tests/%: tests/%.c $(LIB_OBJ)
	@mkdir -p $(dir $@)
	@echo "  LINK    $@"
	@$(CC) $(CFLAGS_ALL) -Itests -MMD -MP -MF $@.d -MT $@ $(LDFLAGS) -o $@ $< $(LIB_OBJ) $(LIBS) $(TESTLIBS)

test-build: $(BUILD)/wheelhouse $(UNIT_BIN)

# What each object and test binary includes, as the compiler found it
# (-MMD -MP): a changed header rebuilds only what includes it.
-include $(LIB_OBJ:.o=.d) $(MAIN_OBJ:.o=.d) $(UNIT_BIN:=.d)

# The main job: simulate, assess and draw the poster of the bundled sample
# into output/.
run: deps
	@$(MAKE) --no-print-directory all
	$(BUILD)/wheelhouse run samples/abs-vlcc.yaml -o output/abs-vlcc

# Plain build, then the same suite with AddressSanitizer and UBSan.
test: deps
	@$(MAKE) --no-print-directory test-build
	@$(MAKE) --no-print-directory BUILD=build/asan \
		OPT="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
		LDFLAGS="-fsanitize=address,undefined" test-build
	@sh tests/run.sh build build/asan

# Rewrite tests/golden/ from the current code (look at the PNGs first).
golden-update: deps
	@$(MAKE) --no-print-directory $(BUILD)/tests/accept/test_golden
	WH_GOLDEN_UPDATE=1 WHEELHOUSE_FONT_CACHE=$(CURDIR)/build/fontcache \
		$(BUILD)/tests/accept/test_golden

bench: deps
	@$(MAKE) --no-print-directory all
	$(BUILD)/wheelhouse bench samples/abs-vlcc.yaml

# The manual's command list, from the command table.
man: $(BUILD)/wheelhouse
	sh scripts/man-commands.sh $(BUILD)/wheelhouse

install: $(BUILD)/wheelhouse
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/wheelhouse/samples \
		$(DESTDIR)$(PREFIX)/share/wheelhouse/fonts $(DESTDIR)$(PREFIX)/share/wheelhouse/templates \
		$(DESTDIR)$(PREFIX)/share/man/man1 $(DESTDIR)$(PREFIX)/share/man/man5 \
		$(DESTDIR)$(PREFIX)/share/doc/wheelhouse
	install -m 755 $(BUILD)/wheelhouse $(DESTDIR)$(PREFIX)/bin/wheelhouse
	install -m 644 samples/*.yaml $(DESTDIR)$(PREFIX)/share/wheelhouse/samples/
	install -m 644 fonts/*.ttf fonts/LICENSE-DejaVu.txt $(DESTDIR)$(PREFIX)/share/wheelhouse/fonts/
	install -m 644 templates/*.yaml $(DESTDIR)$(PREFIX)/share/wheelhouse/templates/
	install -m 644 man/*.1 $(DESTDIR)$(PREFIX)/share/man/man1/
	install -m 644 man/*.5 $(DESTDIR)$(PREFIX)/share/man/man5/
	install -m 644 LICENSE docs/*.md docs/*.json $(DESTDIR)$(PREFIX)/share/doc/wheelhouse/

clean:
	rm -rf build
