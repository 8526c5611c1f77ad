/* edit.c - see edit.h. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "edit.h"
#include "trackmem.h"
#include "vec.h"

/* The track's editable part (the padding zeroed, so that equal shapes compare equal). */
static void take(edit_snap *s, const coaster_track *tr, const signed char *origin)
{
    int n = tr->count, i, k;
    memset(s, 0, sizeof *s);
    s->count = n;
    memcpy(s->cp, tr->cp, (size_t)n * sizeof tr->cp[0]);
    memcpy(s->lift, tr->lift, (size_t)n);
    memcpy(s->bank_fixed, tr->bank_fixed, (size_t)n);
    memcpy(s->lift_speed, tr->lift_speed, (size_t)n * sizeof tr->lift_speed[0]);
    memcpy(s->bank_deg, tr->bank_deg, (size_t)n * sizeof tr->bank_deg[0]);
    memcpy(s->src_line, tr->src_line, (size_t)n * sizeof tr->src_line[0]);
    for (i = 0; i < n; i++)
        for (k = 0; k < COASTER_SECTIONS; k++) {
            s->section[i][k].kind = tr->section[i][k].kind;
            s->section[i][k].speed = tr->section[i][k].speed;
            s->section[i][k].from = tr->section[i][k].from;
            s->section[i][k].to = tr->section[i][k].to;
        }
    memset(s->origin, -1, sizeof s->origin);
    if (origin) memcpy(s->origin, origin, (size_t)n);
}

/* A snapshot back into the track, built. */
static void put(const edit_snap *s, coaster_track *tr, signed char *origin)
{
    int n = s->count;
    if (trackmem_grow(tr, n) != 0) return; /* out of memory: the track stays as it is */
    tr->count = n;
    memcpy(tr->cp, s->cp, (size_t)n * sizeof tr->cp[0]);
    memcpy(tr->lift, s->lift, (size_t)n);
    memcpy(tr->bank_fixed, s->bank_fixed, (size_t)n);
    memcpy(tr->lift_speed, s->lift_speed, (size_t)n * sizeof tr->lift_speed[0]);
    memcpy(tr->bank_deg, s->bank_deg, (size_t)n * sizeof tr->bank_deg[0]);
    memcpy(tr->src_line, s->src_line, (size_t)n * sizeof tr->src_line[0]);
    memcpy(tr->section, s->section, (size_t)n * sizeof tr->section[0]);
    memcpy(origin, s->origin, sizeof s->origin);
    coaster_track_build(tr, NULL); /* it was built in this shape before */
}

static int same_shape(const edit_snap *a, const edit_snap *b) { return !memcmp(a, b, offsetof(edit_snap, origin)); }
static int same(const edit_snap *a, const edit_snap *b) { return !memcmp(a, b, sizeof *a); }

void edit_init(edit *ed, const coaster_track *tr, int from_files)
{
    int i;
    memset(ed, 0, sizeof *ed);
    if ((ed->off = tr->count > EDIT_MAX_SEGMENTS) != 0) return;
    for (i = 0; i < EDIT_MAX_SEGMENTS; i++) ed->origin[i] = (signed char)(from_files && i < tr->count ? i : -1);
    memcpy(ed->base_origin, ed->origin, sizeof ed->origin);
    take(&ed->ring[0], tr, ed->origin);
    memcpy(&ed->saved, &ed->ring[0], sizeof ed->saved);
}

/* 1 (and st filled) if the editor does not keep a track this large. */
static int too_large(edit *ed, const coaster_track *tr, int more, coaster_status *st)
{
    ed->off = tr->count + more > EDIT_MAX_SEGMENTS;
    if (!ed->off || !st) return ed->off;
    st->code = COASTER_ECAPACITY;
    snprintf(st->message, sizeof st->message, "the editor keeps tracks of up to %d segments", EDIT_MAX_SEGMENTS);
    return 1;
}

int edit_commit(edit *ed, const coaster_track *tr)
{
    int next = (ed->cur + 1) % EDIT_RING;
    if (too_large(ed, tr, 0, NULL)) return 0;
    take(&ed->tmp, tr, ed->origin);
    if (same(&ed->tmp, &ed->ring[ed->cur])) return 0;
    memcpy(&ed->ring[next], &ed->tmp, sizeof ed->tmp); /* over the oldest step once the ring is full */
    ed->cur = next;
    ed->fwd = 0;
    if (ed->back < EDIT_RING - 1) ed->back++;
    return 1;
}

int edit_undo(edit *ed, coaster_track *tr)
{
    edit_commit(ed, tr);
    if (!ed->back) return 0;
    ed->cur = (ed->cur + EDIT_RING - 1) % EDIT_RING;
    ed->back--;
    ed->fwd++;
    put(&ed->ring[ed->cur], tr, ed->origin);
    return 1;
}

int edit_redo(edit *ed, coaster_track *tr)
{
    edit_commit(ed, tr); /* a change not yet a step is a new step: nothing to redo after it */
    if (!ed->fwd) return 0;
    ed->cur = (ed->cur + 1) % EDIT_RING;
    ed->fwd--;
    ed->back++;
    put(&ed->ring[ed->cur], tr, ed->origin);
    return 1;
}

int edit_can_undo(const edit *ed) { return ed->back; }
int edit_can_redo(const edit *ed) { return ed->fwd; }

