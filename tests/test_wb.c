/* test_wb.c -- the support library: option parsing refuses every kind of bad
 * input with one clear line, and data files appear whole or not at all. */
#define _XOPEN_SOURCE 700
#include "wb_check.h"
#include "wb_cmd.h"
#include "wb_gnuplot.h"
#include "wb_data.h"
#include "wb_memprobe.h"
#include "wb_opts.h"
#include "wb_test.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *const noise_choices[] = {"colored", "white", NULL};
static double alpha;
static long d;
static int noise;
static const char *out, *dest;
static int quiet;
static const wb_prog prog = {"hcs", "--alpha A", "test program"};

static wb_opt opts[] = {
    {"alpha", WB_OPT_REAL, &alpha, "", "restitution", 0, 1, 1, 0, NULL, 0},
    {"d", WB_OPT_INT, &d, "", "dimension", 2, 3, 0, 0, NULL, 0},
    {"noise", WB_OPT_CHOICE, &noise, "", "noise", 0, 0, 0, 0, noise_choices, 0},
    {"out", WB_OPT_PATH, &out, "", "file", 0, 0, 0, 0, NULL, 0},
    {"dest", WB_OPT_OUTPUT, &dest, "", "file to write", 0, 0, 0, 0, NULL, 0},
    {"quiet", WB_OPT_FLAG, &quiet, "", "no progress", 0, 0, 0, 0, NULL, 0},
};
enum { NOPTS = sizeof opts / sizeof opts[0] };

/* Parse a NULL-terminated argument list; the error line goes to err. */
static int parse(char *err, const char *first, ...)
{
    char *argv[16] = {(char *)"hcs"};
    int argc = 1;
    va_list ap;
    va_start(ap, first);
    for (const char *a = first; a && argc < 15; a = va_arg(ap, const char *)) argv[argc++] = (char *)a;
    va_end(ap);
    argv[argc] = NULL;
    alpha = 0.9;
    d = 2;
    noise = 0;
    out = dest = NULL;
    quiet = 0;
    err[0] = '\0';
    return wb_opts_parse(&prog, opts, NOPTS, argc, argv, err, 256);
}

static void test_opts__valid_values__are_converted(void **state)
{
    (void)state;
    char err[256];
    assert_int_equal(parse(err, "--alpha", "0.85", "--d=3", "--noise", "white", "--out", "x.tsv", NULL), WB_OPTS_OK);
    assert_rel_close(alpha, 0.85, WB_TOL_EXACT);
    assert_int_equal(d, 3);
    assert_int_equal(noise, 1);
    assert_string_equal(out, "x.tsv");
    assert_int_equal(opts[0].given, 1);
    assert_int_equal(quiet, 0);
    assert_int_equal(parse(err, "--quiet", "--d", "3", NULL), WB_OPTS_OK); /* a flag takes no value */
    assert_int_equal(quiet, 1);
    assert_int_equal(d, 3);
    assert_int_equal(parse(err, "--quiet", "x", NULL), WB_OPTS_ERROR);
}

static void test_opts__defaults__are_kept_when_not_given(void **state)
{
    (void)state;
    char err[256];
    assert_int_equal(parse(err, NULL), WB_OPTS_OK);
    assert_rel_close(alpha, 0.9, WB_TOL_EXACT);
    assert_int_equal(opts[0].given, 0);
}

/* Each bad input gives exactly the documented one-line message. */
static void expect_error(const char *want, const char *a, const char *b)
{
    char err[256];
    assert_int_equal(parse(err, a, b, NULL), WB_OPTS_ERROR);
    assert_string_equal(err, want);
}

