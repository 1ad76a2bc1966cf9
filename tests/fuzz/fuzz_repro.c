/* fuzz_repro.c -- libFuzzer harness: repro's validation of what it reads:
 * its folder reader (wb_summary_glob_ex over DIR/x.tsv, the strict
 * wb_summary_parse behind it), its refusal of two summaries of one box
 * (rep_same_box) and of a summary that describes no box (rep_box_fault),
 * and its check of a modes table's rows (wb_table_read, rep_sf_init,
 * modes_fault) -- the functions of repro_main.c (chapter 7),
 * included with its main renamed.  Input: up to three summaries and one
 * modes table, separated by form feeds ('\f'); the summaries go to DIR/0..2.tsv,
 * the table to DIR/k/m.tsv.  What is accepted must hold what the checks
 * promise: every value finite, errors >= 0, counts integral, a refusal one
 * line naming a file.  Support code: explains no physics. */
#define main repro_program_main
#include "repro_main.c"
#undef main
#include "fuzz.h"

#include <math.h>
#include <sys/stat.h>

static char dir[64];

static void path_of(char *p, size_t len, int k)
{
    if (k < 3) snprintf(p, len, "%s/%d.tsv", dir, k);
    else snprintf(p, len, "%s/k/m.tsv", dir);
}

static void cleanup(void)
{
    char p[128];
    for (int k = 0; k < 4; k++) { path_of(p, sizeof p, k); remove(p); }
    snprintf(p, sizeof p, "%s/k", dir);
    rmdir(p);
    rmdir(dir);
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), t = strlen(tail);
    return n > t && !strcmp(s + n - t, tail);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 65536) return 0;
    if (!dir[0]) {
        snprintf(dir, sizeof dir, "/tmp/fuzz-repro-%ld", (long)getpid());
        mkdir(dir, 0700);
        char k[96];
        snprintf(k, sizeof k, "%s/k", dir);
        mkdir(k, 0700);
        atexit(cleanup);
    }
    char p[128];
    for (int k = 0; k < 4; k++) { path_of(p, sizeof p, k); remove(p); }
    int nf = 0;
    size_t start = 0;
    for (size_t i = 0; i <= size && nf < 4; i++) {
        if (i < size && data[i] != '\f') continue;
        path_of(p, sizeof p, nf);
        FILE *f = fopen(p, "wb");
        if (!f) abort();
        if (i > start) fwrite(data + start, 1, i - start, f);
        fclose(f);
        nf++;
        start = i + 1;
    }
    char pattern[96], why[1400] = "";
    snprintf(pattern, sizeof pattern, "%s/*.tsv", dir);
    wb_summary *s = NULL;
    long n = wb_summary_glob_ex(pattern, &s, why, sizeof why);
    if (n < 0 && (!why[0] || strchr(why, '\n') || !strstr(why, dir))) abort();   /* one line, naming the file */
    for (long j = 0; j < n; j++) {
        if (s[j].n == 0 || s[j].n > WB_SUMMARY_MAX) abort();
        for (size_t q = 0; q < s[j].n; q++) {
            double v = s[j].value[q];
            if (!isfinite(v)) abort();
            if ((ends_with(s[j].name[q], "_err") || ends_with(s[j].name[q], "_chi2")) && v < 0.0) abort();
            if ((!strcmp(s[j].name[q], "N") || !strcmp(s[j].name[q], "samples")) && !(v >= 1.0 && v == floor(v))) abort();
            for (size_t r = 0; r < q; r++) if (!strcmp(s[j].name[q], s[j].name[r])) abort();
        }
        for (long i = 0; i < j; i++) (void)rep_same_box(&s[i], &s[j]);
    }
    /* repro's load refuses a summary that does not describe a box (rep_box_fault): the
     * modes table is read only beside one that does */
    if (n > 0 && nf == 4 && !rep_box_fault(&s[0])) {                        /* the modes table, checked as load_modes does */
        rep_sf_box b;
        memset(&b, 0, sizeof b);
        path_of(p, sizeof p, 3);
        int d = (int)wb_summary_get(&s[0], "d");
        if (wb_table_read(p, &b.t) == 0) {
            if ((d == 2 || d == 3) && rep_sf_init(&b, &s[0]) == REP_OK) {
                long row = 0;
                if (!modes_fault(&b, &row))
                    for (long r = 0; r < b.t.rows; r++) {
                        if (!(rep_sf_k(&b, r) > 0.0)) abort();
                        for (int e = 0; e < REP_NSF; e++) if (!isfinite(rep_sf_val(&b, r, e)) || !(rep_sf_err(&b, r, e) >= 0.0)) abort();
                    }
                else if (row < 1 || row > b.t.rows) abort();
            }
            wb_table_free(&b.t);
        }
    }
    free(s);
    return 0;
}
