/* fwtrack.h - the firmware's track sizes and static storage. A firmware picks its capacities
 * itself (since 0.4 the library takes them at run time): build with -DFW_SEGMENTS=3
 * -DFW_STEPS=48 -DFW_KEYS=8 (tools/target-check's "small") or -DFW_SEGMENTS=3 (the report's
 * 1000 steps and 64 frame keys); each left out is the library's default (32, COASTER_STEPS,
 * COASTER_FRAME_KEYS). The track's arrays, the build's working rows among them, live in
 * FW_TRACK_MEMORY, static storage of COASTER_TRACK_BYTES: nothing of the track is on the stack. */
#ifndef COASTER_FWTRACK_H
#define COASTER_FWTRACK_H
#include "coaster.h"

#ifndef FW_SEGMENTS
#define FW_SEGMENTS 32
#endif
#ifndef FW_STEPS
#define FW_STEPS COASTER_STEPS
#endif
#ifndef FW_KEYS
#define FW_KEYS COASTER_FRAME_KEYS
#endif
/* The bytes one track of the firmware's sizes needs (its header, a coaster_track, apart). */
#define FW_TRACK_BYTES COASTER_TRACK_BYTES(FW_SEGMENTS, FW_STEPS, FW_KEYS)
/* The desc that goes with it (a static const coaster_track_desc's initialiser). */
#define FW_TRACK_DESC {FW_SEGMENTS, FW_STEPS, FW_KEYS}
#endif
