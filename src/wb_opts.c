/* wb_opts.c -- see wb_opts.h.  Support code: explains no physics. */
#define _POSIX_C_SOURCE 200809L
#include "wb_opts.h"

#include <ctype.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static const char *const quality_choices[] = {"quick", "paper", NULL};

/* The run's provenance, filled by wb_opts_parse_or_exit. */
static struct {
    const wb_prog *prog;
    const wb_opt *opts;
    size_t n;
    int argc;
    char **argv;
    int quality;
    struct timespec start;
    char *note;
} run = {NULL, NULL, 0, 0, NULL, 0, {0, 0}, NULL};

/* The shortest %g form that reads back as x exactly: 0.85, not
 * 0.84999999999999998; 4294967295, not 4.29497e+09. */
static void fmt_real(char *buf, size_t len, double x)
{
    for (int p = 6; p <= 17; p++) {
        snprintf(buf, len, "%.*g", p, x);
        if (strtod(buf, NULL) == x) return;
    }
}

/* Format a range end, "inf" for an unbounded one. */
static void fmt_end(char *buf, size_t len, double x)
{
    if (isinf(x))
        snprintf(buf, len, "%sinf", x < 0 ? "-" : "");
    else
        fmt_real(buf, len, x);
}

/* "(0, 1]" and the like. */
static void fmt_range(char *buf, size_t len, const wb_opt *o)
{
    char a[32], b[32];
    fmt_end(a, sizeof a, o->lo);
    fmt_end(b, sizeof b, o->hi);
    if (o->kind == WB_OPT_INT) {                 /* [1, 1000000000], not [1, 1e+09] */
        if (isfinite(o->lo)) snprintf(a, sizeof a, "%.0f", o->lo);
        if (isfinite(o->hi)) snprintf(b, sizeof b, "%.0f", o->hi);
    }
    snprintf(buf, len, "%c%s, %s%c", o->lo_open ? '(' : '[', a, b, o->hi_open ? ')' : ']');
}

static int in_range(const wb_opt *o, double x)
{
    if (o->lo_open ? !(x > o->lo) : !(x >= o->lo)) return 0;
    if (o->hi_open ? !(x < o->hi) : !(x <= o->hi)) return 0;
    return 1;
}

static void fmt_choices(char *buf, size_t len, const char *const *c)
{
    buf[0] = '\0';
    for (size_t i = 0; c[i]; i++) {
        size_t used = strlen(buf);
        snprintf(buf + used, len - used, "%s%s", i ? ", " : "", c[i]);
    }
}

int wb_output_kind(const char *path, char *why, size_t len)
{
    struct stat st;
    if (lstat(path, &st) != 0 || S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) return 0;
    const char *what = S_ISLNK(st.st_mode) ? "a symbolic link" : S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISCHR(st.st_mode) ? "a character device"
                       : S_ISBLK(st.st_mode) ? "a block device" : S_ISSOCK(st.st_mode) ? "a socket" : "not a regular file";
    snprintf(why, len, "is %s: the workbench writes a file whole, to a temporary renamed over it, which would replace %s "
                       "(give a path that is a regular file or does not exist yet)", what, S_ISLNK(st.st_mode) ? "the link, not its target" : "it");
    return -1;
}

/* A file to be written at path (or files whose names start with it): not a
 * directory, and its directory exists and takes new files.  0, or -1 with
 * the reason in why. */
static int check_output(const char *path, char *why, size_t len)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) { snprintf(why, len, "is a directory"); return -1; }
    if (wb_output_kind(path, why, len)) return -1;
    const char *slash = strrchr(path, '/');
    char dir[4096];
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == path) snprintf(dir, sizeof dir, "/");
    else snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) { snprintf(why, len, "its directory '%s' does not exist", dir); return -1; }
    if (access(dir, W_OK | X_OK) != 0) { snprintf(why, len, "its directory '%s' is not writable", dir); return -1; }
    return 0;
}

/* A number as a person writes it: no leading blank (strtod and strtol skip
 * it, so " 1" would pass while "1 " does not) and no hexadecimal ("0x10",
 * which strtod reads as 16). */
