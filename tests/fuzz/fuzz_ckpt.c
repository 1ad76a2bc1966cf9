/* fuzz_ckpt.c -- libFuzzer harness: the checkpoint reader of `ed --resume`
 * -- wb_ckpt_verify (the envelope: header, build identity, length, crc32),
 * then the run options and ed_sim_load (the state), as ed_resume_read of
 * ed_resume.c does (Section @sec:ed-program).  Input: a mode byte, then a file.  Mode
 * even: the file as it is (the envelope is fuzzed).  Mode odd: the file is
 * the payload, wrapped in a correct envelope for this build (a crafted or
 * buggy checkpoint with a good crc: ed_sim_load's own checks are fuzzed).
 * Support code: explains no physics. */
#define _POSIX_C_SOURCE 200809L
#include "ed.h"
#include "fuzz.h"
#include "wb_ckpt.h"
#include "wb_opts.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N_SETUP 15 /* the run options and the CPU time before the state (ed_main.c, ed_resume.c) */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > (1 << 20)) return 0;
    const unsigned char *file = data + 1;
    size_t n = size - 1;
    unsigned char *wrapped = NULL;
    if (data[0] & 1) {                             /* a correct envelope around the input */
        char head[256];
        int hl = snprintf(head, sizeof head, "hcs-workbench checkpoint 1 ed revision=%s layout=%08lx bytes=%zu\n",
                          wb_revision, ed_state_layout() & 0xffffffffUL, n);
        wrapped = malloc((size_t)hl + n + 15);
        if (!wrapped) return 0;
        memcpy(wrapped, head, (size_t)hl);
        if (n) memcpy(wrapped + hl, file, n);
        unsigned long c = wb_crc32(wrapped, (size_t)hl + n);
        char tail[16];
        snprintf(tail, sizeof tail, "crc32=%08lx\n", c);
        memcpy(wrapped + hl + n, tail, 15);
        file = wrapped;
        n = (size_t)hl + n + 15;
    }
    size_t off = 0, len = 0;
    char why[512];
    int rc = wb_ckpt_verify(file, n, "ed", ed_state_layout(), &off, &len, why, sizeof why);
    if (rc == 0 && (off > n || len > n - off)) abort();   /* the payload lies inside the file */
    if (rc != 0 && (why[0] == '\0' || strchr(why, '\n'))) abort();
    if ((data[0] & 1) && rc != 0) abort();                /* a correct envelope is accepted */
    if (rc == 0 && len > N_SETUP * sizeof(double)) {
        FILE *f = fmemopen((void *)(file + off + N_SETUP * sizeof(double)), len - N_SETUP * sizeof(double), "rb");
        if (f) {
            ed_sim *s = ed_sim_load(f, why, sizeof why);
            fclose(f);
            if (s) ed_sim_free(s);
            else if (why[0] == '\0' || strchr(why, '\n')) abort();
        }
    }
    free(wrapped);
    return 0;
}
