/* fuzz_table.c -- libFuzzer harness: the numeric-table reader behind
 * repro's structure factors (wb_table_read, src/wb_table.c: the ed --modes
 * files of Section @sec:ed-modes that users pass between machines).  Input: one
 * file, written to a temporary file and read.  An accepted table has at
 * least one row, 1 to 64 columns and at most 1e6 rows, every value can be
 * read, and its first row has as many fields as tabs plus one (no empty
 * field, no NUL byte was passed over); a refused one leaves no table.
 * Support code: explains no physics. */
#define _POSIX_C_SOURCE 200809L
#include "fuzz.h"
#include "wb_table.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static char path[64];

static void cleanup(void) { remove(path); }

/* The fields of the first line that is not a comment or blank, counted by
 * its tabs; -1 when the line holds a NUL byte. */
static int first_row_fields(const uint8_t *data, size_t size)
{
    size_t i = 0;
    while (i < size && (data[i] == '#' || data[i] == '\n'))   /* comments and blank lines */
        while (i < size && data[i++] != '\n') {}
    int fields = 1;
    for (; i < size && data[i] != '\n'; i++) {
        if (data[i] == '\0') return -1;
        fields += data[i] == '\t';
    }
    return fields;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 65536) return 0;
    if (!path[0]) {
        snprintf(path, sizeof path, "/tmp/fuzz-table-%ld.tsv", (long)getpid());
        atexit(cleanup);   /* (the one-line refusals go to stderr: make fuzz closes it, -close_fd_mask) */
    }
    FILE *f = fopen(path, "wb");
    if (!f) abort();
    if (size) fwrite(data, 1, size, f);
    fclose(f);
    wb_table t;
    if (wb_table_read(path, &t) == 0) {
        if (t.rows < 1 || t.rows > 1000000L || t.cols < 1 || t.cols > 64 || !t.v) abort();
        if (t.cols != first_row_fields(data, size)) abort();   /* a field skipped or split */
        volatile double sum = 0.0;
        for (long r = 0; r < t.rows; r++)
            for (int c = 0; c < t.cols; c++) sum += wb_table_at(&t, r, c);   /* every value is inside the table */
        (void)sum;
        wb_table_free(&t);
    } else if (t.v || t.rows || t.cols) {
        abort();
    }
    return 0;
}
