/* wb_ckpt.h -- checkpoint files that cannot be silently wrong.
 *
 * A checkpoint is a payload (whatever the program saves: for ed, its run
 * options and ed_sim_save's image of the state) wrapped in an envelope:
 *
 *     hcs-workbench checkpoint 1 KIND revision=REV layout=HEX bytes=N\n
 *     <N bytes of payload>
 *     crc32=XXXXXXXX\n
 *
 * The crc32 (zlib's) covers every byte before the trailer, header included.
 * The reader refuses, with one sentence, an empty file, a directory, a file
 * that is not a checkpoint of KIND, one of another revision or another state
 * layout (a build whose structures differ), a truncated or extended file and
 * one whose crc does not match.  The writer stages the file to a unique
 * temporary in the same directory, syncs it, renames it over the old one and
 * syncs the directory, so a checkpoint reported written survives a power cut
 * and a failed write leaves the previous one as it was.
 * Support code: explains no physics. */
#ifndef WB_CKPT_H
#define WB_CKPT_H

#include <stddef.h>

/* Write payload[0..len) as the checkpoint `path`.  0, or -1 with the reason
 * (naming the file and errno's text) in why; the old file is then untouched. */
int wb_ckpt_write(const char *path, const char *kind, unsigned long layout,
                  const void *payload, size_t len, char *why, size_t wlen);

/* Check the envelope of the n bytes at buf (a whole file): 0 with the
 * payload's offset and length, or -1 with the reason in why.  Never reads
 * outside buf; no allocation. */
int wb_ckpt_verify(const unsigned char *buf, size_t n, const char *kind, unsigned long layout,
                   size_t *off, size_t *len, char *why, size_t wlen);

/* Read and verify the checkpoint `path`: 0 with *file (malloc'ed, the whole
 * file, free it) and the payload at *file + *off, *len bytes; or -1 with the
 * reason in why.  Files above max_bytes are refused unread. */
int wb_ckpt_read(const char *path, const char *kind, unsigned long layout, size_t max_bytes,
                 unsigned char **file, size_t *off, size_t *len, char *why, size_t wlen);

/* crc32 of n bytes (zlib's, the polynomial of gzip and PNG). */
unsigned long wb_crc32(const void *buf, size_t n);

#endif
