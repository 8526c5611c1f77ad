/* trackload.h - read track files (or make a random track) into a built track. */
#ifndef COASTER_TRACKLOAD_H
#define COASTER_TRACKLOAD_H
#include <stddef.h>
#include "cli.h"
#include "trackmem.h"

/* The data directory: $COASTER_DATA, the source tree beside the program, or the installed one. */
const char *trackload_data_dir(void);
/* Path of a data file (static buffer). */
const char *trackload_data_path(const char *name);
/* The largest track file read, in bytes. */
#define TRACKLOAD_MAX_FILE (1 << 20)
/* The files the options name, in order (the default track's three if none; none with --random:
 * then 0): at most CLI_MAX_TRACKS, into files (static storage for the default's). */
int trackload_files(const cli_track_opts *o, const char **files);
/* Read a whole file (at most cap-1 bytes) into buf; 0 on success, else errno-style message in err. */
int trackload_read(const char *path, char *buf, size_t cap, size_t *len, char *err, size_t errlen);
/* coaster_track_parse, the track (set up by trackmem) grown while it is full. */
coaster_result trackload_parse(coaster_track *t, const char *name, const char *text, size_t len, coaster_status *st);
/* Build `out` from the options: files in order, or a random seed, or the default track.
 * Returns 0, or EXIT_USAGE with a one-line "file:line: what" message in err.
 * `out` is written only on success (a failed reload keeps the running track). The track is
 * banked for the options' ride (--bank), and each joint that kinks by more than
 * COASTER_KINK_DEG gets a warning line on stderr, "file:line: warning: ...". */
int trackload_load(coaster_track *out, const cli_track_opts *o, char *err, size_t errlen);
/* Write the track in the track format (coaster_track_format: lift, bank and section lines, the
 * control points in shortest round-trip form, so the file rides as the track does) through
 * outfile: beside the name, renamed into place ("-": stdout). 0, or -1 with "path: what" in err. */
int trackload_save(const coaster_track *track, const char *path, char *err, size_t errlen);
/* --save-track, if given: the options' track written at once; exit 1 if it cannot be. Check the
 * name first with guard_output_or_die. */
void trackload_save_or_die(const coaster_track *track, const cli_track_opts *o);

#endif
