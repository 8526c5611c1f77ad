/* Built by `make check-install` against the installed library: a track sized at compile time for
 * static storage (COASTER_TRACK_BYTES, 100 steps: not the default) rides, and memory one byte short
 * is refused with COASTER_ESPACE and a message that names the bytes needed; a segment more than it
 * holds is refused with COASTER_ECAPACITY. */
#include <coaster.h>
#include <stdio.h>
#include <string.h>

#define SEGMENTS 2
#define STEPS 100
#define KEYS 8
static unsigned char mem[COASTER_TRACK_BYTES(SEGMENTS, STEPS, KEYS)];
static coaster_track track;

int main(void)
{
    static const char text[] = "0 1 0\n10 1 0\n20 1 10\n30 1 10\n30 1 10\n20 1 20\n10 1 20\n0 1 0\n";
    coaster_track_desc d = {SEGMENTS, STEPS, KEYS};
    coaster_status st;
    coaster_table tab;
    char want[32];
    if (coaster_track_bytes(&d) != sizeof mem) return 1;
    if (coaster_track_init(&track, mem, sizeof mem - 1, &d, &st) != COASTER_ESPACE) return 2;
    snprintf(want, sizeof want, "%lu bytes", (unsigned long)sizeof mem);
    if (!strstr(st.message, want)) return 3;
    printf("one byte short: %s\n", st.message);
    if (coaster_track_init(&track, mem, sizeof mem, &d, &st) != COASTER_OK) return 4;
    if (coaster_track_parse(&track, "inline", text, sizeof text - 1, &st) != COASTER_OK) return 5;
    coaster_track_close(&track, NULL);
    if (coaster_track_build(&track, &st) != COASTER_OK) return 6;
    if (coaster_track_table(&track, 1, &tab, &st) != COASTER_OK || tab.count != STEPS) return 7;
    printf("%d segments of %d steps, %.1f m\n", track.count, tab.count, (double)coaster_track_length(&track));
    /* a third segment does not fit: refused, the track as it was */
    if (coaster_track_parse(&track, "more", text, 29, &st) != COASTER_ECAPACITY || track.count != SEGMENTS) return 8;
    printf("a third segment: %s\n", st.message);
    return 0;
}
