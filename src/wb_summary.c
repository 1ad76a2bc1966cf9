/* wb_summary.c -- see wb_summary.h.  Support code: explains no physics. */
#define _POSIX_C_SOURCE 200809L
#include "wb_summary.h"
#include "wb_opts.h"

#include <errno.h>
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Names that count things: a non-negative integer (positive where a run
 * needs one).  (cellsA and wallsA count too, but ed merge averages them as
 * estimates: 2.9999999999999996 is a merged summary's 3.)  The rest of the workbench's summary convention: X_err and
 * X_chi2 are >= 0, plateau is 0 or 1. */
static const char *const counts_positive[] = {"d", "N", "samples", "collisions", "collisions_measured", "realizations", NULL};
static const char *const counts[] = {"seed", "representation", "peak_rss_kb", NULL};

static int listed(const char *name, const char *const *list)
{
    for (int i = 0; list[i]; i++) if (!strcmp(name, list[i])) return 1;
    return 0;
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), t = strlen(tail);
    return n > t && !strcmp(s + n - t, tail);
}

/* The value of one name<TAB>value line is one the convention allows: NULL, or why not. */
static const char *value_fault(const char *name, double v)
{
    if (!isfinite(v)) return "is not a finite number";
    if ((ends_with(name, "_err") || ends_with(name, "_chi2")) && v < 0.0) return "is negative (an error or a chi^2)";
    if (listed(name, counts_positive) && !(v >= 1.0 && v == floor(v))) return "is not a positive integer (a count)";
    if (listed(name, counts) && !(v >= 0.0 && v == floor(v))) return "is not a non-negative integer (a count)";
    if (!strcmp(name, "plateau") && v != 0.0 && v != 1.0) return "is not 0 or 1 (the plateau flag)";
    return NULL;
}

int wb_summary_parse(const char *path, wb_summary *s, char *why, size_t wlen)
{
    FILE *in = fopen(path, "r");
    if (!in) { snprintf(why, wlen, "%s: cannot read: %s", path, strerror(errno)); return -1; }
    size_t plen = strlen(path);
    if (plen >= sizeof s->path) plen = sizeof s->path - 1;
    memcpy(s->path, path, plen);
    s->path[plen] = '\0';
    s->n = 0;
    s->quality[0] = '\0';
    s->params[0] = '\0';
    size_t pused = 0;
    char line[1100];
    long lineno = 0;
    int rc = 0;
#define FAIL(...) do { int w_ = snprintf(why, wlen, "%s:%ld: ", path, lineno); snprintf(why + (w_ < (int)wlen ? w_ : 0), w_ < (int)wlen ? wlen - (size_t)w_ : wlen, __VA_ARGS__); rc = -1; } while (0)
    while (rc == 0 && fgets(line, sizeof line, in)) {
        lineno++;
        size_t len = strlen(line);
        if (len == 0 || line[len - 1] != '\n') {
            if (len == sizeof line - 1) FAIL("a line longer than %zu characters", sizeof line - 2);
            else if (strlen(line) != len || memchr(line, '\0', len)) FAIL("a NUL byte");
            else FAIL("the last line has no end (a file cut short, or still being written)");
            break;
        }
        line[--len] = '\0';
        if (memchr(line, '\0', len)) { FAIL("a NUL byte"); break; }
        if (line[0] == '#') {
            if (!strncmp(line, "# quality: ", 11)) snprintf(s->quality, sizeof s->quality, "%.15s", line + 11);
            if (!strncmp(line, "# param: ", 9) && pused + len + 2 < sizeof s->params) {
                memcpy(s->params + pused, line + 9, len - 9);
                pused += len - 9;
                s->params[pused++] = '\n';
                s->params[pused] = '\0';
            }
            continue;
        }
        if (len == 0) { FAIL("an empty line (not name<TAB>value)"); break; }
        char *tab = strchr(line, '\t'), *end;
        if (!tab) { FAIL("'%.40s' is not a name<TAB>value line", line); break; }
        *tab = '\0';
        const char *name = line, *val = tab + 1;
        size_t nl = strlen(name);
        if (nl == 0 || nl >= sizeof s->name[0] || strspn(name, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != nl) {
            FAIL("'%.60s' is not a name (letters, digits, _; at most %zu)", name, sizeof s->name[0] - 1);
            break;
        }
        if (strchr(val, '\t')) { FAIL("%s: more than one value (an extra column)", name); break; }
        errno = 0;
        double v = strtod(val, &end);
        if (end == val || *end != '\0' || val[0] == ' ' || strpbrk(val, "xX")) { FAIL("%s: '%.40s' is not a number", name, val); break; }
        const char *fault = errno == ERANGE && fabs(v) > 1.0 ? "is out of the range of a double" : value_fault(name, v);
        if (fault) { FAIL("%s = %.40s %s", name, val, fault); break; }
        for (size_t q = 0; q < s->n; q++)
            if (!strcmp(s->name[q], name)) { FAIL("%s appears twice", name); break; }
        if (rc) break;
        if (s->n == WB_SUMMARY_MAX) { FAIL("more than %d name<TAB>value lines", WB_SUMMARY_MAX); break; }
        memcpy(s->name[s->n], name, nl + 1);
        s->value[s->n++] = v;
    }
#undef FAIL
    if (rc == 0 && ferror(in)) { snprintf(why, wlen, "%s: cannot read: %s", path, strerror(errno)); rc = -1; }
    fclose(in);
    if (rc == 0 && s->n == 0) { snprintf(why, wlen, "%s: %s", path, lineno ? "holds no name<TAB>value line" : "is empty"); rc = -1; }
    return rc;
}

int wb_summary_read(const char *path, wb_summary *s)
{
    char why[1400];
    if (wb_summary_parse(path, s, why, sizeof why) == 0) return 0;
    fprintf(stderr, "%s: %s\n", wb_run_program(), why);
    return -1;
}

double wb_summary_get(const wb_summary *s, const char *name)
{
    for (size_t i = 0; i < s->n; i++)
        if (strcmp(s->name[i], name) == 0) return s->value[i];
    return NAN;
}

long wb_summary_glob_ex(const char *pattern, wb_summary **out, char *why, size_t wlen)
{
    glob_t g;
    *out = NULL;
    int rc = glob(pattern, 0, NULL, &g);
    if (rc == GLOB_NOMATCH) return 0;
    if (rc != 0) { snprintf(why, wlen, "%s: cannot list the files", pattern); return -1; }
    wb_summary *s = calloc(g.gl_pathc ? g.gl_pathc : 1, sizeof *s);
    if (!s) snprintf(why, wlen, "out of memory for %zu summaries", g.gl_pathc);
    long n = 0;
    for (size_t i = 0; s && i < g.gl_pathc; i++) {
        if (wb_summary_parse(g.gl_pathv[i], &s[n], why, wlen)) {  /* one bad file is named, not hidden by the good ones */
            free(s);
            globfree(&g);
            return -1;
        }
        n++;
    }
    globfree(&g);
    *out = s;
    return s ? n : -1;
}

long wb_summary_glob(const char *pattern, wb_summary **out)
{
    char why[1400];
    long n = wb_summary_glob_ex(pattern, out, why, sizeof why);
    if (n < 0) fprintf(stderr, "%s: %s\n", wb_run_program(), why);
    return n;
}
