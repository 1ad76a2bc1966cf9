/* wb_table.h -- read a numeric TSV data file (the body of a wb_data file:
 * '#' lines skipped, blank lines end nothing, every other line a row of
 * tab-separated numbers).  Support code: explains no physics. */
#ifndef WB_TABLE_H
#define WB_TABLE_H

#include <stddef.h>

typedef struct {
    long rows;
    int cols;   /* columns of the first row; every row must have as many */
    double *v;  /* v[r * cols + c] */
} wb_table;

/* Read path into t (free with wb_table_free).  0 on success; -1 with one
 * line on stderr naming the file when it cannot be read, holds no row, has a
 * field that is not a number (an empty one, or one that starts with a blank,
 * included), a line longer than 8191 characters or with a NUL byte, rows of
 * different lengths, or more than 64 columns or 1e6 rows. */
int wb_table_read(const char *path, wb_table *t);
void wb_table_free(wb_table *t);
static inline double wb_table_at(const wb_table *t, long r, int c) { return t->v[r * t->cols + c]; }

#endif
