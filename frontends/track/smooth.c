/* smooth.c - see smooth.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "trackmem.h"
#include "smooth.h"
#include "trackload.h"
#include "where.h"

/* A joint this close to C2 already is left as it is (smoothing twice moves nothing). */
#define SMOOTH_C2_JUMP 1e-4f   /* 1/m */
#define SMOOTH_KINK 0.01f      /* degrees */

static float moved_by(coaster_vec3 a, coaster_vec3 b)
{
    float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return sqrtf(dx * dx + dy * dy + dz * dz);
}

static void worst_joint(const coaster_track *t, float *kink, float *jump)
{
    int s;
    *kink = *jump = 0.0f;
    for (s = 0; s < t->count; s++) {
        coaster_joint j;
        if (coaster_track_joint(t, s, &j, NULL) != COASTER_OK) continue;
        if (j.kink_deg > *kink) *kink = j.kink_deg;
        if (j.curvature_jump > *jump) *jump = j.curvature_jump;
    }
}

static void report_moved(const coaster_track *before, const coaster_track *after, const cli_track_opts *o, const char *what)
{
    float k0, j0, k1, j1;
    int s, i, n = 0;
    for (s = 0; s < after->count; s++)
        for (i = 1; i <= 2; i++) {
            float d = moved_by(before->cp[s][i], after->cp[s][i]);
            if (!(d > 1e-6f)) continue;
            fprintf(stderr, "coaster-track: %s: segment %d handle %d moved %.3f m\n", where_segment(o, after, s), s, i, d);
            n++;
        }
    worst_joint(before, &k0, &j0);
    worst_joint(after, &k1, &j1);
    fprintf(stderr, "coaster-track: %s joints: %d handle%s moved; largest kink %.2f -> %.2f deg, curvature jump "
            "%.4f -> %.4f 1/m\n", what, n, n == 1 ? "" : "s", k0, k1, j0, j1);
}

/* C1 where a joint kinks, by the library's rule (the shorter of its two handles becomes the mirror
 * of the longer); joints without a kink keep theirs. */
static coaster_result mirror_kinks(coaster_track *t, coaster_status *st)
{
    unsigned char *kinked = malloc((size_t)t->count + 1);
    int s, n = t->count;
    coaster_result r = COASTER_OK;
    if (!kinked) cli_die(EXIT_RUNTIME, "out of memory");
    for (s = 0; s < n && r == COASTER_OK; s++) { /* all read from the build first */
        coaster_joint j = {0.0f, 0.0f, 0};
        r = coaster_track_joint(t, s, &j, st);
        kinked[s] = j.kink_deg > SMOOTH_KINK;
    }
    for (s = 0; s < n && r == COASTER_OK; s++)
        if (kinked[s]) r = coaster_track_make_joint_c1(t, s, COASTER_C1_LONGER, st);
    free(kinked);
    return r;
}

void smooth_run(const cli_track_opts *o, int c2, coaster_track *t)
{
    static coaster_track before;
    coaster_status st;
    char err[4200];
    float kink, jump;
    int rc = trackload_load(t, o, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
    trackmem_assign_or_die(&before, t);
    worst_joint(t, &kink, &jump);
    if (kink <= SMOOTH_KINK && (!c2 || jump <= SMOOTH_C2_JUMP)) {
        fprintf(stderr, "coaster-track: the joints are %s already (largest kink %.3f deg, curvature jump %.5f 1/m): "
                "nothing moved\n", c2 ? "C2" : "C1", kink, jump);
        return;
    }
    if ((c2 ? coaster_track_make_c2(t, &st) : mirror_kinks(t, &st)) != COASTER_OK ||
        coaster_track_build(t, &st) != COASTER_OK)
        cli_die(EXIT_USAGE, "%s: cannot smooth the track: %s", where_segment(o, t, st.segment < 0 ? 0 : st.segment),
                st.message);
    report_moved(&before, t, o, c2 ? "C2" : "C1");
}
