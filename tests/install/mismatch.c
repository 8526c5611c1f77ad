/* Built by `make check-install` against the installed library with a capacity the library
 * was not built with (-DCOASTER_STEPS=100): every call that sets a struct up must refuse
 * with COASTER_EMISMATCH and a clear message, and nothing may write past the structs. */
#include <coaster.h>
#include <stdio.h>
#include <string.h>

static coaster_track track;
static coaster_morph morph;

int main(void)
{
    coaster_status st;
    coaster_result r = coaster_track_init(&track);
    if (r != COASTER_EMISMATCH) return 1;
    printf("coaster_track_init: %s\n", coaster_result_name(r));
    if (coaster_track_random(&track, 1, &st) != COASTER_EMISMATCH || !strstr(st.message, "other capacities")) return 2;
    if (coaster_track_parse(&track, "x", "0 0 0\n", 6, &st) != COASTER_EMISMATCH) return 3;
    printf("coaster_track_parse: %s\n", st.message);
    if (coaster_track_build(&track, &st) != COASTER_EMISMATCH) return 4;
    if (coaster_morph_start(&morph, &track, &track, 1.0f, &st) != COASTER_EMISMATCH) return 5;
    return 0;
}
