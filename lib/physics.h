/* physics.h - the ride's physics shared by the tick (physics.c), the classic and constant modes,
 * the ride's state query and the auto-bank's energy walk; not installed. */
#ifndef COASTER_PHYSICS_H
#define COASTER_PHYSICS_H
#include "curve.h"

/* Energy lost per metre, per unit mass: rolling friction on the normal load
 * (centripetal plus gravity's part across the track) and quadratic air drag
 * (drag_per_kg = drag / mass, divided once per ride). */
static inline float coaster_priv_loss_per_m(const coaster_ride_desc *d, float drag_per_kg, vec3 t, vec3 k, float v)
{
    const float g = d->gravity;
    vec3 n = v_add(v_scale(k, v * v), v3(-g * t.y * t.x, g - g * t.y * t.y, -g * t.y * t.z));
    return d->friction * COASTER_SQRTF(v_dot(n, n)) + drag_per_kg * v * v;
}

/* Track where nothing acts on the car: no section, no chain, no floor speed (most of a ride). */
static inline int coaster_priv_unpowered(const coaster_track *tr, int seg, const coaster_ride_desc *d)
{
    return !(tr->lift[seg] | tr->section[seg][0].kind) && !(d->min_speed > 0.0f);
}

/* v^2 of a car that arrives at (seg, t) with v2 (negative: it could not get there) after what
 * the track does to it over ds metres: a lift, a station or a launch adds energy (*added, and
 * the car is carried forwards), brakes and station tyres take it down to their speed. A chain
 * or tyres holding a car at their speed keep it there; a slower car is brought up to `drive`
 * (its speed before the step plus COASTER_DRIVE_G g dt), not to their speed in one tick. The
 * physics tick and the auto-bank's energy walk share it, so they agree on every section. */
static inline float coaster_priv_powered_v2(const coaster_track *tr, int seg, float t, const coaster_ride_desc *d,
                                            float v2, float ds, float drive, int *added)
{
    float sp = 0.0f, fl = d->min_speed, pf = 0.0f; /* the floor (at once), the chain or tyres (driven) */
    int kind;
    if (coaster_priv_unpowered(tr, seg, d)) return v2;
    kind = tr->section[seg][0].kind ? coaster_priv_section(tr, seg, t, &sp) : COASTER_SECTION_NONE;
    if (kind == COASTER_SECTION_NONE && tr->lift[seg])
        pf = tr->lift_speed[seg] > 0.0f ? tr->lift_speed[seg] : d->lift_speed;
    if (kind == COASTER_SECTION_STATION) pf = sp;
    if (kind == COASTER_SECTION_LAUNCH && v2 < sp * sp) {
        float up = (v2 > 0.0f ? v2 : 0.0f) + COASTER_LAUNCH_G * d->gravity * 2.0f * ds;
        v2 = up < sp * sp ? up : sp * sp;
        *added = 1;
    }
    if (fl > 0.0f && !(v2 >= fl * fl)) {
        v2 = fl * fl;
        *added = 1;
    }
    if (pf > 0.0f && !(v2 >= pf * pf)) { /* brought up to speed by at most `drive` this step */
        float w = drive >= pf ? pf : drive;
        if (!(v2 >= w * w)) v2 = w * w;
        *added = 1;
    }
    if ((kind == COASTER_SECTION_BRAKE || kind == COASTER_SECTION_STATION) && v2 > sp * sp) {
        float dn = v2 - COASTER_BRAKE_G * d->gravity * 2.0f * ds;
        v2 = dn > sp * sp ? dn : sp * sp;
    }
    return v2;
}

/* Height above the track's first control point: the physics' potential energy is
 * measured from there, so a ride does not depend on where the track sits (at y = 1e6 a
 * float position has 6 cm steps; the difference from the start is exact). */
static inline float coaster_priv_height(const coaster_track *tr, int seg, float t)
{
    const float(*c)[4] = (const float(*)[4])tr->coef_[seg];
    return (c[0][1] - tr->cp[0][0].y) + t * (c[1][1] + t * (c[2][1] + t * c[3][1]));
}

/* Ride internals shared by ride.c, classic.c and physics.c. */
typedef void (*coaster_priv_tick_fn)(coaster_ride *ride, const coaster_track *tr);
void coaster_priv_tick_classic(coaster_ride *ride, const coaster_track *tr);
void coaster_priv_tick_constant(coaster_ride *ride, const coaster_track *tr);
void coaster_priv_tick_physics(coaster_ride *ride, const coaster_track *tr);
void coaster_priv_physics_place(coaster_ride *ride, const coaster_track *tr);
void coaster_priv_classic_place(coaster_ride *ride, const coaster_track *tr);
void coaster_priv_wrap(coaster_ride *ride, const coaster_track *tr);
int coaster_priv_classic_constant(const coaster_track *tr, const coaster_ride_desc *d);
#define COASTER_CLASSIC_RATE 60.0f
#define COASTER_CLASSIC_START_STEP 0.0007f


#endif