static void test_opts__bad_input__one_clear_line(void **state)
{
    (void)state;
    expect_error("hcs: --alpha: 1.5 is outside (0, 1]", "--alpha", "1.5");
    expect_error("hcs: --alpha: 0 is outside (0, 1]", "--alpha", "0");
    expect_error("hcs: --alpha: -0.5 is outside (0, 1]", "--alpha", "-0.5");
    expect_error("hcs: --alpha: '0.8x' is not a number (valid (0, 1])", "--alpha", "0.8x");
    expect_error("hcs: --alpha: '' is not a number (valid (0, 1])", "--alpha", "");
    expect_error("hcs: --alpha: 'nan' is not a finite number (valid (0, 1])", "--alpha", "nan");
    expect_error("hcs: --alpha: 'inf' is not a finite number (valid (0, 1])", "--alpha", "inf");
    expect_error("hcs: --d: 4 is outside [2, 3]", "--d", "4");
    expect_error("hcs: --d: '2.5' is not an integer (valid [2, 3])", "--d", "2.5");
    expect_error("hcs: --d: ' 3' is not an integer (valid [2, 3])", "--d", " 3");
    expect_error("hcs: --alpha: ' 0.5' is not a number (valid (0, 1])", "--alpha", " 0.5");
    expect_error("hcs: --alpha: '0x0.8p0' is not a number (valid (0, 1])", "--alpha", "0x0.8p0");
    expect_error("hcs: --noise: 'pink' is not one of colored, white", "--noise", "pink");
    expect_error("hcs: --quality: 'best' is not one of quick, paper", "--quality", "best");
    expect_error("hcs: --bogus: unknown option (see --help)", "--bogus", NULL);
    expect_error("hcs: --alpha: a value is missing", "--alpha", NULL);
    expect_error("hcs: 'extra': unexpected argument (see --help)", "extra", NULL);
    expect_error("hcs: --out: the value is empty", "--out", "");
    expect_error("hcs: --dest: '/nonexistent-dir/x.tsv': its directory '/nonexistent-dir' does not exist", "--dest", "/nonexistent-dir/x.tsv");
    expect_error("hcs: --dest: '/tmp': is a directory", "--dest", "/tmp");
    expect_error("hcs: --dest: '/etc/passwd/x': its directory '/etc/passwd' does not exist", "--dest", "/etc/passwd/x");
    expect_error("hcs: --dest: the value is empty", "--dest", "");
}

/* Issue 29: the word of an unknown short option is named (with the
 * double-dash hint), a repeated option is refused, 1e9 is an integer, an
 * integer range is printed as integers, an output that is a device or a
 * link is refused, and "coloured" is "colored". */
static void test_opts__issue29__messages_and_refusals(void **state)
{
    (void)state;
    char err[256];
    expect_error("hcs: -alpha: unknown option (options take two dashes: --alpha)", "-alpha", "0.8");
    assert_int_equal(parse(err, "--alpha", "0.7", "--alpha", "0.8", NULL), WB_OPTS_ERROR);
    assert_string_equal(err, "hcs: --alpha: given twice (the second time as '0.8'); give it once");
    expect_error("hcs: --quiet: given twice (the second time as ''); give it once", "--quiet", "--quiet");
    expect_error("hcs: --d: '3.5e0' is not an integer (valid [2, 3])", "--d", "3.5e0");
    expect_error("hcs: --d: 3e1 is outside [2, 3]", "--d", "3e1");
    expect_error("hcs: --dest: '/dev/null': is a character device: the workbench writes a file whole, to a temporary renamed over it, which would replace it (give a path that is a regular file or does not exist yet)",
                 "--dest", "/dev/null");
    assert_int_equal(parse(err, "--d", "3e0", NULL), WB_OPTS_OK);
    assert_int_equal(d, 3);
    assert_int_equal(parse(err, "--noise", "coloured", NULL), WB_OPTS_OK);
    assert_int_equal(noise, 0);
    assert_int_equal(parse(err, "--noise", "colored", NULL), WB_OPTS_OK);
    assert_int_equal(noise, 0);
    expect_error("hcs: --noise: 'colouredx' is not one of colored, white", "--noise", "colouredx");
    assert_int_equal(wb_same_file("a/../x.tsv", "x.tsv"), 0);   /* a/ does not exist: not provably one file */
    assert_int_equal(wb_same_file("./x.tsv", "x.tsv"), 1);
}

/* A file to write is accepted where it can be written; a file to read
 * (WB_OPT_PATH) is not checked by the parser. */
static void test_opts__output__accepted_in_a_writable_directory(void **state)
{
    (void)state;
    char err[256];
    assert_int_equal(parse(err, "--dest", "new-file.tsv", NULL), WB_OPTS_OK);
    assert_string_equal(dest, "new-file.tsv");
    assert_int_equal(parse(err, "--dest", "/tmp/x.tsv", NULL), WB_OPTS_OK);
    assert_int_equal(parse(err, "--dest", "/tmp/", NULL), WB_OPTS_ERROR); /* a directory */
    assert_int_equal(parse(err, "--out", "/nonexistent-dir/x", NULL), WB_OPTS_OK);
}

static void test_opts__help_and_version__are_recognised(void **state)
{
    (void)state;
    char err[256];
    assert_int_equal(parse(err, "--help", NULL), WB_OPTS_HELP);
    assert_int_equal(parse(err, "--version", NULL), WB_OPTS_VERSION);
}

