/*
 * fuzz.h - what the fuzz targets tests/fuzz/fuzz_<name>.c share.
 *
 * Each target is one libFuzzer entry point, LLVMFuzzerTestOneInput(),
 * feeding one input to one loader the way the program would and freeing
 * everything it got back (a leak is a failure).  Targets print nothing:
 * a loader's problems go into a wh_diag, which is freed unread.
 *
 * The same files build two ways:
 *   - `make fuzz`: with clang and -fsanitize=fuzzer,address,undefined
 *     into build/fuzz/fuzz_<name> (libFuzzer supplies main);
 *   - `make test-build`: with the project's compiler, linked with
 *     tests/fuzz/replay.c (a main that runs each file of the committed
 *     corpus once) into BUILD/tests/fuzz/replay_<name>, plain and under
 *     ASan+UBSan.
 *
 * WH_FUZZ_TOP (set by the Makefile) is the top of the source tree: the
 * sample vessel and the bundled templates are read from there.
 */
#ifndef WH_FUZZ_H
#define WH_FUZZ_H

#include <stddef.h>
#include <stdint.h>

#ifndef WH_FUZZ_TOP
#define WH_FUZZ_TOP "."
#endif

struct vsl_vessel;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The input as a NUL-terminated string (malloc'd; NULs inside kept). */
char *fuzz_text(const uint8_t *data, size_t size);
/* The input written to the file `name` in this process's own temporary
 * folder (made on first use under $WH_FUZZ_TMP, else /dev/shm when it
 * can be, else $TMPDIR or /tmp; removed at exit); its path, valid until
 * the next call.  Loaders that take a path read it there. */
const char *fuzz_file(const char *name, const uint8_t *data, size_t size);
/* That folder, made on first use, with a link to each bundled template
 * (templates/NAME.yaml), so that a template input may inherit one. */
const char *fuzz_dir(void);
/* samples/abs-vlcc.yaml, loaded once and kept for the process (the now
 * and results targets check against it). */
const struct vsl_vessel *fuzz_sample_vessel(void);

#endif