static int plain_number(const char *s)
{
    return s[0] != '\0' && !isspace((unsigned char)s[0]) && !strpbrk(s, "xX");
}

/* A choice as typed against its name, the British and the American
 * spelling of "colour" taken as one word (the programs name the noise of
 * chapters 2 and 5 "colored" and "coloured"; both are accepted everywhere). */
static int same_word(const char *arg, const char *choice)
{
    while (*arg && *choice) {
        if (!strncmp(arg, "colou", 5) && !strncmp(choice, "colo", 4) && choice[4] != 'u') { arg += 5; choice += 4; continue; }
        if (!strncmp(arg, "colo", 4) && arg[4] != 'u' && !strncmp(choice, "colou", 5)) { arg += 4; choice += 5; continue; }
        if (*arg++ != *choice++) return 0;
    }
    return *arg == *choice;
}

/* Convert and check one value; 0 on success, else err is filled. */
static int set_value(const char *pname, wb_opt *o, const char *arg, char *err, size_t errlen)
{
    char range[96];
    switch (o->kind) {
    case WB_OPT_REAL: {
        char *end;
        errno = 0;
        double x = strtod(arg, &end);
        if (end == arg || *end != '\0' || !plain_number(arg)) {
            fmt_range(range, sizeof range, o);
            snprintf(err, errlen, "%s: --%s: '%s' is not a number (valid %s)", pname, o->name, arg, range);
            return -1;
        }
        if (!isfinite(x)) {
            fmt_range(range, sizeof range, o);
            snprintf(err, errlen, "%s: --%s: '%s' is not a finite number (valid %s)", pname, o->name, arg, range);
            return -1;
        }
        if (!in_range(o, x)) {
            fmt_range(range, sizeof range, o);
            snprintf(err, errlen, "%s: --%s: %s is outside %s", pname, o->name, arg, range);
            return -1;
        }
        *(double *)o->value = x;
        return 0;
    }
    case WB_OPT_INT: {
        char *end;
        errno = 0;
        long x = strtol(arg, &end, 10);
        if (end != arg && (*end == 'e' || *end == 'E' || *end == '.') && plain_number(arg)) {  /* 1e9, 2.0: an integer all the same */
            double y = strtod(arg, &end);
            if (*end == '\0' && isfinite(y) && y == floor(y) && fabs(y) < 9.2e18) { x = (long)y; errno = 0; }
            else end = (char *)arg;
        }
        if (end == arg || *end != '\0' || errno == ERANGE || !plain_number(arg)) {
            fmt_range(range, sizeof range, o);
            snprintf(err, errlen, "%s: --%s: '%s' is not an integer (valid %s)", pname, o->name, arg, range);
            return -1;
        }
        if (!in_range(o, (double)x)) {
            fmt_range(range, sizeof range, o);
            snprintf(err, errlen, "%s: --%s: %s is outside %s", pname, o->name, arg, range);
            return -1;
        }
        *(long *)o->value = x;
        return 0;
    }
    case WB_OPT_CHOICE:
        for (int i = 0; o->choices[i]; i++)
            if (same_word(arg, o->choices[i])) {
                *(int *)o->value = i;
                return 0;
            }
        fmt_choices(range, sizeof range, o->choices);
        snprintf(err, errlen, "%s: --%s: '%s' is not one of %s", pname, o->name, arg, range);
        return -1;
    case WB_OPT_PATH:
        if (arg[0] == '\0') {
            snprintf(err, errlen, "%s: --%s: the value is empty", pname, o->name);
            return -1;
        }
        *(const char **)o->value = arg;
        return 0;
    case WB_OPT_OUTPUT: {
        char why[8400];
        if (arg[0] == '\0') {
            snprintf(err, errlen, "%s: --%s: the value is empty", pname, o->name);
            return -1;
        }
        if (check_output(arg, why, sizeof why)) {
            snprintf(err, errlen, "%s: --%s: '%s': %s", pname, o->name, arg, why);
            return -1;
        }
        *(const char **)o->value = arg;
        return 0;
    }
    case WB_OPT_FLAG:
        *(int *)o->value = 1;
        return 0;
    }
    return -1;
}

