/* smooth.h - coaster-track smooth: the joints made C1 (mirrored handles) or C2 (the handles moved
 * so curvature carries on, the joint points kept), saying on stderr what moved. */
#ifndef COASTER_TRACK_SMOOTH_H
#define COASTER_TRACK_SMOOTH_H
#include "cli.h"

/* Load the track the options name into t and smooth it (left as it is when its joints are C1,
 * or C2 with c2, already), built; exits 2 with the place on a track it cannot smooth. */
void smooth_run(const cli_track_opts *o, int c2, coaster_track *t);
#endif
