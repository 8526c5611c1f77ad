/* usecase.c - the three ways a microcontroller uses the library, linked only to measure what
 * each costs in flash (make target-check prints "flash BOARD USECASE text= data= bss="):
 *   USECASE_PREBUILT  ride a track built on the host and kept in flash (tools/prebuild)
 *   USECASE_PARSE     parse the report's three files, build, ride in physics, drive the LED
 *   USECASE_ALL       everything: every mode, the meter, random tracks, morphing, the formatter
 * The LED is software PWM: the duty is the speed over 20 m/s, in 1/16 steps, one step a tick.
 * The parsed track's sizes are fwtrack.h's, its memory (tables and the build's rows) static. */
#include <string.h>
#include "board.h"
#include "coaster.h"
#include "fwtrack.h"

static coaster_ride ride;

static void led(unsigned tick)
{
    float duty = coaster_ride_speed(&ride) * (16.0f / 20.0f);
    board_led((float)(int)(tick & 15u) < duty); /* signed: the runtime's int-to-float is linked anyway */
}

/* A physics ride starts through coaster_ride_init_physics, which links no other mode. */
static int ride_for(const coaster_track *tr, coaster_mode mode, unsigned ticks, int only_physics)
{
    coaster_ride_desc d;
    unsigned i;
    memset(&d, 0, sizeof d);
    d.mode = mode;
    if ((only_physics ? coaster_ride_init_physics(&ride, tr, &d, NULL) : coaster_ride_init(&ride, tr, &d, NULL)) != COASTER_OK)
        return 1;
    for (i = 0; i < ticks; i++) {
        coaster_ride_tick(&ride, tr, NULL);
        led(i);
    }
    return 0;
}

#if defined(USECASE_PREBUILT)
extern const coaster_track coaster_prebuilt_track;

int main(void) { return ride_for(&coaster_prebuilt_track, COASTER_MODE_PHYSICS, 1200, 1); }

#else
extern const char coaster_fw_track_1[], coaster_fw_track_2[], coaster_fw_track_3[];
extern const unsigned long coaster_fw_track_len[3]; /* no strlen linked */
static coaster_track track;
#if defined(USECASE_PARSE)
/* A firmware that rides for speed alone builds no frames: two frame keys (the least) keep the
 * working rows to the table's 8 bytes a sample. */
static const coaster_track_desc desc = {FW_SEGMENTS, FW_STEPS, 2};
static unsigned char mem[COASTER_TRACK_BYTES(FW_SEGMENTS, FW_STEPS, 2)];
#else
/* Linked to be measured, not run (below): the fewest steps and keys, so that with the meter it fits
 * the micro:bit's RAM beside its stack (the sizes change no code linked). */
static const coaster_track_desc desc = {FW_SEGMENTS, 2, 2};
static unsigned char mem[COASTER_TRACK_BYTES(FW_SEGMENTS, 2, 2)];
#endif

/* Builds only the tables when the firmware rides for speed alone (no frame code linked). */
static int load(int frames)
{
    const char *files[3] = {coaster_fw_track_1, coaster_fw_track_2, coaster_fw_track_3};
    int i;
    if (coaster_track_init(&track, mem, sizeof mem, &desc, NULL) != COASTER_OK) return 1;
    for (i = 0; i < 3; i++)
        if (coaster_track_parse(&track, "track", files[i], coaster_fw_track_len[i], 0) != COASTER_OK) return 1;
    coaster_track_close(&track, NULL);
    return (frames ? coaster_track_build(&track, 0) : coaster_track_build_table(&track, 0)) != COASTER_OK;
}

#if defined(USECASE_PARSE)
int main(void) { return load(0) || ride_for(&track, COASTER_MODE_PHYSICS, 1200, 1); }

#else /* USECASE_ALL */
/* Linked to be measured, not run: a random track needs a track of COASTER_RANDOM_SEGMENTS (32)
 * segments, which at the small sizes (64 KiB) the micro:bit's 16 KiB cannot hold, so `other` holds
 * the firmware's segments and coaster_track_random refuses it (COASTER_ECAPACITY), as it refused
 * 0.3's 3-segment capacity; the code linked is the same either way. It has the fewest steps and
 * keys (2), so that with the track (whose memory now holds the build's working rows) and the
 * morph it fits the micro:bit's RAM beside its 2 KiB of stack. */
#define OTHER_STEPS 2
#define OTHER_KEYS 2
static const coaster_track_desc other_desc = {FW_SEGMENTS, OTHER_STEPS, OTHER_KEYS};
static char text[512];
/* The meter is done with before the random track and the morph start: they share its RAM (16 KiB
 * on the micro:bit hold not all three). */
static union {
    coaster_meter meter;
    struct {
        coaster_track other;
        coaster_morph morph;
        unsigned char other_mem[COASTER_TRACK_BYTES(FW_SEGMENTS, OTHER_STEPS, OTHER_KEYS)];
        unsigned char morph_mem[COASTER_MORPH_BYTES(FW_SEGMENTS)];
    } later;
} ram;

int main(void)
{
    coaster_ride_state s;
    coaster_meter_report report;
    coaster_status st;
    if (load(1) || ride_for(&track, COASTER_MODE_CLASSIC, 600, 0) || ride_for(&track, COASTER_MODE_CONSTANT, 600, 0)) return 1;
    if (coaster_meter_init(&ram.meter, &track, 0, NULL) != COASTER_OK) return 5;
    coaster_ride_advance(&ride, &track, 1.0, 0, NULL);
    coaster_ride_query(&ride, &track, 0.5f, &s, NULL);
    coaster_meter_add(&ram.meter, &s, 1.0 / 120.0);
    if (coaster_meter_read(&ram.meter, &report, NULL) != COASTER_OK) return 6;
    if (coaster_track_format(&track, text, sizeof text, 0, NULL) != COASTER_OK) return 2;
    if (coaster_track_init(&ram.later.other, ram.later.other_mem, sizeof ram.later.other_mem, &other_desc, &st) != COASTER_OK)
        return 3;
    if (coaster_track_random(&ram.later.other, 3, &st) != COASTER_OK) return 3;
    if (coaster_morph_start(&ram.later.morph, ram.later.morph_mem, sizeof ram.later.morph_mem, &track, &ram.later.other, 1.0f,
                            &st) != COASTER_OK)
        return 4;
    coaster_morph_advance(&ram.later.morph, &track, 0.5f, 0, &st);
    return ride_for(&track, COASTER_MODE_PHYSICS, 600, 0);
}
#endif
#endif
