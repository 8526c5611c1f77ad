/* outfile.h - write an output so that a failed run never leaves a half-written file
 * where a good one was, and never destroys what the name already is.
 *  - a new name or a regular file with one link: written beside it (".coaster-XXXXXX" in
 *    the same directory) and renamed into place at the end; a replaced file keeps its mode,
 *    a new one gets 0666 less the umask;
 *  - a regular file with more links (a hard link): written beside it, then copied into the
 *    file at the end, so every link sees the new content;
 *  - a symlink: its target is written, by the rules above, and the link stays;
 *  - a device, a FIFO or a socket (/dev/null, a pipe someone reads): written in place;
 *  - "-": stdout; a directory, or a name ending in '/': refused.
 * Write errors (ENOSPC, EIO) are errors. */
#ifndef COASTER_OUTFILE_H
#define COASTER_OUTFILE_H
#include <stdio.h>
#include <sys/types.h>

typedef struct outfile {
    FILE *f;
    char path[4096];            /* the file written: a symlink's target, resolved */
    char tmp[4096];             /* the temporary beside it, or "" when writing in place */
    int is_stdout, in_place, copy_back;
    mode_t mode;
} outfile;

/* Say at the start whether `path` can take an output (nothing is created).
 * Returns 0, or -1 with "path: what" in err. */
int outfile_check(const char *path, char *err, size_t errlen);
/* 1 if the two names are (or would be) the same file: same device and inode when both
 * exist, the same directory and name when they do not. */
int outfile_same(const char *a, const char *b);
/* "-" means stdout. Returns 0, or -1 with a message in err. */
int outfile_open(outfile *o, const char *path, char *err, size_t errlen);
/* Flush, close and put into place. Returns 0 or -1 (temporary removed, old file kept). */
int outfile_commit(outfile *o, char *err, size_t errlen);
/* Drop the temporary; the old file (if any) stays as it was. */
void outfile_abort(outfile *o);
/* The temporary of the output being written, if any, for a signal handler to unlink
 * (async-signal-safe to read). */
extern volatile const char *outfile_pending[4];
#endif
