/* morph.c - lerp one track's control points into another's, as the report did (with our
 * smoothstep easing, and our splitting when the segment counts differ). */
#include <string.h>
#include "internal.h"

static float polygon_length(const vec3 cp[4])
{
    return coaster_priv_len(v_sub(cp[1], cp[0])) + coaster_priv_len(v_sub(cp[2], cp[1])) +
           coaster_priv_len(v_sub(cp[3], cp[2]));
}

/* One side of a morph: control points and per-segment flags, split in step. */
typedef coaster_morph_side_ side;

/* A segment's sections onto its halves at t = 0.5: each keeps the part of the curve it had. */
static void split_sections(const coaster_section in[COASTER_SECTIONS], coaster_section left[COASTER_SECTIONS],
                           coaster_section right[COASTER_SECTIONS])
{
    int i, nl = 0, nr = 0;
    coaster_section src[COASTER_SECTIONS];
    memcpy(src, in, sizeof src);
    memset(left, 0, sizeof src);
    memset(right, 0, sizeof src);
    for (i = 0; i < COASTER_SECTIONS; i++) {
        coaster_section c = src[i];
        if (c.kind == COASTER_SECTION_NONE) continue;
        if (c.from < 0.5f) {
            left[nl] = c;
            left[nl].from = 2.0f * c.from;
            left[nl++].to = c.to < 0.5f ? 2.0f * c.to : 1.0f;
        }
        if (c.to > 0.5f) {
            right[nr] = c;
            right[nr].from = c.from > 0.5f ? 2.0f * c.from - 1.0f : 0.0f;
            right[nr++].to = 2.0f * c.to - 1.0f;
        }
    }
}

static void split_longest(side m, int *count)
{
    int i, best = 0;
    float bl = -1.0f;
    vec3 l[4], r[4];
    vec3 (*cp)[4] = m.cp;
    for (i = 0; i < *count; i++) {
        float len = polygon_length(cp[i]);
        if (len > bl) { bl = len; best = i; }
    }
    coaster_bezier_split(cp[best], 0.5f, l, r, NULL);
    for (i = *count; i > best + 1; i--) {
        memcpy(cp[i], cp[i - 1], sizeof cp[i]);
        m.lift[i] = m.lift[i - 1];
        m.speed[i] = m.speed[i - 1];
        m.bank[i] = m.bank[i - 1];
        m.deg[i] = m.deg[i - 1];
        memcpy(m.sec[i], m.sec[i - 1], sizeof m.sec[i]);
    }
    split_sections(m.sec[best], m.sec[best], m.sec[best + 1]);
    memcpy(cp[best], l, sizeof l);
    memcpy(cp[best + 1], r, sizeof r);
    m.lift[best + 1] = m.lift[best];
    m.speed[best + 1] = m.speed[best];
    m.bank[best + 1] = 0; /* the new joint's roll is interpolated, as it was */
    m.deg[best + 1] = 0.0f;
    (*count)++;
}

size_t coaster_morph_bytes(int segments)
{
    return segments >= 1 && segments <= COASTER_LIMIT_SEGMENTS ? COASTER_MORPH_BYTES(segments) : 0;
}

/* A side's arrays from the memory, in the order COASTER_PRIV_SIDE_BYTES counts them. */
static unsigned char *lay_side(side *m, unsigned char *at, size_t n)
{
    m->cp = (vec3(*)[4])(void *)at, at += COASTER_PRIV_A16(n * 48u);
    m->lift = at, at += COASTER_PRIV_A16(n);
    m->bank = at, at += COASTER_PRIV_A16(n);
    m->speed = (float *)(void *)at, at += COASTER_PRIV_A16(n * 4u);
    m->deg = (float *)(void *)at, at += COASTER_PRIV_A16(n * 4u);
    m->sec = (coaster_section(*)[COASTER_SECTIONS])(void *)at;
    return at + COASTER_PRIV_A16(n * 32u);
}

/* A track's segments into a side. */
static void take(side m, const coaster_track *t)
{
    size_t n = (size_t)t->count;
    memcpy(m.cp, t->cp, sizeof(vec3) * 4 * n);
    memcpy(m.lift, t->lift, n);
    memcpy(m.speed, t->lift_speed, sizeof(float) * n);
    memcpy(m.bank, t->bank_fixed, n);
    memcpy(m.deg, t->bank_deg, sizeof(float) * n);
    memcpy(m.sec, t->section, sizeof t->section[0] * n);
}

