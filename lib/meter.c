/* meter.c - the ride meter: one struct fed every tick, composed of the force envelope
 * (envelope.c), the limits by duration (judge.c), the statistics (stats.c) and, when read, the
 * ratings (rating.c). */
#include "internal.h"

coaster_result coaster_meter_init(coaster_meter *m, const coaster_track *track, const coaster_limits *limits,
                                  coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, COASTER_BUILT_TABLE, st);
    if (r != COASTER_OK) return r;
    if (!m) return coaster_priv_error(st, COASTER_EINVAL, "NULL meter");
    memset(m, 0, sizeof *m);
    coaster_priv_envelope_init(&m->env_, limits);
    coaster_priv_judge_init(m);
    coaster_priv_stats_init(&m->stats_, track->length_);
    m->ok_ = 1;
    return COASTER_OK;
}

void coaster_meter_add(coaster_meter *m, const coaster_ride_state *s, double dt)
{
    if (!m || !m->ok_ || !s) return;
    coaster_priv_envelope_add(&m->env_, s, dt);
    coaster_priv_judge_add(m, s, dt);
    coaster_priv_stats_add(&m->stats_, s, dt);
}

coaster_result coaster_meter_read(const coaster_meter *m, coaster_meter_report *out, coaster_status *st)
{
    if (!m || !out) return coaster_priv_error(st, COASTER_EINVAL, "NULL meter or report");
    if (!m->ok_) return coaster_priv_error(st, COASTER_EINVAL, "meter not started (coaster_meter_init)");
    out->envelope = m->env_;
    memcpy(out->worst, m->worst_, sizeof out->worst);
    out->exceeded = m->exceeded_;
    out->stats = m->stats_;
    coaster_priv_rate(&m->stats_, &out->ratings);
    return COASTER_OK;
}
