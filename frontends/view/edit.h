/* edit.h - the viewer's edits of the running track: moving a control point (a handle's opposite
 * mirrors it, so the joint stays C1, unless joints are broken; a joint carries both its handles),
 * the drag's constraint (the ground plane through the point, or with Shift up and down only),
 * inserting and deleting a segment, and undo and redo over a fixed ring of snapshots. It reads and
 * writes only the track's public fields, through the library's calls, and allocates nothing.
 * Each segment carries its origin: which segment of the files read it is (-1: made since), for
 * tracksave to keep the files' lines of the segments that did not change. */
#ifndef COASTER_EDIT_H
#define COASTER_EDIT_H
#include "coaster.h"

#define EDIT_RING 128 /* snapshots kept: the track now and EDIT_RING - 1 steps back */
/* The editor keeps tracks of up to this many segments (an origin is a signed char); a larger
 * track is ridden and shown but not edited (edit_off says why). */
#define EDIT_MAX_SEGMENTS 127

/* The editable part of a track (not its ~900 KiB of tables), and its segments' origins. */
typedef struct edit_snap {
    int count;
    coaster_vec3 cp[EDIT_MAX_SEGMENTS][4];
    unsigned char lift[EDIT_MAX_SEGMENTS], bank_fixed[EDIT_MAX_SEGMENTS];
    float lift_speed[EDIT_MAX_SEGMENTS], bank_deg[EDIT_MAX_SEGMENTS];
    int src_line[EDIT_MAX_SEGMENTS];
    coaster_section section[EDIT_MAX_SEGMENTS][COASTER_SECTIONS];
    signed char origin[EDIT_MAX_SEGMENTS]; /* last: a shape is what comes before it */
} edit_snap;

typedef struct edit {
    edit_snap ring[EDIT_RING], tmp;
    edit_snap saved;            /* the shape last saved (or read) */
    int cur, back, fwd;         /* the ring's entry the track is in; steps to undo; to redo */
    signed char origin[EDIT_MAX_SEGMENTS];      /* the running track's segments' */
    signed char base_origin[EDIT_MAX_SEGMENTS]; /* those of the track T goes back to */
    signed char morph_origin[EDIT_MAX_SEGMENTS];
    int morph_count, morphing;  /* a morph runs to a track of these origins and count */
    int off;                    /* 1: the track has more than EDIT_MAX_SEGMENTS: no edits */
    int broken;                 /* joints broken: a handle moves alone (a deliberate kink) */
    int dragging, vertical;     /* a drag runs: on the ground plane or up and down */
    coaster_vec3 anchor, offset, normal; /* its plane's point and the point's offset from the cursor's hit */
} edit;

/* Start on a built track; from_files: its segments are the files' (else a random track's). */
void edit_init(edit *ed, const coaster_track *tr, int from_files);
/* Move point pt (0..3) of segment s to pos, as said above (coaster_track_move_point, with
 * COASTER_MOVE_BREAK while the joints are broken); rebuilds. 0, or -1 with st filled (a point
 * beyond COASTER_MAX_COORD): the track unchanged. Not yet a step: edit_commit makes it one. */
int edit_move(edit *ed, coaster_track *tr, int s, int pt, coaster_vec3 pos, coaster_status *st);
/* The track as it is now becomes an undo step, if it changed (the redo steps go). 1 if it did. */
int edit_commit(edit *ed, const coaster_track *tr);
/* Split segment s at its middle (the curve unchanged) / remove it (its neighbours joined): one step
 * each. 0, or -1 with st filled (the track unchanged). */
int edit_insert(edit *ed, coaster_track *tr, int s, coaster_status *st);
int edit_delete(edit *ed, coaster_track *tr, int s, coaster_status *st);
/* One step back / forward (what is not yet a step becomes one first). 1 if it moved, 0 at the end. */
int edit_undo(edit *ed, coaster_track *tr);
int edit_redo(edit *ed, coaster_track *tr);
int edit_can_undo(const edit *ed);
int edit_can_redo(const edit *ed);

/* The drag of a point at p, given the cursor's ray (eye, dir) at the press: on the ground plane
 * through p, or (vertical) up and down. edit_drag_to: where the point goes for the ray now (the
 * constraint may change on the way: it restarts from `at`, the point's place); 0 if the ray misses
 * the plane (the point stays). edit_drag_end: the drag is one step. */
void edit_drag_begin(edit *ed, coaster_vec3 p, coaster_vec3 eye, coaster_vec3 dir, int vertical);
int edit_drag_to(edit *ed, coaster_vec3 at, coaster_vec3 eye, coaster_vec3 dir, int vertical, coaster_vec3 *out);
void edit_drag_end(edit *ed, const coaster_track *tr);

/* A morph to a track whose segments have these origins (NULL: none, a random track) and count
 * started; it ended (landed or stopped where it stood): the track is then one step. */
void edit_morph_start(edit *ed, const signed char *origin, int count);
void edit_morph_end(edit *ed, const coaster_track *tr);
/* The origins of tr's segments (NULL: none): a running morph's target's while its count is tr's. */
const signed char *edit_origins(const edit *ed, const coaster_track *tr);
/* T's track is the running one now (keep its origins) / the files were read again: the origins
 * are the new files' (the steps before it keep their shapes, not their lines). */
void edit_mark_base(edit *ed);
const signed char *edit_base_origins(const edit *ed);
void edit_files_reread(edit *ed, int count);
/* The track is saved as it is now / is its shape the one last saved (or read)? */
void edit_mark_saved(edit *ed, const coaster_track *tr);
int edit_is_saved(const edit *ed, const coaster_track *tr);
#endif
