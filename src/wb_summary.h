/* wb_summary.h -- read "name<TAB>value" summary files (the output of ed and
 * of ed --out / ed merge), their '#' header lines giving the tier and the
 * run's options.
 * Support code: explains no physics. */
#ifndef WB_SUMMARY_H
#define WB_SUMMARY_H

#include <stddef.h>

#define WB_SUMMARY_MAX 256 /* names a summary may hold; a longer one is refused */

typedef struct {
    char path[512];
    size_t n;
    char name[WB_SUMMARY_MAX][48];
    double value[WB_SUMMARY_MAX];
    char quality[16];      /* the "# quality:" header (quick, paper), "" when none */
    char params[4096];     /* the "# param: --X = V" header lines, without "# param: ", one a line */
} wb_summary;

/* Read path into s, strictly (a reader checks what it takes in):
 * '#' lines are the header; every other line is name<TAB>value, the name of
 * letters, digits and _, the value one finite number and nothing after it;
 * no name twice; the file ends with a newline (a summary cut short, or still
 * being written, is refused); X_err and X_chi2 are >= 0, the counts (d, N,
 * samples, collisions, collisions_measured, realizations: positive; seed,
 * representation, peak_rss_kb: >= 0) are integers, plateau
 * is 0 or 1.  0, or -1 with one sentence naming the file and the line in why.
 * Prints nothing. */
int wb_summary_parse(const char *path, wb_summary *s, char *why, size_t len);

/* wb_summary_parse, the reason on stderr ("PROGRAM: FILE:LINE: why"). */
int wb_summary_read(const char *path, wb_summary *s);

/* The value of name, or NAN when the summary has none. */
double wb_summary_get(const wb_summary *s, const char *name);

/* Read every file matching the glob pattern into a new array (*out, count
 * returned, 0 when none matches; free(*out) when done).  -1 with the reason
 * of the first file that does not read in why (the _ex form) or on stderr. */
long wb_summary_glob_ex(const char *pattern, wb_summary **out, char *why, size_t len);
long wb_summary_glob(const char *pattern, wb_summary **out);

#endif
