/* info.h - coaster-track info: what a track is, and the ride once round. */
#ifndef COASTER_TRACK_INFO_H
#define COASTER_TRACK_INFO_H
#include "cli.h"

/* Load the track the options name into t, print what it is and ride it once round on stdout
 * (the summary, the force report, the statistics and ratings, as coaster-ride prints them),
 * and write the JSON to json_path if given. Returns 1 if check is set and the ride went past
 * the active limits or the car could not crest, else 0; exits 1 or 2 on errors. */
int info_run(const cli_track_opts *o, const char *json_path, int check, coaster_track *t);
#endif
