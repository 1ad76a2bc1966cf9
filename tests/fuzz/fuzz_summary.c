/* fuzz_summary.c -- libFuzzer harness: the readers of the name<TAB>value
 * summary files users pass between machines: `ed merge` (cmd_merge of
 * ed_main.c, included with its main renamed, which calls ed_merge.c: its
 * structure-factor reader and, for summaries, wb_summary_read) and
 * wb_summary_read alone (repro's reader, src/wb_summary.c).  Input: up to four files separated by form
 * feeds ('\f'); each is written to a temporary file, then merged, and the
 * first is read by wb_summary_parse (an accepted summary holds only finite
 * values, names of letters, digits and _, errors >= 0; a refusal is one line
 * naming the file).  Support code: explains no physics. */
#define main ed_program_main
#include "ed_main.c"
#undef main
#include "fuzz.h"
#include "wb_summary.h"

#include <sys/stat.h>

static char dir[64];

static void cleanup(void)
{
    for (int k = 0; k < 4; k++) {
        char p[96];
        snprintf(p, sizeof p, "%s/%d.tsv", dir, k);
        remove(p);
    }
    rmdir(dir);
}

static void init(void)
{
    if (dir[0]) return;
    snprintf(dir, sizeof dir, "/tmp/fuzz-summary-%ld", (long)getpid());
    mkdir(dir, 0700);
    atexit(cleanup);
    if (!freopen("/dev/null", "w", stdout)) abort();   /* the merged summary */
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 65536) return 0;
    init();
    char path[4][96], *argv[6] = {"merge"};
    int nf = 0;
    size_t start = 0;
    for (size_t i = 0; i <= size && nf < 4; i++) {
        if (i < size && data[i] != '\f') continue;
        snprintf(path[nf], sizeof path[nf], "%s/%d.tsv", dir, nf);
        FILE *f = fopen(path[nf], "wb");
        if (!f) abort();
        if (i > start) fwrite(data + start, 1, i - start, f);
        fclose(f);
        argv[nf + 1] = path[nf];
        nf++;
        start = i + 1;
    }
    argv[nf + 1] = NULL;
    cmd_merge(nf + 1, argv);
    static wb_summary s;
    char why[1400] = "";
    if (wb_summary_parse(path[0], &s, why, sizeof why) == 0) {
        if (s.n == 0 || s.n > WB_SUMMARY_MAX) abort();
        for (size_t q = 0; q < s.n; q++) {          /* what the strict reader accepts (issue 29) */
            size_t l = strlen(s.name[q]);
            if (!isfinite(s.value[q]) || l == 0 || strspn(s.name[q], "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != l) abort();
            if (l > 4 && !strcmp(s.name[q] + l - 4, "_err") && s.value[q] < 0.0) abort();
        }
        (void)wb_summary_get(&s, "s");
    } else if (!why[0] || strchr(why, '\n') || strncmp(why, path[0], strlen(path[0]))) {
        abort();                                     /* one line, starting with the file's name */
    }
    for (int k = 0; k < nf; k++) remove(path[k]);
    return 0;
}
