/* tracksave.h - write an edited track back into its files' own text. A line is kept as it was
 * unless what it says changed: comments and blank lines always (a file's first ones are its own;
 * those between a deleted segment and the one before it go with it), a point line while that
 * control point is where the file put it, a segment's lift, bank and section lines while none of
 * them changed. A changed point line is written anew (its comment kept), changed lift/bank/section
 * lines are replaced before the segment's first point, an inserted segment is written whole after
 * the one it was split from. New text is coaster_track_format's (it parses back bit for bit), and
 * the whole is parsed back and compared with the track before anything is written: should it
 * differ, the track is written whole by coaster_track_format (as --save-track writes it), and the
 * caller is told. GL-free: any program that edits a track loaded by trackload_load may use it. */
#ifndef COASTER_TRACKSAVE_H
#define COASTER_TRACKSAVE_H
#include <stddef.h>
#include "cli.h"
#include "coaster.h"

/* One track file as read: its text and, per line, what the line is. */
typedef struct tracksave_line {
    size_t at, len, eol;        /* offset, length without the line end, the line end's length (0..2) */
    char kind;                  /* 'c' comment or blank, 'd' lift/bank/section, 'p' a point */
    signed char point;          /* a point line: which of its segment's four */
    int seg;                    /* the loaded segment it belongs to (comments: the next point's); -1 after the
                                   last point, -2 before the first line that is not a comment (kept) */
} tracksave_line;

typedef struct tracksave_file {
    const char *path;
    char *text, *now;           /* as read; what the file holds now (in place: the text last written) */
    size_t len, now_len;
    tracksave_line *line;
    int lines, first_seg, nseg; /* its segments: first_seg .. first_seg + nseg - 1 of the loaded track */
} tracksave_file;

/* A loaded segment's own fields, to tell what changed. */
typedef struct tracksave_seg {
    coaster_vec3 cp[4];
    unsigned char lift, bank_fixed;
    float lift_speed, bank_deg;
    coaster_section section[COASTER_SECTIONS];
} tracksave_seg;

typedef struct tracksave {
    int nfiles;                 /* 0: a random track (no files) */
    int ok;                     /* the texts read are the track loaded (else saves write it whole) */
    int count;                  /* loaded segments */
    tracksave_file file[CLI_MAX_TRACKS];
    tracksave_seg *seg;         /* count of them */
} tracksave;

/* Read the files `loaded` was made from (trackload_files(o)) and check that they parse to it, closed
 * (scratch: a track to work in). 0; or -1 with "path: what" in err: a file could not be read, or no
 * longer holds the track (changed since it was loaded): saves then write the track whole. */
int tracksave_load(tracksave *ts, const cli_track_opts *o, const coaster_track *loaded, coaster_track *scratch,
                   char *err, size_t errlen);
void tracksave_free(tracksave *ts);

/* Segment s of tr is loaded segment origin[s] (with its changes), or new (-1). origin NULL: none is
 * (a random track): the track is written whole. */

/* Write tr to one file (outfile: "-" is stdout): the files' texts one after another, each kept
 * as above. 0, or -1 with "path: what" in err; *kept (optional) 1 if the files' text was kept. */
int tracksave_write_one(const tracksave *ts, const coaster_track *tr, const signed char *origin, coaster_track *scratch,
                        const char *path, int *kept, char *err, size_t errlen);
/* Write each file back in place, those whose text changes (through outfile, one by one); `wrote`
 * gets their names, ", " between ("" if none needed it). A file left with no segment is refused
 * (nothing written). 0, or -1 with "path: what" in err. */
int tracksave_write_each(tracksave *ts, const coaster_track *tr, const signed char *origin, coaster_track *scratch,
                         char *wrote, size_t wrotelen, char *err, size_t errlen);
#endif
