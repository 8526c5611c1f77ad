/* supports.c - see supports.h. A candidate every SUPPORT_SPACING m of track (the old posts'
 * places) where the track is high and faces up. It stands straight down if its column keeps
 * SUPPORT_CLEAR from the centreline of every other part of the track (a figure-eight's lower
 * pass runs under its upper one); else straight down a few metres along; else beside the
 * track with an arm; else not at all. */
#include <math.h>
#include "supports.h"
#include "vec.h"

#define STEP 0.25f          /* centreline sample spacing */
#define SAMPLES_MAX 16384   /* 4 km at STEP; a longer track is sampled coarser, with a wider margin */
#define HIGH_Y 1.5f         /* the old rule: high parts that face up stand on a post */
#define UP_Y 0.3f
#define MIN_GAP 2.0f        /* metres along between neighbours, so moved posts never pile up */
#define EPS 0.01f

typedef struct centreline {
    coaster_vec3 p[SAMPLES_MAX]; /* sample i at loop distance i * step */
    int n;
    float step, length;
} centreline;

static centreline line; /* 196 KB: static, filled once per call */

static const float shifts[] = {0, 1, -1, 2, -2, 3, -3};         /* straight down, moved along */
static const float arm_shifts[] = {0, 1.5f, -1.5f, 3, -3};      /* offset posts */
static const float reaches[] = {2, 2.5f, 3, 4, 5, 6};           /* arm lengths, metres */
#define COUNT(a) ((int)(sizeof a / sizeof a[0]))

static void sample_line(const coaster_track *tr, centreline *c)
{
    float n;
    int i;
    c->length = coaster_track_length(tr);
    n = ceilf(c->length / STEP);
    c->n = n < 1.0f ? 1 : n > (float)SAMPLES_MAX ? SAMPLES_MAX : (int)n;
    c->step = c->length / (float)c->n;
    for (i = 0; i < c->n; i++) {
        coaster_point s;
        coaster_track_point(tr, COASTER_BY_DISTANCE, (float)i * c->step, 0, &s, NULL);
        c->p[i] = s.pos;
    }
}

/* Squared distance from q to the segment a-b. */
static float seg_dist2(coaster_vec3 q, coaster_vec3 a, coaster_vec3 b)
{
    coaster_vec3 ab = vec_sub(b, a), aq = vec_sub(q, a), d;
    float l2 = vec_dot(ab, ab), t = l2 > 0.0f ? vec_dot(aq, ab) / l2 : 0.0f;
    t = t < 0.0f ? 0.0f : t > 1.0f ? 1.0f : t;
    d = vec_sub(aq, vec_scale(ab, t));
    return vec_dot(d, d);
}

/* Loop distance between a and b, the short way round. */
static float along(const centreline *c, float a, float b)
{
    float d = fabsf(a - b);
    return d > 0.5f * c->length ? c->length - d : d;
}

/* Does the support keep its clearance from every part of the track but its own? The true
 * centreline is within step/2 of a sample, so samples must clear by that much more, and
 * samples up to step/2 inside the own stretch count too. The box test skips most samples. */
static int clear_of_track(const centreline *c, const support *s)
{
    coaster_vec3 foot = vec_make(s->foot_x, s->ground_y, s->foot_z), top = vec_make(s->foot_x, s->top_y, s->foot_z);
    coaster_vec3 arm = vec_make(s->carried.x, s->top_y, s->carried.z);
    float r = SUPPORT_CLEAR + 0.5f * c->step + EPS, r2 = r * r, own = SUPPORT_OWN - 0.5f * c->step;
    float x0 = fminf(top.x, arm.x) - r, x1 = fmaxf(top.x, arm.x) + r;
    float z0 = fminf(top.z, arm.z) - r, z1 = fmaxf(top.z, arm.z) + r;
    float y0 = s->ground_y - r, y1 = s->top_y + r;
    int i;
    for (i = 0; i < c->n; i++) {
        coaster_vec3 q = c->p[i];
        if (q.x < x0 || q.x > x1 || q.z < z0 || q.z > z1 || q.y < y0 || q.y > y1) continue;
        if (along(c, (float)i * c->step, s->distance) < own) continue;
        if (seg_dist2(q, foot, top) < r2 || (s->offset && seg_dist2(q, top, arm) < r2)) return 0;
    }
    return 1;
}