static int file_exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static void test_data__commit__writes_whole_file_and_no_temporary(void **state)
{
    (void)state;
    char dir[] = "/tmp/wbtestXXXXXX", path[256], tmp[300], line[256];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/x.tsv", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    wb_data *f = wb_data_open(path, "a test file");
    wb_data_columns(f, "a\tb");
    double row[2] = {1.0, 0.1};
    wb_data_row(f, row, 2);
    assert_false(file_exists(path)); /* nothing on disk before the commit */
    assert_int_equal(wb_data_commit(f), 0);
    assert_true(file_exists(path));
    assert_false(file_exists(tmp));
    FILE *in = fopen(path, "r");
    int header = 0, rows = 0, wall = 0;
    while (fgets(line, sizeof line, in)) {
        if (line[0] == '#') header++; else rows++;
        if (strncmp(line, "# wall_time_s:", 14) == 0) wall = 1;
        if (line[0] != '#') assert_string_equal(line, "1\t0.10000000000000001\n");
    }
    fclose(in);
    assert_true(header >= 5);
    assert_int_equal(rows, 1);
    assert_true(wall);
    remove(path);
    rmdir(dir);
}

static void test_data__failed_commit__leaves_nothing(void **state)
{
    (void)state;
    wb_data *f = wb_data_open("/nonexistent-dir/x.tsv", "cannot be written");
    wb_data_columns(f, "a");
    assert_int_equal(wb_data_commit(f), -1);
    assert_false(file_exists("/nonexistent-dir/x.tsv.tmp"));
    wb_data_discard(NULL);
}

/* A data file and its script are written both or neither: a script that
 * cannot be written takes the data with it. */