coaster_result coaster_morph_start(coaster_morph *morph, void *mem, size_t size, const coaster_track *from,
                                   const coaster_track *to, float seconds, coaster_status *st)
{
    int nf, nt;
    size_t need;
    unsigned char *at;
    coaster_result r;
    if (!morph || !mem) return coaster_priv_error(st, COASTER_EINVAL, "NULL morph or memory");
    if ((r = coaster_priv_check_track(from, 0, st)) != COASTER_OK || (r = coaster_priv_check_track(to, 0, st)) != COASTER_OK)
        return r;
    if (from->count < 1 || to->count < 1 || !(seconds >= 0.0f) || !f_finite(seconds))
        return coaster_priv_error(st, COASTER_EINVAL, "morph needs two non-empty tracks and a duration >= 0");
    nf = from->count;
    nt = to->count;
    need = COASTER_MORPH_BYTES(nf > nt ? nf : nt);
    if (size < need) return coaster_priv_failn(st, COASTER_ESPACE, coaster_priv_at(0, -1), "morph memory too small: ", (long)need, " bytes needed (coaster_morph_bytes)");
    memset(morph, 0, sizeof *morph);
    morph->cap_ = nf > nt ? nf : nt;
    at = (unsigned char *)mem + ((16u - (size_t)((uintptr_t)mem & 15u)) & 15u);
    at = lay_side(&morph->from_, at, (size_t)morph->cap_);
    at = lay_side(&morph->to_, at, (size_t)morph->cap_);
    lay_side(&morph->target_, at, (size_t)morph->cap_);
    take(morph->from_, from);
    take(morph->to_, to);
    take(morph->target_, to);
    while (nf < nt) split_longest(morph->from_, &nf);
    while (nt < nf) split_longest(morph->to_, &nt);
    morph->count_ = nf;
    morph->target_count_ = to->count;
    morph->duration_ = seconds;
    morph->active_ = 1;
    return COASTER_OK;
}

void coaster_morph_stop(coaster_morph *morph)
{
    if (morph) morph->active_ = 0;
}

int coaster_morph_active(const coaster_morph *morph) { return morph && morph->active_; }

/* The end: the target itself, with its own segments (not the split ones the lerp used). */
static coaster_result land(const coaster_morph *m, coaster_track *track, coaster_status *st)
{
    int s;
    size_t n = (size_t)m->target_count_;
    track->count = m->target_count_;
    memcpy(track->cp, m->target_.cp, sizeof(vec3) * 4 * n);
    memcpy(track->lift, m->target_.lift, n);
    memcpy(track->bank_fixed, m->target_.bank, n);
    memcpy(track->lift_speed, m->target_.speed, sizeof(float) * n);
    memcpy(track->bank_deg, m->target_.deg, sizeof(float) * n);
    memcpy(track->section, m->target_.sec, sizeof track->section[0] * n);
    for (s = 0; s < m->target_count_; s++) track->src_line[s] = 0;
    return coaster_track_build(track, st);
}

static coaster_result shape(coaster_morph *m, coaster_track *track, float f, coaster_status *st)
{
    float e = f * f * (3.0f - 2.0f * f); /* smoothstep: starts and lands gently */
    int s, i;
    if (f >= 1.0f) return land(m, track, st);
    track->count = m->count_;
    for (s = 0; s < m->count_; s++) {
        const side *a = &m->from_, *b = &m->to_, *near = f < 0.5f ? a : b;
        for (i = 0; i < 4; i++) track->cp[s][i] = v_lerp(a->cp[s][i], b->cp[s][i], e);
        track->lift[s] = near->lift[s];
        track->lift_speed[s] = near->speed[s];
        memcpy(track->section[s], near->sec[s], sizeof track->section[s]);
        track->src_line[s] = 0;
        /* a fixed roll on both sides is lerped; one fixed on one side only holds until halfway */
        track->bank_fixed[s] = a->bank[s] && b->bank[s] ? 1 : near->bank[s];
        track->bank_deg[s] = a->bank[s] && b->bank[s] ? a->deg[s] + (b->deg[s] - a->deg[s]) * e : near->deg[s];
    }
    return coaster_track_build(track, st);
}

coaster_result coaster_morph_advance(coaster_morph *morph, coaster_track *track, float dt, int *done,
                                     coaster_status *st)
{
    float f0, f;
    coaster_result r;
    if ((r = coaster_priv_check_track(track, 0, st)) != COASTER_OK) return r;
    if (!morph || !(dt >= 0.0f) || !f_finite(dt)) return coaster_priv_error(st, COASTER_EINVAL, "NULL morph or dt not >= 0");
    if (!morph->active_) { if (done) *done = 1; return COASTER_OK; } /* also a zeroed, never started one */
    if (track->cap_ < morph->cap_ || !track->work_) return coaster_priv_full(track, -1, st);
    f0 = morph->duration_ > 0.0f ? morph->elapsed_ / morph->duration_ : 1.0f;
    morph->elapsed_ += dt;
    f = morph->duration_ > 0.0f ? morph->elapsed_ / morph->duration_ : 1.0f;
    if (f >= 1.0f) f = 1.0f;
    r = shape(morph, track, f, st);
    if (r != COASTER_OK) { /* an in-between shape that cannot be built: keep the last good one */
        morph->elapsed_ -= dt;
        shape(morph, track, f0 > 1.0f ? 1.0f : f0, NULL);
        return r;
    }
    if (f >= 1.0f) morph->active_ = 0;
    if (done) *done = !morph->active_;
    return COASTER_OK;
}
