/* Built by `make check-install` against the installed library (0.4: the sizes are chosen at run
 * time, so a program can no longer disagree with the library about a track's layout): the calls
 * that set a track up refuse memory too small (COASTER_ESPACE, naming the bytes needed) and sizes
 * out of range (COASTER_ERANGE), a track that was never set up is refused by every call, and
 * nothing writes past the memory handed in. Relies on no -D. */
#include <coaster.h>
#include <stdio.h>
#include <string.h>

static coaster_track track;
static unsigned char mem[COASTER_TRACK_BYTES(3, 100, 7) + 1];

int main(void)
{
    coaster_status st;
    coaster_track_desc d = {3, 100, 7}, bad = {3, 1, 7};
    size_t need = coaster_track_bytes(&d);
    char want[32];
    if (need != COASTER_TRACK_BYTES(3, 100, 7)) return 1;
    mem[sizeof mem - 1] = 0x5a;
    if (coaster_track_init(&track, mem, need - 1, &d, &st) != COASTER_ESPACE) return 2;
    snprintf(want, sizeof want, "%lu", (unsigned long)need);
    if (!strstr(st.message, want)) return 3;
    printf("coaster_track_init: %s\n", st.message);
    if (coaster_track_init(&track, mem, need, &bad, &st) != COASTER_ERANGE) return 4;
    /* the track was never set up: every call refuses it */
    if (coaster_track_parse(&track, "x", "0 0 0\n", 6, &st) != COASTER_EINVAL) return 5;
    printf("coaster_track_parse: %s\n", st.message);
    if (coaster_track_build(&track, &st) != COASTER_EINVAL) return 6;
    if (coaster_track_random(&track, 1, &st) != COASTER_EINVAL) return 7;
    if (coaster_track_init(&track, mem, need, &d, &st) != COASTER_OK) return 8;
    {
        static const char text[] = "0 1 0\n10 1 0\n20 1 10\n30 1 10\n";
        if (coaster_track_parse(&track, "x", text, sizeof text - 1, &st) != COASTER_OK) return 9;
    }
    coaster_track_close(&track, NULL);
    if (coaster_track_build(&track, &st) != COASTER_OK) return 10;
    if (mem[sizeof mem - 1] != 0x5a) return 11; /* nothing past the memory */
    return 0;
}
