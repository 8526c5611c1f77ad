/* Built against an installed tree by `make check-install`, as C and as C++. */
#include <coaster.h>
#include <string.h>

static coaster_track track;
static unsigned char mem[COASTER_TRACK_BYTES(4, COASTER_STEPS, COASTER_FRAME_KEYS)];

int main(void)
{
    coaster_status st;
    coaster_track_desc d = {4, 0, 0};
    static const char text[] = "0 1 0\n10 1 0\n20 1 10\n30 1 10\n";
    if (coaster_track_init(&track, mem, sizeof mem, &d, &st) != COASTER_OK) return 5;
    if (strcmp(coaster_version(), COASTER_VERSION) != 0) return 1;
    if (coaster_track_parse(&track, "inline", text, sizeof text - 1, &st) != COASTER_OK) return 2;
    coaster_track_close(&track, NULL);
    if (coaster_track_build(&track, &st) != COASTER_OK) return 3;
    return coaster_track_length(&track) > 0.0f ? 0 : 4;
}
