/* outfile.h - write a file beside its final name and rename it into place at
 * the end, so a failed run never leaves a half-written file where a good one was. */
#ifndef COASTER_OUTFILE_H
#define COASTER_OUTFILE_H
#include <stdio.h>

typedef struct outfile {
    FILE *f;
    char path[4096];
    char tmp[4096];
    int is_stdout;
} outfile;

/* "-" means stdout. Returns 0, or -1 with a message in err. */
int outfile_open(outfile *o, const char *path, char *err, size_t errlen);
/* Flush, close and rename into place. Returns 0 or -1 (temporary removed). */
int outfile_commit(outfile *o, char *err, size_t errlen);
/* Drop the temporary; the old file (if any) stays as it was. */
void outfile_abort(outfile *o);
#endif
