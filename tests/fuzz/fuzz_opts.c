/* fuzz_opts.c -- libFuzzer harness: the option layer, through the entry
 * point every program uses (wb_opts_parse), with ed's real run-option
 * table (ed_main.c is included, its main renamed; run_opts_init builds the
 * table) and a table that has an option of every kind, with open and closed
 * ranges.  Input: a table selector byte, then the arguments separated by
 * newlines.  Each accepted parse is also printed back by wb_opts_help and
 * wb_opts_write_params.
 * Support code: explains no physics. */
#define main ed_program_main
#include "ed_main.c"
#undef main
#include "fuzz.h"

static double f_real = 0.5, f_open = 1.0;
static long f_int = 3;
static int f_choice = 0, f_flag = 0;
static const char *f_path = NULL, *f_out = NULL;
static const char *const f_choices[] = {"one", "two", "three", NULL};
static wb_opt all_kinds[] = {
    {"real", WB_OPT_REAL, &f_real, "", "a closed range", 0, 1, 0, 0, NULL, 0},
    {"open", WB_OPT_REAL, &f_open, "m", "an open range", 0, HUGE_VAL, 1, 1, NULL, 0},
    {"int", WB_OPT_INT, &f_int, "", "an integer", -5, 4294967295.0, 0, 0, NULL, 0},
    {"choice", WB_OPT_CHOICE, &f_choice, "", "a choice", 0, 0, 0, 0, f_choices, 0},
    {"path", WB_OPT_PATH, &f_path, "", "a file to read", 0, 0, 0, 0, NULL, 0},
    {"out", WB_OPT_OUTPUT, &f_out, "", "a file to write", 0, 0, 0, 0, NULL, 0},
    {"flag", WB_OPT_FLAG, &f_flag, "", "a flag", 0, 0, 0, 0, NULL, 0},
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 4096) return 0;
    static run_opts ed_opts;                     /* ed's run options, their defaults set anew for every input */
    run_opts_init(&ed_opts);
    wb_opt *opts = data[0] & 1 ? all_kinds : ed_opts.table;
    size_t n = data[0] & 1 ? sizeof all_kinds / sizeof all_kinds[0] : N_RUN_OPTS;
    for (size_t i = 0; i < n; i++)               /* no pointer into an earlier input survives */
        if (opts[i].kind == WB_OPT_PATH || opts[i].kind == WB_OPT_OUTPUT) *(const char **)opts[i].value = NULL;
    char *text = malloc(size);
    if (!text) return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    char *argv[66] = {"ed"};
    int argc = 1;
    for (char *p = text; argc < 65;) {
        argv[argc++] = p;
        char *nl = strchr(p, '\n');
        if (!nl) break;
        *nl = '\0';
        p = nl + 1;
    }
    argv[argc] = NULL;
    static const wb_prog prog = {"fuzz", "[OPTIONS]", "the option layer under a fuzzer"};
    char err[512];
    int st = wb_opts_parse(&prog, opts, n, argc, argv, err, sizeof err);
    if (st == WB_OPTS_ERROR && (strlen(err) == 0 || strchr(err, '\n'))) abort();   /* one line, never empty */
    if (st == WB_OPTS_OK) {
        FILE *null = fopen("/dev/null", "w");
        if (null) { wb_opts_help(null, &prog, opts, n); wb_opts_write_params(null, opts, n); fclose(null); }
    }
    for (size_t i = 0; i < n; i++)
        if (opts[i].kind == WB_OPT_PATH || opts[i].kind == WB_OPT_OUTPUT) *(const char **)opts[i].value = NULL;
    free(text);
    return 0;
}
