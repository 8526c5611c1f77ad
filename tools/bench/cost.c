/* cost.c - what the float rules cost: instructions of a table build, a full build and a physics
 * tick on the default track, counted by tools/bench/float-cost under qemu-user on a core built
 * both ways (float in float, and the wider evaluation coaster.h refuses by default).
 * Usage: cost STAGE [TICKS]: STAGE 0 parse, 1 and the table, 2 and the full build, 3 and a ride
 * of 3,000 ticks then TICKS more; the counts' differences isolate each part. */
#include <stdlib.h>
#include <string.h>
#include "coaster.h"

extern const char coaster_fw_track_1[], coaster_fw_track_2[], coaster_fw_track_3[];
static coaster_track track;
static coaster_ride ride;
static unsigned char mem[COASTER_TRACK_BYTES(3, COASTER_STEPS, COASTER_FRAME_KEYS)]; /* the three segments, default sizes */

int main(int argc, char **argv)
{
    const char *files[3] = {coaster_fw_track_1, coaster_fw_track_2, coaster_fw_track_3};
    int i, stage = argc > 1 ? atoi(argv[1]) : 0, ticks = argc > 2 ? atoi(argv[2]) : 0;
    coaster_track_desc d = {3, COASTER_STEPS, COASTER_FRAME_KEYS};
    if (coaster_track_init(&track, mem, sizeof mem, &d, NULL) != COASTER_OK) return 1;
    for (i = 0; i < 3; i++) coaster_track_parse(&track, "track", files[i], strlen(files[i]), NULL);
    coaster_track_close(&track, NULL);
    if (stage >= 1) coaster_track_build_table(&track, NULL);
    if (stage >= 2) coaster_track_build(&track, NULL); /* its working rows are in the track's memory */
    if (stage >= 3) { /* 25 s (station and lift), then the ticks counted: the drop and on */
        coaster_ride_init(&ride, &track, NULL, NULL);
        for (i = 0; i < 3000 + ticks; i++) coaster_ride_tick(&ride, &track, NULL);
    }
    return 0;
}
