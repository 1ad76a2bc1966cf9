/* wb_data.c -- see wb_data.h.  Support code: explains no physics. */
#define _POSIX_C_SOURCE 200809L
#include "wb_data.h"
#include "wb_opts.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

struct wb_data {
    char *path;
    char *notes;  /* header lines added with wb_data_note / wb_data_columns */
    size_t notes_len;
    FILE *notes_f;
    char *body;
    size_t body_len;
    FILE *body_f;
};

wb_data *wb_data_open(const char *path, const char *title)
{
    wb_data *f = calloc(1, sizeof *f);
    if (!f) return NULL;
    f->path = strdup(path);
    f->notes_f = open_memstream(&f->notes, &f->notes_len);
    f->body_f = open_memstream(&f->body, &f->body_len);
    if (!f->path || !f->notes_f || !f->body_f) {
        fprintf(stderr, "%s: %s: cannot buffer the data file\n", wb_run_program(), path);
        wb_data_discard(f);
        return NULL;
    }
    fprintf(f->notes_f, "# %s\n", title);
    return f;
}

void wb_data_note(wb_data *f, const char *fmt, ...)
{
    va_list ap;
    fputs("# ", f->notes_f);
    va_start(ap, fmt);
    vfprintf(f->notes_f, fmt, ap);
    va_end(ap);
    fputc('\n', f->notes_f);
}

void wb_data_columns(wb_data *f, const char *names) { fprintf(f->notes_f, "# columns: %s\n", names); }

void wb_data_row(wb_data *f, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++) fprintf(f->body_f, "%s%.17g", i ? "\t" : "", v[i]);
    fputc('\n', f->body_f);
}

FILE *wb_data_body(wb_data *f) { return f->body_f; }

/* The files staged and not yet published: the final path and its unique
 * temporary "<path>.tmp.XXXXXX" in the same directory (two runs writing the
 * same file never share one).  wb_unstage_all removes every temporary from a
 * signal handler: an entry's tmp is set last and read without allocation. */
#define WB_MAX_STAGED 32
static struct { char *path; char *volatile tmp; } staged[WB_MAX_STAGED];

static int staged_find(const char *path)
{
    for (int i = WB_MAX_STAGED - 1; i >= 0; i--)
        if (staged[i].tmp && strcmp(staged[i].path, path) == 0) return i;
    return -1;
}

static void staged_drop(int i)
{
    char *t = staged[i].tmp;
    staged[i].tmp = NULL;
    free(t);
    free(staged[i].path);
    staged[i].path = NULL;
}

void wb_unstage_all(void)
{
    for (int i = 0; i < WB_MAX_STAGED; i++) {
        char *t = staged[i].tmp;
        if (t) unlink(t);
    }
}

int wb_sync_dir(const char *path)
{
    const char *slash = strrchr(path, '/');
    char dir[4096];
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == path) snprintf(dir, sizeof dir, "/");
    else snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    int fd = open(dir, O_RDONLY | O_DIRECTORY);
    if (fd < 0) return -1;
    int rc = fsync(fd);
    if (rc != 0 && (errno == EINVAL || errno == EROFS)) rc = 0; /* a file system that cannot sync a directory */
    close(fd);
    return rc;
}

static int write_all(int fd, const char *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0) { if (errno == EINTR) continue; return -1; }
        if (w == 0) { errno = ENOSPC; return -1; }
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

int wb_stage_ex(const char *path, const char *buf, size_t len, char *why, size_t wlen)
{
    if (wb_output_kind(path, why, wlen)) return -1;  /* a link, FIFO or device made since the options were read */
    int slot = -1;
    for (int i = 0; i < WB_MAX_STAGED && slot < 0; i++) if (!staged[i].tmp && !staged[i].path) slot = i;
    size_t plen = strlen(path);
    char *tmp = malloc(plen + 12), *dup = strdup(path);
    if (slot < 0 || !tmp || !dup) {
        snprintf(why, wlen, "%s", slot < 0 ? "too many files staged at once" : strerror(ENOMEM));
        free(tmp);
        free(dup);
        return -1;
    }
    memcpy(tmp, path, plen);
    memcpy(tmp + plen, ".tmp.XXXXXX", 12);
    staged[slot].path = dup;
    int fd = mkstemp(tmp);
    if (fd < 0) {
        snprintf(why, wlen, "%s", strerror(errno));
        free(tmp);
        staged_drop(slot);
        return -1;
    }
    staged[slot].tmp = tmp;                      /* from here on a signal handler removes it */
    mode_t um = umask(0);                        /* mkstemp's 0600: a data file is an ordinary file */
    umask(um);
    int ok = fchmod(fd, 0666 & ~um) == 0 && write_all(fd, buf, len) == 0 && fsync(fd) == 0;
    int err = errno;
    if (close(fd) != 0 && ok) { ok = 0; err = errno; }
    if (!ok) {
        snprintf(why, wlen, "%s", strerror(err));
        unlink(tmp);
        staged_drop(slot);
        return -1;
    }
    return 0;
}

int wb_publish_ex(const char *path, char *why, size_t wlen)
{
    int i = staged_find(path);
    if (i < 0) { snprintf(why, wlen, "was not staged"); return -1; }
    int ok = rename(staged[i].tmp, path) == 0 && wb_sync_dir(path) == 0;
    if (!ok) {
        snprintf(why, wlen, "%s", strerror(errno));
        unlink(staged[i].tmp);
    }
    staged_drop(i);
    return ok ? 0 : -1;
}

int wb_stage(const char *path, const char *buf, size_t len)
{
    char why[4400];
    if (wb_stage_ex(path, buf, len, why, sizeof why) == 0) return 0;
    fprintf(stderr, "%s: %s: cannot write: %s\n", wb_run_program(), path, why);
    return -1;
}

int wb_publish(const char *path)
{
    char why[4400];
    if (wb_publish_ex(path, why, sizeof why) == 0) return 0;
    fprintf(stderr, "%s: %s: cannot write: %s\n", wb_run_program(), path, why);
    return -1;
}

void wb_unstage(const char *path)
{
    int i = staged_find(path);
    if (i < 0) return;
    unlink(staged[i].tmp);
    staged_drop(i);
}

int wb_data_stage(wb_data *f, char **path)
{
    char *all = NULL;
    size_t all_len = 0;
    FILE *a = open_memstream(&all, &all_len);
    int rc = -1;
    fflush(f->notes_f);
    fflush(f->body_f);
    *path = NULL;
    if (a) {
        fputs(f->notes, a);
        wb_run_write_provenance(a);
        fprintf(a, "# wall_time_s: %.3f\n", wb_run_seconds());
        fwrite(f->body, 1, f->body_len, a);
        fclose(a);
        rc = wb_stage(f->path, all, all_len);
    }
    if (rc == 0) { *path = f->path; f->path = NULL; }
    free(all);
    wb_data_discard(f);
    return rc;
}

int wb_data_commit(wb_data *f)
{
    char *path;
    return wb_data_stage(f, &path) ? -1 : wb_publish_free(path);
}

int wb_publish_free(char *path)
{
    int rc = wb_publish(path);
    free(path);
    return rc;
}

void wb_data_discard(wb_data *f)
{
    if (!f) return;
    if (f->notes_f) fclose(f->notes_f);
    if (f->body_f) fclose(f->body_f);
    free(f->notes);
    free(f->body);
    free(f->path);
    free(f);
}
