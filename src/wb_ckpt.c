/* wb_ckpt.c -- see wb_ckpt.h.  Support code: explains no physics. */
#define _POSIX_C_SOURCE 200809L
#include "wb_ckpt.h"
#include "wb_data.h"
#include "wb_opts.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#define MAGIC "hcs-workbench checkpoint 1 "
#define TRAILER_LEN 15 /* "crc32=XXXXXXXX\n" */

static unsigned long crc_more(unsigned long c, const void *buf, size_t n)
{
    const unsigned char *p = buf;
    while (n > 0) {                       /* zlib takes uInt lengths */
        uInt k = n > 0x40000000u ? 0x40000000u : (uInt)n;
        c = crc32(c, p, k);
        p += k;
        n -= k;
    }
    return c & 0xffffffffUL;
}

unsigned long wb_crc32(const void *buf, size_t n) { return crc_more(crc32(0L, Z_NULL, 0), buf, n); }

int wb_ckpt_write(const char *path, const char *kind, unsigned long layout,
                  const void *payload, size_t len, char *why, size_t wlen)
{
    char head[512], tail[32];
    int hl = snprintf(head, sizeof head, MAGIC "%s revision=%s layout=%08lx bytes=%zu\n", kind, wb_revision, layout & 0xffffffffUL, len);
    if (hl < 0 || (size_t)hl >= sizeof head) { snprintf(why, wlen, "%s: the header is too long", path); return -1; }
    unsigned long crc = crc_more(wb_crc32(head, (size_t)hl), payload, len);
    snprintf(tail, sizeof tail, "crc32=%08lx\n", crc);
    char *all = malloc((size_t)hl + len + TRAILER_LEN);
    if (!all) { snprintf(why, wlen, "%s: out of memory", path); return -1; }
    memcpy(all, head, (size_t)hl);
    if (len) memcpy(all + hl, payload, len);
    memcpy(all + hl + len, tail, TRAILER_LEN);
    /* a unique temporary, synced, renamed, the directory synced */
    char r[256];
    int rc = wb_stage_ex(path, all, (size_t)hl + len + TRAILER_LEN, r, sizeof r);
    free(all);
    if (rc == 0) rc = wb_publish_ex(path, r, sizeof r);
    if (rc) snprintf(why, wlen, "%s: %s", path, r);
    return rc;
}

/* The value of "key=" in the header line [h, e): its text, or NULL. */
static const char *field(const char *h, const char *e, const char *key, size_t *vlen)
{
    size_t kl = strlen(key);
    for (const char *p = h; p + kl <= e; p++) {
        if ((p == h || p[-1] == ' ') && memcmp(p, key, kl) == 0) {
            const char *v = p + kl, *q = v;
            while (q < e && *q != ' ' && *q != '\n') q++;
            *vlen = (size_t)(q - v);
            return v;
        }
    }
    return NULL;
}

