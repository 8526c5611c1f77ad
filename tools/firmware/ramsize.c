/* ramsize.c - compiled for the target only to measure, from the target's own
 * layout, the bytes of state one ride needs: the track with its tables plus the ride. */
#include "coaster.h"

typedef struct ride_state {
    coaster_track track;
    coaster_ride ride;
} ride_state;

/* nm -S reports this object's size: sizeof(ride_state) on the target. */
ride_state coaster_ram_probe;