/* The point at loop distance d, if a post may carry it: high, facing up. */
static int carriable(const coaster_track *tr, float d, coaster_point *p)
{
    return coaster_track_point(tr, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, p, NULL) == COASTER_OK && p->pos.y > HIGH_Y && p->up.y > UP_Y;
}

/* A support for p: straight down (reach 0), or standing `reach` m to its right (> 0) or
 * left (< 0), square to the track's run over the ground. */
static int make(const coaster_point *p, float reach, float shift, support *s)
{
    float h = vec_len_xz(p->tangent);
    if (reach != 0.0f && h < 0.1f) return 0; /* near vertical: no "beside" to stand at */
    s->distance = p->distance;
    s->carried = p->pos;
    s->foot_x = p->pos.x;
    s->foot_z = p->pos.z;
    if (reach != 0.0f) {
        s->foot_x -= p->tangent.z / h * reach; /* (-tz, tx) is the right, as tangent x up */
        s->foot_z += p->tangent.x / h * reach;
    }
    s->ground_y = 0.0f;
    s->top_y = p->pos.y + 0.05f * p->up.y; /* under the tie */
    s->offset = reach != 0.0f;
    s->shift = shift;
    return 1;
}

/* Is loop distance d far enough from the neighbours placed (prev, and first across the seam)? */
static int spaced(const centreline *c, float d, const support *out, int n)
{
    return n == 0 || (along(c, d, out[n - 1].distance) >= MIN_GAP && along(c, d, out[0].distance) >= MIN_GAP);
}

/* Straight down at the candidate or moved along; 1 if one fits. */
static int place_straight(const coaster_track *tr, float d0, support *out, int n)
{
    int i;
    for (i = 0; i < COUNT(shifts); i++) {
        coaster_point p;
        if (carriable(tr, d0 + shifts[i], &p) && spaced(&line, p.distance, out, n) &&
            make(&p, 0.0f, shifts[i], &out[n]) && clear_of_track(&line, &out[n]))
            return 1;
    }
    return 0;
}

/* Beside the track with an arm, the raised side of a banked track first (its tie is above
 * the arm there), the shortest arm that fits; 1 if one fits. */
static int place_offset(const coaster_track *tr, float d0, support *out, int n)
{
    int i, k, side;
    for (i = 0; i < COUNT(arm_shifts); i++) {
        coaster_point p;
        float first;
        if (!carriable(tr, d0 + arm_shifts[i], &p) || !spaced(&line, p.distance, out, n)) continue;
        first = p.lateral.y >= 0.0f ? 1.0f : -1.0f;
        for (k = 0; k < COUNT(reaches); k++)
            for (side = 0; side < 2; side++)
                if (make(&p, (side ? -first : first) * reaches[k], arm_shifts[i], &out[n]) &&
                    clear_of_track(&line, &out[n]))
                    return 1;
    }
    return 0;
}

int supports_place(const coaster_track *tr, support *out, int max, supports_stats *stats)
{
    supports_stats st = {0, 0, 0, 0, 0};
    float len = coaster_track_length(tr);
    int nties = len > (float)SUPPORTS_TIES_MAX ? SUPPORTS_TIES_MAX : (int)floorf(len), i, n = 0;
    if (nties > 0) sample_line(tr, &line);
    for (i = 0; i < nties && n < max; i += SUPPORT_SPACING) {
        float d0 = (float)i * len / (float)nties;
        coaster_point p;
        if (!carriable(tr, d0, &p)) continue;
        st.candidates++;
        if (place_straight(tr, d0, out, n)) {
            st.moved += out[n].shift != 0.0f;
        } else if (place_offset(tr, d0, out, n)) {
            st.offset++;
        } else {
            st.dropped++;
            continue;
        }
        n++;
    }
    st.placed = n;
    if (stats) *stats = st;
    return n;
}
