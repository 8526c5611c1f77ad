/* rating.c - excitement, intensity and nausea from a ride's statistics, modelled on the terms of
 * OpenRCT2's public ride-rating model for roller coasters with coefficients of our own
 * (docs/ride.md, "Statistics and ratings", gives every one and what was adapted). Each term is a
 * coefficient times one statistic, less an offset, held to [0, cap]; a rating is the sum of its
 * terms. + - * / and comparisons only: the same statistics give the same bits everywhere. */
#include <string.h>
#include "internal.h"

typedef enum stat_id { ST_SPEED, ST_DROP, ST_AIRTIME, ST_INVERSIONS, ST_UP, ST_AIR, ST_SIDE, ST_LENGTH, ST_TURNS } stat_id;

/* term = coef * clamp(statistic - offset, 0, cap); the name in place, so the tables hold no
 * pointer and stay read-only in a shared library too */
typedef struct term_def { char name[12]; stat_id stat; float offset, cap, coef; } term_def;

static const term_def excitement_terms[] = {
    {"speed", ST_SPEED, 0.0f, 30.0f, 0.10f},       /* per m/s of top speed, to 30 m/s */
    {"drops", ST_DROP, 0.0f, 50.0f, 0.04f},        /* per metre of the largest drop, to 50 m */
    {"airtime", ST_AIRTIME, 0.0f, 4.0f, 1.0f},     /* per second below 0 g, to 4 s */
    {"inversions", ST_INVERSIONS, 0.0f, 4.0f, 0.5f}, /* each, to 4 */
    {"vertical g", ST_UP, 1.0f, 3.0f, 0.3f},       /* per g of the largest load above 1 g, to 4 g */
    {"lateral g", ST_SIDE, 0.0f, 1.5f, 0.5f},      /* per g of the largest lateral load, to 1.5 g */
    {"length", ST_LENGTH, 0.0f, 1000.0f, 0.003f},  /* per metre of track, to 1000 m */
};
static const term_def intensity_terms[] = {
    {"vertical g", ST_UP, 1.0f, 10.0f, 1.2f},
    {"negative g", ST_AIR, 0.0f, 5.0f, 2.0f},
    {"lateral g", ST_SIDE, 0.0f, 5.0f, 3.0f},
    {"speed", ST_SPEED, 0.0f, 100.0f, 0.10f},
    {"drops", ST_DROP, 0.0f, 200.0f, 0.03f},
    {"inversions", ST_INVERSIONS, 0.0f, 20.0f, 0.8f},
};
static const term_def nausea_terms[] = {
    {"lateral g", ST_SIDE, 0.0f, 5.0f, 4.0f},
    {"vertical g", ST_UP, 1.0f, 10.0f, 0.6f},
    {"airtime", ST_AIRTIME, 0.0f, 20.0f, 0.5f},
    {"inversions", ST_INVERSIONS, 0.0f, 20.0f, 0.6f},
    {"turns", ST_TURNS, 0.0f, 50.0f, 0.15f},
    {"speed", ST_SPEED, 0.0f, 100.0f, 0.04f},
    {"drops", ST_DROP, 0.0f, 200.0f, 0.02f},
};
#define INTENSE_FROM 9.0f  /* excitement loses INTENSE_COEF per point of intensity above this */
#define INTENSE_COEF 0.5f
#define COUNT(a) ((int)(sizeof a / sizeof a[0]))

static float stat_value(const coaster_stats *s, stat_id id)
{
    switch (id) {
    case ST_SPEED: return s->speed_max;
    case ST_DROP: return s->drop_max;
    case ST_AIRTIME: return (float)s->airtime;
    case ST_INVERSIONS: return (float)s->inversions;
    case ST_UP: return s->load_max[COASTER_AXIS_UP];
    case ST_AIR: return s->load_max[COASTER_AXIS_AIR];
    case ST_SIDE: return s->load_max[COASTER_AXIS_SIDE];
    case ST_LENGTH: return s->length;
    case ST_TURNS: return (float)s->direction_changes;
    }
    return 0.0f;
}

/* x held to [0, cap]; not a number gives 0 */
static float clamp0(float x, float cap)
{
    if (!(x > 0.0f)) return 0.0f;
    return x > cap ? cap : x;
}

/* The terms in order of size (|value|, largest first; equal ones keep their order), then the
 * total: their sum in that order. */
static void finish(coaster_rating *r)
{
    int i, j;
    for (i = 1; i < r->count; i++) {
        coaster_term t = r->term[i];
        float a = t.value < 0.0f ? -t.value : t.value;
        for (j = i; j > 0; j--) {
            float b = r->term[j - 1].value < 0.0f ? -r->term[j - 1].value : r->term[j - 1].value;
            if (!(a > b)) break;
            r->term[j] = r->term[j - 1];
        }
        r->term[j] = t;
    }
    r->total = 0.0f;
    for (i = 0; i < r->count; i++) r->total += r->term[i].value;
}

/* The defined terms, unsorted; returns their sum in definition order. */
static float add_terms(coaster_rating *r, const coaster_stats *s, const term_def *def, int n)
{
    float sum = 0.0f;
    int i;
    for (i = 0; i < n && r->count < COASTER_RATING_TERMS; i++) {
        coaster_term *t = &r->term[r->count++];
        t->name = def[i].name;
        t->value = def[i].coef * clamp0(stat_value(s, def[i].stat) - def[i].offset, def[i].cap);
        sum += t->value;
    }
    return sum;
}

void coaster_priv_rate(const coaster_stats *stats, coaster_ratings *out)
{
    float before, over, cut;
    coaster_term *t;
    memset(out, 0, sizeof *out);
    add_terms(&out->intensity, stats, intensity_terms, COUNT(intensity_terms));
    finish(&out->intensity);
    add_terms(&out->nausea, stats, nausea_terms, COUNT(nausea_terms));
    finish(&out->nausea);
    before = add_terms(&out->excitement, stats, excitement_terms, COUNT(excitement_terms));
    /* the intensity penalty: never more than the rest of the excitement */
    over = clamp0(out->intensity.total - INTENSE_FROM, 1e30f);
    cut = INTENSE_COEF * over;
    if (out->excitement.count < COASTER_RATING_TERMS) { /* the table leaves it room */
        t = &out->excitement.term[out->excitement.count++];
        t->name = "intense";
        t->value = 0.0f - (cut < before ? cut : before); /* +0 when there is none */
    }
    finish(&out->excitement);
}