int edit_move(edit *ed, coaster_track *tr, int s, int pt, coaster_vec3 pos, coaster_status *st)
{
    int flags = ed->broken ? COASTER_MOVE_BREAK : COASTER_MOVE_MIRROR;
    if (too_large(ed, tr, 0, st)) return -1;
    return coaster_track_move_point(tr, s, pt, pos, flags, st) == COASTER_OK ? 0 : -1;
}

int edit_insert(edit *ed, coaster_track *tr, int s, coaster_status *st)
{
    int n = tr->count;
    coaster_result r;
    if (too_large(ed, tr, 1, st)) return -1;
    edit_commit(ed, tr);
    while ((r = coaster_track_split_segment(tr, s, 0.5f, st)) == COASTER_ECAPACITY && trackmem_grow(tr, n + 1) == 0) {}
    if (r != COASTER_OK) return -1;
    memmove(&ed->origin[s + 2], &ed->origin[s + 1], (size_t)(n - s - 1));
    ed->origin[s + 1] = -1; /* no line of the files holds it */
    edit_commit(ed, tr);
    return 0;
}

int edit_delete(edit *ed, coaster_track *tr, int s, coaster_status *st)
{
    int n = tr->count;
    if (too_large(ed, tr, 0, st)) return -1;
    edit_commit(ed, tr);
    if (coaster_track_remove_segment(tr, s, st) != COASTER_OK) return -1;
    memmove(&ed->origin[s], &ed->origin[s + 1], (size_t)(n - s - 1)); /* the joined one keeps its own */
    ed->origin[n - 1] = -1;
    edit_commit(ed, tr);
    return 0;
}

/* Where the ray eye + u dir (u > 0, within 10 km) meets the plane through `on` with normal nrm. */
static int hit(coaster_vec3 eye, coaster_vec3 dir, coaster_vec3 on, coaster_vec3 nrm, coaster_vec3 *out)
{
    float den = vec_dot(dir, nrm), u;
    if (!(fabsf(den) > 1e-6f * vec_len(dir))) return 0;
    u = vec_dot(vec_sub(on, eye), nrm) / den;
    if (!(u > 0.0f) || u * vec_len(dir) > 10000.0f) return 0;
    *out = vec_add(eye, vec_scale(dir, u));
    return 1;
}

void edit_drag_begin(edit *ed, coaster_vec3 p, coaster_vec3 eye, coaster_vec3 dir, int vertical)
{
    coaster_vec3 h, flat = vec_make(dir.x, 0, dir.z);
    ed->dragging = 1;
    ed->vertical = vertical;
    ed->anchor = p;
    /* up and down: in the upright plane facing the view; else the ground plane through the point */
    ed->normal = !vertical ? vec_make(0, 1, 0) : vec_len(flat) > 1e-6f ? vec_unit(flat) : vec_make(0, 0, 1);
    ed->offset = hit(eye, dir, p, ed->normal, &h) ? vec_sub(p, h) : vec_make(0, 0, 0);
}

int edit_drag_to(edit *ed, coaster_vec3 at, coaster_vec3 eye, coaster_vec3 dir, int vertical, coaster_vec3 *out)
{
    coaster_vec3 h;
    if (!ed->dragging) return 0;
    if (vertical != ed->vertical) edit_drag_begin(ed, at, eye, dir, vertical); /* Shift pressed or let go */
    if (!hit(eye, dir, ed->anchor, ed->normal, &h)) return 0;
    h = vec_add(h, ed->offset);
    *out = vertical ? vec_make(ed->anchor.x, h.y, ed->anchor.z) : vec_make(h.x, ed->anchor.y, h.z);
    return 1;
}

void edit_drag_end(edit *ed, const coaster_track *tr)
{
    ed->dragging = 0;
    edit_commit(ed, tr); /* press to release: one step */
}

void edit_morph_start(edit *ed, const signed char *origin, int count)
{
    int i;
    for (i = 0; i < EDIT_MAX_SEGMENTS; i++) ed->morph_origin[i] = (signed char)(origin && i < count ? origin[i] : -1);
    ed->morph_count = count;
    ed->morphing = 1;
}

void edit_morph_end(edit *ed, const coaster_track *tr)
{
    int i;
    if (!ed->morphing) return;
    ed->morphing = 0;
    for (i = 0; i < EDIT_MAX_SEGMENTS; i++) ed->origin[i] = tr->count == ed->morph_count ? ed->morph_origin[i] : -1;
    edit_commit(ed, tr);
}

const signed char *edit_origins(const edit *ed, const coaster_track *tr)
{
    if (ed->morphing) return tr->count == ed->morph_count ? ed->morph_origin : NULL;
    return ed->origin;
}

void edit_mark_base(edit *ed) { memcpy(ed->base_origin, ed->origin, sizeof ed->origin); }
const signed char *edit_base_origins(const edit *ed) { return ed->base_origin; }

void edit_files_reread(edit *ed, int count)
{
    int i;
    for (i = 0; i < EDIT_RING; i++) memset(ed->ring[i].origin, -1, sizeof ed->ring[i].origin);
    memset(ed->origin, -1, sizeof ed->origin);
    for (i = 0; i < EDIT_MAX_SEGMENTS; i++) ed->base_origin[i] = (signed char)(i < count ? i : -1);
    edit_morph_start(ed, ed->base_origin, count); /* the files' track morphs in */
}

void edit_mark_saved(edit *ed, const coaster_track *tr)
{
    take(&ed->saved, tr, NULL);
    if (!ed->morphing) edit_commit(ed, tr);
}

int edit_is_saved(const edit *ed, const coaster_track *tr)
{
    static edit_snap now;
    take(&now, tr, NULL);
    return same_shape(&now, &ed->saved);
}