int wb_opts_parse(const wb_prog *prog, wb_opt *opts, size_t n, int argc, char **argv,
                  char *err, size_t errlen)
{
    const char *pname = prog->name;
    struct option *lo = calloc(n + 4, sizeof *lo);
    if (!lo) {
        snprintf(err, errlen, "%s: out of memory", pname);
        return WB_OPTS_ERROR;
    }
    for (size_t i = 0; i < n; i++) {
        lo[i].name = opts[i].name;
        lo[i].has_arg = opts[i].kind == WB_OPT_FLAG ? no_argument : required_argument;
        lo[i].val = 1000 + (int)i;
        opts[i].given = 0;
    }
    lo[n] = (struct option){"help", no_argument, NULL, 'h'};
    lo[n + 1] = (struct option){"version", no_argument, NULL, 'V'};
    lo[n + 2] = (struct option){"quality", required_argument, NULL, 'Q'};
    wb_opt quality = {"quality", WB_OPT_CHOICE, &run.quality, "", "", 0, 0, 0, 0,
                      quality_choices, 0};
    int status = WB_OPTS_OK;
    opterr = 0;
    optind = 0; /* GNU: full re-initialisation, so tests may parse repeatedly */
    for (;;) {
        int at = optind > 0 ? optind : 1;        /* the word getopt reads (a short option cluster keeps optind on it) */
        int c = getopt_long(argc, argv, ":", lo, NULL);
        if (c == -1) break;
        if (c == 'h') { status = WB_OPTS_HELP; break; }
        if (c == 'V') { status = WB_OPTS_VERSION; break; }
        if (c == 'Q') {
            if (set_value(pname, &quality, optarg, err, errlen)) { status = WB_OPTS_ERROR; break; }
            continue;
        }
        if (c == ':') {
            snprintf(err, errlen, "%s: %s: a value is missing", pname, argv[optind - 1]);
            status = WB_OPTS_ERROR;
            break;
        }
        if (c == '?') {
            const char *w = at < argc ? argv[at] : argv[optind - 1];
            size_t k = 0;                        /* -alpha: the option --alpha with one dash */
            while (w[0] == '-' && w[1] != '-' && k < n && strncmp(w + 1, opts[k].name, strcspn(w + 1, "="))) k++;
            if (w[0] == '-' && w[1] != '-' && k < n && strlen(opts[k].name) == strcspn(w + 1, "="))
                snprintf(err, errlen, "%s: %s: unknown option (options take two dashes: --%s)", pname, w, opts[k].name);
            else
                snprintf(err, errlen, "%s: %s: unknown option (see --help)", pname, w);
            status = WB_OPTS_ERROR;
            break;
        }
        wb_opt *o = &opts[c - 1000];
        if (o->given) {
            snprintf(err, errlen, "%s: --%s: given twice (the second time as '%s'); give it once", pname, o->name,
                     o->kind == WB_OPT_FLAG ? "" : optarg);
            status = WB_OPTS_ERROR;
            break;
        }
        if (set_value(pname, o, optarg, err, errlen)) { status = WB_OPTS_ERROR; break; }
        o->given = 1;
    }
    if (status == WB_OPTS_OK && optind < argc) {
        snprintf(err, errlen, "%s: '%s': unexpected argument (see --help)", pname, argv[optind]);
        status = WB_OPTS_ERROR;
    }
    free(lo);
    return status;
}

/* The current value of an option, as text. */
static void fmt_value(char *buf, size_t len, const wb_opt *o)
{
    switch (o->kind) {
    case WB_OPT_REAL: fmt_real(buf, len, *(const double *)o->value); break;
    case WB_OPT_INT: snprintf(buf, len, "%ld", *(const long *)o->value); break;
    case WB_OPT_CHOICE: snprintf(buf, len, "%s", o->choices[*(const int *)o->value]); break;
    case WB_OPT_FLAG: snprintf(buf, len, "%s", *(const int *)o->value ? "on" : "off"); break;
    case WB_OPT_PATH:
    case WB_OPT_OUTPUT: {
        const char *s = *(const char *const *)o->value;
        snprintf(buf, len, "%s", s ? s : "(none)");
        break;
    }
    }
}