int wb_ckpt_verify(const unsigned char *buf, size_t n, const char *kind, unsigned long layout,
                   size_t *off, size_t *len, char *why, size_t wlen)
{
    const char *b = (const char *)buf;
    if (n == 0) { snprintf(why, wlen, "is empty"); return -1; }
    size_t ml = strlen(MAGIC), kl = strlen(kind);
    if (n < ml || memcmp(b, MAGIC, ml) != 0) {
        static const char old[] = "hcs-workbench ed checkpoint 1\n";
        if (n >= sizeof old - 1 && memcmp(b, old, sizeof old - 1) == 0)
            snprintf(why, wlen, "is a checkpoint of an older ed, without a checksum (finish it with that build)");
        else snprintf(why, wlen, "is not a checkpoint of the workbench");
        return -1;
    }
    const char *nl = memchr(b, '\n', n > 512 ? 512 : n);
    if (!nl) { snprintf(why, wlen, "is truncated or damaged (no header line)"); return -1; }
    const char *h = b + ml, *e = nl;
    if ((size_t)(e - h) < kl + 1 || memcmp(h, kind, kl) != 0 || h[kl] != ' ') {
        snprintf(why, wlen, "is not a checkpoint of %s", kind);
        return -1;
    }
    size_t hl = (size_t)(nl + 1 - b);
    if (n < hl + TRAILER_LEN) { snprintf(why, wlen, "is truncated (%zu bytes, no checksum at the end)", n); return -1; }
    /* the checksum first: a damaged header must not be read as another build's */
    const char *t = b + n - TRAILER_LEN;
    char hex[9];
    memcpy(hex, t + 6, 8);
    hex[8] = '\0';
    char *end;
    unsigned long want = strtoul(hex, &end, 16);
    if (memcmp(t, "crc32=", 6) != 0 || t[14] != '\n' || end != hex + 8 || strspn(hex, "0123456789abcdef") != 8) {
        snprintf(why, wlen, "is truncated or damaged (no checksum at the end)");
        return -1;
    }
    unsigned long got = wb_crc32(b, n - TRAILER_LEN);
    if (got != want) {
        snprintf(why, wlen, "is damaged: its crc32 is %08lx, the file says %08lx", got, want);
        return -1;
    }
    size_t vl;
    const char *v = field(h, e, "bytes=", &vl);
    size_t bytes = 0;
    int good = v && vl > 0 && vl < 20;
    for (size_t i = 0; good && i < vl; i++) {
        good = v[i] >= '0' && v[i] <= '9';
        bytes = 10 * bytes + (size_t)(v[i] - '0');
    }
    if (!good || bytes != n - hl - TRAILER_LEN) { snprintf(why, wlen, "is truncated or damaged (its length does not match its header)"); return -1; }
    v = field(h, e, "revision=", &vl);
    if (!v || vl != strlen(wb_revision) || memcmp(v, wb_revision, vl) != 0) {
        snprintf(why, wlen, "was written by another build (revision %.*s; this is %s): finish it with that build",
                 v ? (int)(vl > 64 ? 64 : vl) : 1, v ? v : "?", wb_revision);
        return -1;
    }
    char lay[16];
    snprintf(lay, sizeof lay, "%08lx", layout & 0xffffffffUL);
    v = field(h, e, "layout=", &vl);
    if (!v || vl != 8 || memcmp(v, lay, 8) != 0) {
        snprintf(why, wlen, "was written by a build with another state layout (%.*s; this build's %s)",
                 v ? (int)(vl > 16 ? 16 : vl) : 1, v ? v : "?", lay);
        return -1;
    }
    *off = hl;
    *len = bytes;
    return 0;
}

int wb_ckpt_read(const char *path, const char *kind, unsigned long layout, size_t max_bytes,
                 unsigned char **file, size_t *off, size_t *len, char *why, size_t wlen)
{
    *file = NULL;
    int fd = open(path, O_RDONLY | O_NONBLOCK);  /* a FIFO must not block the open (ed --resume of a FIFO once hung) */
    if (fd < 0) { snprintf(why, wlen, "cannot be read: %s", strerror(errno)); return -1; }
    struct stat st;
    if (fstat(fd, &st) != 0) { snprintf(why, wlen, "cannot be read: %s", strerror(errno)); close(fd); return -1; }
    if (S_ISDIR(st.st_mode)) { snprintf(why, wlen, "is a directory"); close(fd); return -1; }
    if (!S_ISREG(st.st_mode)) {
        snprintf(why, wlen, "is not a regular file (%s): a checkpoint is a file ed wrote", S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device" : "a socket or the like");
        close(fd);
        return -1;
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl >= 0) fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    if ((unsigned long long)st.st_size > max_bytes) {
        snprintf(why, wlen, "is too large for a checkpoint (%lld bytes, at most %zu)", (long long)st.st_size, max_bytes);
        close(fd);
        return -1;
    }
    size_t n = (size_t)st.st_size, got = 0;
    unsigned char *buf = malloc(n ? n : 1);
    if (!buf) { snprintf(why, wlen, "out of memory for %zu bytes", n); close(fd); return -1; }
    while (got < n) {
        ssize_t r = read(fd, buf + got, n - got);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        got += (size_t)r;
    }
    close(fd);
    if (got != n) { snprintf(why, wlen, "could not be read whole"); free(buf); return -1; }
    if (wb_ckpt_verify(buf, n, kind, layout, off, len, why, wlen)) { free(buf); return -1; }
    *file = buf;
    return 0;
}
