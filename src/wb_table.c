/* wb_table.c -- see wb_table.h.  Support code: explains no physics. */
#include "wb_table.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WB_TABLE_MAX_COLS 64
#define WB_TABLE_MAX_ROWS 1000000L
#define WB_TABLE_MAX_LINE 8192   /* bytes of a line, its '\n' and the terminating NUL included */

/* One line of in into buf (WB_TABLE_MAX_LINE bytes, its '\n' kept, NUL-
 * terminated): its length; 0 at the end of the file; -1 when it is longer
 * than 8191 characters or holds a NUL byte (what fgets cannot tell).  A
 * comment line ('#') may be of any length: its tail is skipped. */
static long table_line(FILE *in, char *buf)
{
    long n = 0;
    int ch;
    while ((ch = getc(in)) != EOF) {
        if (n == WB_TABLE_MAX_LINE - 1 || ch == '\0') {
            if (n == 0 || buf[0] != '#') return -1;
            while (ch != '\n' && (ch = getc(in)) != EOF) {}
            break;
        }
        buf[n++] = (char)ch;
        if (ch == '\n') break;
    }
    buf[n] = '\0';
    return n;
}

void wb_table_free(wb_table *t)
{
    free(t->v);
    t->v = NULL;
    t->rows = 0;
    t->cols = 0;
}

int wb_table_read(const char *path, wb_table *t)
{
    t->rows = 0, t->cols = 0, t->v = NULL;
    FILE *in = fopen(path, "r");
    if (!in) { fprintf(stderr, "%s: cannot open\n", path); return -1; }
    char line[WB_TABLE_MAX_LINE];
    long cap = 0, lineno = 0, n;
    const char *why = NULL;
    while (!why && (n = table_line(in, line)) != 0) {
        lineno++;
        if (n < 0) { why = "a line longer than 8191 characters or with a NUL byte"; break; }
        if (line[0] == '#' || line[0] == '\n') continue;
        double row[WB_TABLE_MAX_COLS];
        int c = 0;
        char *p = line, *end;
        while (*p && *p != '\n') {
            if (c == WB_TABLE_MAX_COLS) { why = "more than 64 columns"; break; }
            row[c] = strtod(p, &end);   /* which would skip blanks: a field may not start with one */
            if (end == p || isspace((unsigned char)*p) || (*end != '\t' && *end != '\n' && *end != '\0')) { why = "a field that is not a number"; break; }
            c++;
            p = *end == '\t' ? end + 1 : end;
            if (*end == '\t' && (*p == '\n' || *p == '\0')) { why = "an empty last field"; break; }
        }
        if (why) break;
        if (t->cols == 0) t->cols = c;
        if (c != t->cols) { why = "rows of different lengths"; break; }
        if (t->rows == WB_TABLE_MAX_ROWS) { why = "more than 1e6 rows"; break; }
        if (t->rows == cap) {
            cap = cap ? 2 * cap : 64;
            double *grown = realloc(t->v, (size_t)cap * (size_t)t->cols * sizeof *grown);
            if (!grown) { why = "out of memory"; break; }
            t->v = grown;
        }
        memcpy(t->v + t->rows * t->cols, row, (size_t)c * sizeof *row);
        t->rows++;
    }
    fclose(in);
    if (!why && t->rows == 0) why = "no data row";
    if (why) {
        fprintf(stderr, "%s: line %ld: %s\n", path, lineno, why);
        wb_table_free(t);
        return -1;
    }
    return 0;
}