void wb_opts_help(FILE *out, const wb_prog *prog, const wb_opt *opts, size_t n)
{
    fprintf(out, "usage: %s %s\n\n%s\n\noptions:\n", prog->name, prog->usage, prog->purpose);
    for (size_t i = 0; i < n; i++) {
        const wb_opt *o = &opts[i];
        char val[64], range[96];
        fmt_value(val, sizeof val, o);
        if (o->kind == WB_OPT_CHOICE)
            fmt_choices(range, sizeof range, o->choices);
        else if (o->kind == WB_OPT_PATH)
            snprintf(range, sizeof range, "a file path");
        else if (o->kind == WB_OPT_OUTPUT)
            snprintf(range, sizeof range, "a path in a writable directory");
        else if (o->kind == WB_OPT_FLAG)
            snprintf(range, sizeof range, "a flag, no value");
        else
            fmt_range(range, sizeof range, o);
        fprintf(out, "  --%-14s %s%s%s%s\n  %16s default %s; valid %s\n", o->name, o->help,
                o->unit[0] ? " [" : "", o->unit, o->unit[0] ? "]" : "", "", val, range);
    }
    fprintf(out, "  --%-14s %s\n  %16s default quick; valid quick, paper\n", "quality",
             "quality tier recorded in data headers", "");
    fprintf(out, "  --%-14s %s\n  --%-14s %s\n", "help", "print this help and exit",
            "version", "print the git revision and exit");
}

void wb_opts_parse_or_exit(const wb_prog *prog, wb_opt *opts, size_t n, int argc, char **argv)
{
    char err[16384];                             /* a path of PATH_MAX and the reason after it */
    clock_gettime(CLOCK_MONOTONIC, &run.start);
    int st = wb_opts_parse(prog, opts, n, argc, argv, err, sizeof err);
    if (st == WB_OPTS_HELP) {
        wb_opts_help(stdout, prog, opts, n);
        exit(0);
    }
    if (st == WB_OPTS_VERSION) {
        printf("%s %s\n", prog->name, wb_revision);
        exit(0);
    }
    if (st == WB_OPTS_ERROR) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    for (size_t i = 0; i < n; i++) {             /* two outputs in one file: one would be lost */
        if (opts[i].kind != WB_OPT_OUTPUT || !opts[i].given) continue;
        const char *p = *(const char *const *)opts[i].value, *other = wb_same_output(p, opts, i, NULL);
        if (other) {
            fprintf(stderr, "%s: --%s: '%s' is also the --%s file: each output needs a file of its own\n", prog->name, opts[i].name, p, other);
            exit(2);
        }
    }
    /* A write past a file-size limit (ulimit -f) then fails with EFBIG and
     * gets the one-line message of wb_stage, instead of killing the run. */
    signal(SIGXFSZ, SIG_IGN);
    run.prog = prog;
    run.opts = opts;
    run.n = n;
    run.argc = argc;
    run.argv = argv;
}

void wb_opts_refuse(const char *option, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: --%s: ", run.prog ? run.prog->name : "wb", option);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(2);
}

void wb_opts_refuse_unused(const wb_opt *o, int used, const char *why, ...)
{
    if (!o->given || used) return;
    char val[256];
    fmt_value(val, sizeof val, o);              /* the shortest exact form: as typed */
    va_list ap;
    fprintf(stderr, "%s: --%s: %s has no effect ", run.prog ? run.prog->name : "wb", o->name, val);
    va_start(ap, why);
    vfprintf(stderr, why, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(2);
}

void wb_opts_write_params(FILE *out, const wb_opt *opts, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char val[256];
        fmt_value(val, sizeof val, &opts[i]);
        fprintf(out, "# param: --%s = %s%s\n", opts[i].name, val,
                opts[i].given == WB_OPT_SAVED ? " (the saved run's)" : opts[i].given ? "" : " (default)");
    }
}