static void test_cmd__commit__data_and_script_both_or_neither(void **state)
{
    (void)state;
    char dir[] = "/tmp/wb-commit-XXXXXX", data[64], gp[64];
    assert_non_null(mkdtemp(dir));
    snprintf(data, sizeof data, "%s/x.tsv", dir);
    snprintf(gp, sizeof gp, "%s/x.gp", dir);
    wb_data *f = wb_data_open(data, "the data of a figure");
    wb_gp *g = wb_gp_open("/nonexistent-dir/x.gp", "/nonexistent-dir/x", "a script that cannot be written");
    assert_int_equal(wb_cmd_commit(f, g), 1);
    assert_false(file_exists(data));
    assert_false(file_exists("/nonexistent-dir/x.gp"));
    f = wb_data_open(data, "the data of a figure");       /* and both, when both can be written */
    g = wb_gp_open(gp, "x", "a script");
    assert_int_equal(wb_cmd_commit(f, g), 0);
    assert_true(file_exists(data));
    assert_true(file_exists(gp));
    assert_int_equal(remove(data), 0);
    assert_int_equal(remove(gp), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* A run whose data cannot be written leaves the files of an earlier run as
 * they were -- the script too, although it could have been written. */
static void test_cmd__failed_commit__keeps_the_earlier_files(void **state)
{
    (void)state;
    char dir[] = "/tmp/wb-keep-XXXXXX", sub[64], data[96], gp[96], tmp[128], line[64];
    assert_non_null(mkdtemp(dir));
    snprintf(sub, sizeof sub, "%s/sub", dir);
    assert_int_equal(mkdir(sub, 0700), 0);
    snprintf(data, sizeof data, "%s/x.tsv", sub);
    snprintf(gp, sizeof gp, "%s/x.gp", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", gp);
    FILE *old = fopen(gp, "w");
    assert_non_null(old);
    fputs("OLD\n", old);
    fclose(old);
    wb_data *f = wb_data_open(data, "the data of a figure");
    wb_gp *g = wb_gp_open(gp, "x", "a script that could be written");
    assert_int_equal(rmdir(sub), 0);                 /* the data's directory goes away during the run */
    assert_int_equal(wb_cmd_commit(f, g), 1);
    FILE *in = fopen(gp, "r");
    assert_non_null(in);
    assert_non_null(fgets(line, sizeof line, in));
    fclose(in);
    assert_string_equal(line, "OLD\n");
    assert_false(file_exists(tmp));
    assert_int_equal(remove(gp), 0);
    assert_int_equal(rmdir(dir), 0);
}

static void test_check__status__follows_tolerance(void **state)
{
    (void)state;
    assert_true(wb_check_agrees(1.0 + 1e-13, 1.0, 1e-12));
    assert_false(wb_check_agrees(1.0 + 1e-11, 1.0, 1e-12));
    assert_true(wb_check_agrees(1e-13, 0.0, 1e-12)); /* absolute at a zero reference */
    assert_false(wb_check_agrees(NAN, 1.0, 1.0));   /* NaN never passes */
    assert_string_equal(wb_status_name(WB_ERRATUM), "ERRATUM");
}

/* The test helpers themselves: an infinite result must not pass a
 * relative comparison (rtol * inf is inf), a NaN passes none. */
static void test_helpers__closeness__refuses_infinity_and_nan(void **state)
{
    (void)state;
    assert_true(wb_rel_close(1.0 + 1e-13, 1.0, 1e-12));
    assert_false(wb_rel_close(1.0 + 1e-11, 1.0, 1e-12));
    assert_false(wb_rel_close(INFINITY, 1.0, 1e-3));
    assert_false(wb_rel_close(1.0, -INFINITY, 1.0));
    assert_false(wb_rel_close(INFINITY, -INFINITY, 1.0));
    assert_true(wb_rel_close(INFINITY, INFINITY, 0.0));
    assert_false(wb_rel_close(NAN, NAN, 1.0));
    assert_true(wb_abs_close(0.5, 0.25, 0.25));
    assert_false(wb_abs_close(INFINITY, 1.0, 1e300));
    assert_true(wb_abs_close(-INFINITY, -INFINITY, 0.0));
    assert_false(wb_abs_close(NAN, 0.0, 1.0));
}

/* Sattolo's algorithm gives one cycle through all n (following next from 0
 * comes back after exactly n steps, every index once), and every such cycle:
 * for n = 3 the two cycles 0-1-2 and 0-2-1 each about half the time -- a
 * fixed rotation i -> i + 1 would pass the first test and fail this one. */
static void test_memprobe__random_cycle__is_one_uniform_cycle(void **state)
{
    (void)state;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    static size_t next[1000];
    static const size_t ns[] = {1, 2, 3, 10, 1000};
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        size_t n = ns[k], seen = 0, x = 0;
        static unsigned char hit[1000];
        memset(hit, 0, sizeof hit);
        wb_random_cycle(next, n, rng);
        do { assert_true(next[x] < n); assert_false(hit[x]); hit[x] = 1; seen++; x = next[x]; } while (x != 0);
        assert_int_equal(seen, n);
    }
    int forward = 0, trials = 4000;
    for (int t = 0; t < trials; t++) { wb_random_cycle(next, 3, rng); forward += next[0] == 1; }
    assert_true(fabs(forward - 0.5 * trials) < 4.0 * sqrt(0.25 * trials)); /* binomial, 4 sigma */
    gsl_rng_free(rng);
}

/* The probe refuses what it cannot measure (NaN), and measures a small
 * array (a positive, finite time; how long is not a test's business). */
static void test_memprobe__load_ns__refuses_bad_arguments(void **state)
{
    (void)state;
    assert_true(isnan(wb_load_ns(4096, 0, 1e3, 1)));
    assert_true(isnan(wb_load_ns(4096, 17, 1e3, 1)));
    assert_true(isnan(wb_load_ns(63, 1, 1e3, 1)));
    assert_true(isnan(wb_load_ns(4 * 64, 8, 1e3, 1)));  /* fewer lines than chains */
    assert_true(isnan(wb_load_ns(4096, 1, 0.0, 1)));
    double ns = wb_load_ns(4096, 4, 1e4, 1);
    assert_true(isfinite(ns) && ns > 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_opts__valid_values__are_converted),
        cmocka_unit_test(test_opts__defaults__are_kept_when_not_given),
        cmocka_unit_test(test_opts__issue29__messages_and_refusals),
        cmocka_unit_test(test_opts__bad_input__one_clear_line),
        cmocka_unit_test(test_opts__output__accepted_in_a_writable_directory),
        cmocka_unit_test(test_opts__help_and_version__are_recognised),
        cmocka_unit_test(test_data__commit__writes_whole_file_and_no_temporary),
        cmocka_unit_test(test_data__failed_commit__leaves_nothing),
        cmocka_unit_test(test_cmd__commit__data_and_script_both_or_neither),
        cmocka_unit_test(test_cmd__failed_commit__keeps_the_earlier_files),
        cmocka_unit_test(test_check__status__follows_tolerance),
        cmocka_unit_test(test_helpers__closeness__refuses_infinity_and_nan),
        cmocka_unit_test(test_memprobe__random_cycle__is_one_uniform_cycle),
        cmocka_unit_test(test_memprobe__load_ns__refuses_bad_arguments),
    };
    return cmocka_run_group_tests_name("wb support library", tests, NULL, NULL);
}
