/* memory.c - a track's arrays laid out in the caller's memory (jsmn's way), and its sizes. */
#include <stddef.h>
#include <string.h>
#include "internal.h"

/* The sizes with defaults resolved; 0 if one is out of range. The samples and keys are held
 * below 2^26 (their indices stay ints, their bytes within a 32-bit size_t), in float: no double
 * or 64-bit code on a core without them. */
static int resolve(const coaster_track_desc *desc, coaster_track_desc *out)
{
    coaster_track_desc d = {32, COASTER_STEPS, COASTER_FRAME_KEYS};
    if (desc && desc->segments) d.segments = desc->segments;
    if (desc && desc->steps) d.steps = desc->steps;
    if (desc && desc->frame_keys) d.frame_keys = desc->frame_keys;
    *out = d;
    return d.segments >= 1 && d.segments <= COASTER_LIMIT_SEGMENTS && d.steps >= 2 && d.steps <= 100000 &&
           d.frame_keys >= 2 && d.frame_keys <= 4096 && (float)d.segments * (float)(d.steps + d.frame_keys) < 67108864.0f;
}

/* COASTER_TRACK_BYTES counts a section as 16 bytes and a segment's sections as 32. */
typedef char section_is_16_bytes[sizeof(coaster_section) == 16 && COASTER_SECTIONS == 2 ? 1 : -1];

/* Every array in the order COASTER_TRACK_BYTES counts them: where its pointer is, and its bytes as
 * a constant plus so many a segment, a sample and a key (a table: one loop, not fifteen
 * expressions, in a firmware's flash). The working rows come last. */
typedef struct part { unsigned short at; unsigned char one, seg, sample, key; } part;
#define PART(f, one, seg, sample, key) {(unsigned short)offsetof(coaster_track, f), one, seg, sample, key}
static const part parts[] = {
    PART(cp, 0, 48, 0, 0), PART(lift, 0, 1, 0, 0), PART(bank_fixed, 0, 1, 0, 0), PART(lift_speed, 0, 4, 0, 0),
    PART(bank_deg, 0, 4, 0, 0), PART(src_line, 0, 4, 0, 0), PART(section, 0, 32, 0, 0), PART(coef_, 0, 64, 0, 0),
    PART(dcoef_, 0, 64, 0, 0), PART(pos_, 0, 0, 12, 0), PART(tan_, 0, 0, 12, 0), PART(arc_, 0, 0, 4, 0),
    PART(seg_start_, 4, 4, 0, 0), PART(up_key_, 0, 0, 0, 12)};
/* The pointers are written as void pointers' bytes: the same representation on every target. */
typedef char pointers_alike[sizeof(void *) == sizeof(float *) && sizeof(void *) == sizeof(coaster_vec3 (*)[4]) ? 1 : -1];

/* The arrays laid out from m (t NULL: only counted); the bytes they take from m, which is what
 * COASTER_TRACK_BYTES counts less the 15 for alignment. */
static size_t lay_out(coaster_track *t, unsigned char *m, const coaster_track_desc *d)
{
    size_t i, at = 0, n = (size_t)d->segments, steps = (size_t)d->steps, keys = (size_t)d->frame_keys;
    for (i = 0; i < sizeof parts / sizeof parts[0]; i++) {
        const part *p = &parts[i];
        if (t) { /* (no arithmetic on m when only counting: it is NULL then) */
            unsigned char *here = m + at;
            memcpy((unsigned char *)t + p->at, &here, sizeof here);
        }
        at += COASTER_PRIV_A16(p->one + n * (p->seg + steps * p->sample + keys * p->key));
    }
    if (t) t->work_ = (float *)(void *)(m + at);
    return at + COASTER_PRIV_A16(COASTER_PRIV_MAX(steps * 8u, n * keys * 48u));
}

size_t coaster_track_bytes(const coaster_track_desc *desc)
{
    coaster_track_desc d;
    return resolve(desc, &d) ? 15u + lay_out(NULL, NULL, &d) : 0;
}

coaster_result coaster_track_init(coaster_track *track, void *mem, size_t size, const coaster_track_desc *desc,
                                  coaster_status *st)
{
    coaster_track_desc d;
    size_t need, skip;
    if (!track || !mem) return coaster_priv_error(st, COASTER_EINVAL, "NULL track or memory");
    if (!resolve(desc, &d))
        return coaster_priv_error(st, COASTER_ERANGE, "track sizes outside segments 1..1000000, steps 2..100000, "
                                                      "frame keys 2..4096");
    need = 15u + lay_out(NULL, NULL, &d);
    if (size < need) return coaster_priv_failn(st, COASTER_ESPACE, coaster_priv_at(0, -1), "track memory too small: ", (long)need, " bytes needed (coaster_track_bytes)");
    skip = (16u - (size_t)((uintptr_t)mem & 15u)) & 15u;
    memset(track, 0, sizeof *track);
    lay_out(track, (unsigned char *)mem + skip, &d);
    track->magic_ = COASTER_PRIV_MAGIC;
    track->mem_ = mem;
    track->cap_ = d.segments;
    track->steps_ = d.steps;
    track->keys_ = d.frame_keys;
    track->last_ = (float)(d.steps - 1);
    track->inv_last_ = 1.0f / track->last_;
    track->seg_start_[0] = 0.0f; /* the rest is coaster_priv_clear's: zero, as memset left it */
    return COASTER_OK;
}

void coaster_priv_clear(coaster_track *track)
{
    track->count = track->built_ = 0;
    track->bank_mode_ = COASTER_BANK_AUTO;
    memset(&track->bank_ride_, 0, sizeof track->bank_ride_);
    track->seg_start_[0] = track->length_ = track->twist_ = 0.0f;
    track->bbox_min_ = track->bbox_max_ = v3(0, 0, 0);
}

coaster_track_desc coaster_track_sizes(const coaster_track *track)
{
    coaster_track_desc d = {0, 0, 0};
    if (coaster_priv_check_track(track, 0, NULL) != COASTER_OK) return d;
    d.segments = track->cap_;
    d.steps = track->steps_;
    d.frame_keys = track->keys_;
    return d;
}

coaster_result coaster_priv_full(const coaster_track *t, int segment, coaster_status *st)
{
    return coaster_priv_failn(st, COASTER_ECAPACITY, coaster_priv_at(0, segment), "the track holds ", t->cap_,
                              " segments at most (give it more: coaster_track_bytes, coaster_track_copy)");
}

void *coaster_track_memory(const coaster_track *track)
{
    return coaster_priv_check_track(track, 0, NULL) == COASTER_OK ? track->mem_ : NULL;
}