const char *wb_run_program(void) { return run.prog ? run.prog->name : "unknown"; }
const char *wb_run_quality(void) { return quality_choices[run.quality]; }

double wb_run_seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - run.start.tv_sec) + 1e-9 * (double)(now.tv_nsec - run.start.tv_nsec);
}

void wb_run_write_provenance(FILE *out)
{
    fprintf(out, "# program: %s\n# revision: %s\n# quality: %s\n# command:", wb_run_program(),
            wb_revision, wb_run_quality());
    for (int i = 0; i < run.argc; i++) fprintf(out, " %s", run.argv[i]);
    fputc('\n', out);
    if (run.note) fprintf(out, "# %s\n", run.note);
    const char *seed = "none";
    char buf[64];
    for (size_t i = 0; i < run.n; i++)
        if (strcmp(run.opts[i].name, "seed") == 0) {
            fmt_value(buf, sizeof buf, &run.opts[i]);
            seed = buf;
        }
    fprintf(out, "# seed: %s\n", seed);
    if (run.opts) wb_opts_write_params(out, run.opts, run.n);
}

void wb_run_note(const char *note)
{
    free(run.note);
    run.note = note ? strdup(note) : NULL;
}

size_t wb_run_command(char *buf, size_t len)
{
    size_t used = 0;
    if (len) buf[0] = '\0';
    for (int i = 0; i < run.argc; i++) {
        int w = snprintf(buf + used, used < len ? len - used : 0, "%s%s", i ? " " : "", run.argv[i]);
        used += (size_t)w;
    }
    return used;
}

int wb_opt_check_number(const wb_opt *o, double x, char *why, size_t len)
{
    char range[96];
    fmt_range(range, sizeof range, o);
    if (o->kind == WB_OPT_CHOICE) {
        long nc = 0;
        while (o->choices[nc]) nc++;
        if (!(x >= 0 && x < (double)nc && x == floor(x))) { snprintf(why, len, "%.17g is not a choice of --%s (0 .. %ld)", x, o->name, nc - 1); return -1; }
        return 0;
    }
    if (o->kind != WB_OPT_REAL && o->kind != WB_OPT_INT) { snprintf(why, len, "--%s holds no number", o->name); return -1; }
    if (!isfinite(x) || !in_range(o, x)) { snprintf(why, len, "--%s = %.17g is outside %s", o->name, x, range); return -1; }
    if (o->kind == WB_OPT_INT && x != floor(x)) { snprintf(why, len, "--%s = %.17g is not an integer", o->name, x); return -1; }
    return 0;
}

int wb_same_file(const char *a, const char *b)
{
    if (strcmp(a, b) == 0) return 1;
    struct stat sa, sb;
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    const char *ba = strrchr(a, '/'), *bb = strrchr(b, '/');
    ba = ba ? ba + 1 : a;
    bb = bb ? bb + 1 : b;
    if (strcmp(ba, bb) != 0) return 0;
    char da[4096], db[4096];
    snprintf(da, sizeof da, "%.*s", ba == a ? 1 : (int)(ba - a), ba == a ? "." : a);
    snprintf(db, sizeof db, "%.*s", bb == b ? 1 : (int)(bb - b), bb == b ? "." : b);
    return stat(da, &sa) == 0 && stat(db, &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

const char *wb_same_output(const char *path, const wb_opt *opts, size_t n, const wb_opt *self)
{
    for (size_t i = 0; i < n; i++) {
        const char *p = &opts[i] != self && opts[i].kind == WB_OPT_OUTPUT && opts[i].given ? *(const char *const *)opts[i].value : NULL;
        if (p && wb_same_file(path, p)) return opts[i].name;
    }
    return NULL;
}

void wb_opt_format(const wb_opt *o, char *buf, size_t len) { fmt_value(buf, len, o); }
