/* report.h - the coursework report's own code, transcribed once: its Lerp,
 * ComputeBezier and PointOnSpline (the baselines of `make bench` and the
 * cross-checks of the tests) and its CheckSlope if-chain (the classic mode's
 * reference). Not part of libcoaster.
 * A transcription into C, not a literal copy: references became pointers;
 * Lerp's argument order (dest, a, b, t) is assumed from its uses; PointOnSpline
 * takes the curve's four points instead of a BCurve whose points[1..4] they were;
 * CheckSlope's doubles (0.5) are floats (0.5f), it takes k instead of computing
 * it from the report's mixed expression, and its `rot = ...` side effects, which
 * only turned the teapot, are dropped. */
#ifndef COASTER_REPORT_H
#define COASTER_REPORT_H
#include <math.h>

typedef struct { float x, y, z; } GLfloatPoint;

static inline void Lerp(GLfloatPoint *dest, const GLfloatPoint *a, const GLfloatPoint *b, float t)
{
    dest->x = a->x + (b->x - a->x) * t;
    dest->y = a->y + (b->y - a->y) * t;
    dest->z = a->z + (b->z - a->z) * t;
}

static inline void ComputeBezier(GLfloatPoint *dest, const GLfloatPoint *a, const GLfloatPoint *b,
                                 const GLfloatPoint *c, const GLfloatPoint *d, float t)
{
    GLfloatPoint ab, bc, cd, abbc, bccd;
    Lerp(&ab, a, b, t);
    Lerp(&bc, b, c, t);
    Lerp(&cd, c, d, t);
    Lerp(&abbc, &ab, &bc, t);
    Lerp(&bccd, &bc, &cd, t);
    Lerp(dest, &abbc, &bccd, t);
}

/* Bernstein form with powf; p[0..3] are the curve's control points. */
static inline GLfloatPoint PointOnSpline(const GLfloatPoint *p, float t)
{
    float t0 = 1 - t, t1 = powf(t0, 3), t2 = powf(t, 3);
    GLfloatPoint r;
    r.x = t1 * p[0].x + 3 * t * t0 * t0 * p[1].x + 3 * t * t * t0 * p[2].x + t2 * p[3].x;
    r.y = t1 * p[0].y + 3 * t * t0 * t0 * p[1].y + 3 * t * t * t0 * p[2].y + t2 * p[3].y;
    r.z = t1 * p[0].z + 3 * t * t0 * t0 * p[1].z + 3 * t * t * t0 * p[2].z + t2 * p[3].z;
    return r;
}

/* The report's CheckSlope if-chain, transcribed literally (with m, g, dt as the ride uses). */
static inline float report_check_slope(float step, float k, float dt)
{
    const float m = 50.0f;
    float pe = (dt * (0.5f * m * 9.8f)) * 0.01f, ke = (dt * (m * 9.8f)) * 0.01f;
#define L(g, t) (step + ((t) - step) * (g))
    if (k > 2.5f) step = L(pe, 0.000001f);
    else if (k > 2.3f && k < 2.5f) step = L(pe, 0.0000005f);
    else if (k > 2.0f && k < 2.3f) step = L(pe, 0.0000003f);
    else if (k > 1.8f && k < 2.0f) step = L(pe, 0.0000002f);
    else if (k > 1.7f && k < 1.8f) step = L(pe, 0.00000015f);
    else if (k > 1.6f && k < 1.7f) step = L(pe, 0.0000001f);
    else if (k > 1.4f && k < 1.6f) step = L(pe, 0.00000009f);
    else if (k > 1.2f && k < 1.4f) step = L(pe, 0.00000001f);
    else if (k > 1.0f && k < 1.1f) step = L(ke, 0.0005f);
    else if (k > 0.8f && k < 1.0f) step = L(ke, 0.0006f);
    else if (k > 0.6f && k < 0.8f) step = L(ke, 0.0009f);
    else if (k > 0.4f && k < 0.6f) step = L(ke, 0.0007f);
    else if (k > 0.2f && k < 0.4f) step = L(ke, 0.002f);
    else if (k < 0.2f) step = L(ke, 0.0007f);
#undef L
    return step;
}
#endif
