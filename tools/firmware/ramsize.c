/* ramsize.c - compiled for the target only to measure, from the target's own layout, the bytes
 * of state one ride needs: the track's header, its memory (tables, frames and the build's working
 * rows: COASTER_TRACK_BYTES of fwtrack.h's sizes, FW_SEGMENTS, FW_STEPS, FW_KEYS) and the ride. */
#include "coaster.h"
#include "fwtrack.h"

typedef struct ride_state {
    coaster_track track;
    coaster_ride ride;
    unsigned char mem[FW_TRACK_BYTES];
} ride_state;

/* nm -S reports this object's size: sizeof(ride_state) on the target. */
ride_state coaster_ram_probe;
