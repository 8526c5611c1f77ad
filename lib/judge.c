/* judge.c - the limits by duration (after ASTM F2291): the rider's loads low-passed at 5 Hz,
 * sampled at COASTER_JUDGE_RATE and, at every sample, each duration held so far judged against
 * the table's limit for it (docs/ride.md, "Limits"). + - * / and trig.c only: the same events on
 * every IEEE-754 target. */
#include "internal.h"

#define HISTORY (COASTER_JUDGE_RATE * COASTER_JUDGE_SECONDS)
#define CUTOFF_HZ 5.0f
#define BLOCK_S 4e-3f /* the filter steps at most every this many seconds (250 Hz) */

const char *coaster_axis_name(coaster_axis axis)
{
    switch (axis) {
    case COASTER_AXIS_UP: return "up";
    case COASTER_AXIS_AIR: return "air";
    case COASTER_AXIS_SIDE: return "side";
    case COASTER_AXIS_BACK: return "back";
    case COASTER_AXIS_FRONT: return "front";
    default: return "unknown";
    }
}

/* The table as a step function of the duration: a value holds over the durations the table gives
 * it, and between two tabulated durations the later (lower) limit already applies. */
float coaster_limit_astm(coaster_axis axis, float seconds)
{
    float d = seconds;
    if (!(d >= 0.2f)) return 0.0f; /* shorter (or NaN): not judged */
    switch (axis) {
    case COASTER_AXIS_UP: return d <= 1.0f ? 6.0f : d <= 1.5f ? 5.0f : d <= 4.0f ? 4.0f : d <= 11.8f ? 3.0f : 2.0f;
    case COASTER_AXIS_AIR: return d <= 0.2f ? 2.0f : d < 7.0f ? 1.5f : 1.1f;
    case COASTER_AXIS_SIDE: return d <= 1.0f ? 3.0f : 2.0f;
    case COASTER_AXIS_BACK: return d <= 1.0f ? 6.0f : d <= 4.0f ? 4.0f : d <= 11.8f ? 3.0f : 2.5f;
    case COASTER_AXIS_FRONT: return d <= 0.2f ? 2.0f : 1.5f;
    default: return 0.0f;
    }
}

void coaster_priv_judge_init(coaster_meter *judge)
{
    int a;
    for (a = 0; a < COASTER_AXES; a++) {
        coaster_event *w = &judge->worst_[a];
        w->limit = w->margin = coaster_limit_astm((coaster_axis)a, 0.2f); /* the axis's largest */
        w->segment = -1;
    }
}

/* The 4-pole Butterworth low-pass at 5 Hz, stepped every `block_` ticks (ticks faster than 250 Hz
 * are averaged over ~4 ms first: in float a steady load comes out off by ~1e-7 (fs / fc)^2, so at
 * a much higher rate the 5 Hz poles are lost to rounding; a 4 ms average costs 0.006 dB at 5 Hz):
 * two biquads (pole pairs at Q = 1 / (2 cos(pi/8)) and 1 / (2 cos(3 pi/8))) by the bilinear
 * transform, pre-warped so the cut-off lands on 5 Hz: K = tan(pi fc step). b0 is taken from the
 * stored a1, a2, so that the gain at 0 Hz is exactly one. A tick of 0.1 s or longer has no 5 Hz
 * below its Nyquist frequency: the loads pass unfiltered. The history restarts when the sampling
 * period changes with the tick. */
static void derive(coaster_meter *j, float fdt)
{
    const float inv_q[2] = {1.847759065f, 0.765366865f}; /* 2 cos(pi/8), 2 cos(3 pi/8) */
    float rate = fdt >= 1.0f / COASTER_JUDGE_RATE ? 1.0f / fdt : (float)COASTER_JUDGE_RATE, q = BLOCK_S / fdt, sn, cs;
    int i, n = q <= 1.0f ? 1 : q < 1e7f ? (int)(q + 0.999f) : 10000000; /* ticks a step, ~ceil(q) */
    if (j->jany_ && rate != j->rate_) j->filled_ = j->head_ = 0;
    j->dt_ = fdt;
    j->rate_ = rate;
    j->block_ = n;
    j->count_ = 0;
    j->acc_[0] = j->acc_[1] = j->acc_[2] = 0.0f;
    coaster_priv_sincos(3.14159265f * CUTOFF_HZ * (fdt * (float)n), &sn, &cs);
    for (i = 0; i < 2; i++) {
        float *c = j->bq_[i], k, k2, norm;
        if (!(fdt < 0.1f) || !(cs > 0.0f)) { c[0] = 1.0f; c[1] = c[2] = c[3] = c[4] = 0.0f; continue; }
        k = sn / cs;
        k2 = k * k;
        norm = 1.0f / (1.0f + k * inv_q[i] + k2);
        c[3] = 2.0f * (k2 - 1.0f) * norm;
        c[4] = (1.0f - k * inv_q[i] + k2) * norm;
        c[0] = (1.0f + c[3] + c[4]) * 0.25f;
        c[1] = 2.0f * c[0];
        c[2] = c[0];
    }
}

/* One biquad, transposed direct form II. */
static float biquad(const float c[5], float z[2], float x)
{
    float y = c[0] * x + z[0];
    z[0] = c[1] * x - c[3] * y + z[1];
    z[1] = c[2] * x - c[4] * y;
    return y;
}

/* The filter starts settled at the first tick's loads (a ride does not begin with a step from 0 g). */
static void settle(coaster_meter *j, const float in[3])
{
    int l, i;
    for (l = 0; l < 3; l++) {
        for (i = 0; i < 2; i++) {
            const float *c = j->bq_[i];
            j->z_[l][i][0] = (1.0f - c[0]) * in[l];
            j->z_[l][i][1] = (c[2] - c[4]) * in[l];
        }
        j->out_[l] = in[l];
    }
}

/* One tick's loads into the block; a whole block steps the filter. */
static void filter(coaster_meter *j, const float in[3])
{
    int l;
    for (l = 0; l < 3; l++) j->acc_[l] += in[l];
    if (++j->count_ < j->block_) return;
    for (l = 0; l < 3; l++) {
        float x = j->block_ > 1 ? j->acc_[l] / (float)j->block_ : j->acc_[l];
        j->out_[l] = biquad(j->bq_[1], j->z_[l][1], biquad(j->bq_[0], j->z_[l][0], x));
        j->acc_[l] = 0.0f;
    }
    j->count_ = 0;
}

/* Is a sample due after this tick? The time since the last one is carried, so any tick rate
 * samples at COASTER_JUDGE_RATE on average; a tick as long as a sample period or longer is one. */
static int due(coaster_meter *j, double dt, float fdt)
{
    const double period = 1.0 / COASTER_JUDGE_RATE;
    if (fdt >= 1.0f / COASTER_JUDGE_RATE) { j->carry_ = 0.0; return 1; }
    j->carry_ += dt;
    if (j->carry_ < period * (1.0 - 1e-6)) return 0; /* within 20 ns of due counts as due */
    j->carry_ -= period;
    return 1;
}

/* A new worst moment for an axis. */
static void record(coaster_meter *j, int axis, float load, float d, float limit, const coaster_ride_state *s)
{
    coaster_event *w = &j->worst_[axis];
    w->load = load;
    w->seconds = d;
    w->limit = limit;
    w->margin = limit - load;
    w->distance = s->distance;
    w->segment = s->segment;
    w->time = s->time_s;
    if (w->margin < 0.0f) j->exceeded_ = 1;
}

/* Walk back from the newest sample keeping held = the least load over the last k samples, which
 * span d = (k - 1) / rate seconds: the sampled least load over the last d seconds. Judge each
 * d >= 0.2 s. Stop when held reaches 0 (nothing is held longer), or when even the axis's lowest
 * limit (the table's last) leaves a margin no smaller than the worst so far: every longer duration
 * has a limit >= that one and held <= this one, so no longer one can be worse (the walk then
 * costs a few samples, not 13 s of them, once the ride has had its worst). */
static void scan(coaster_meter *j, int axis, const coaster_ride_state *s)
{
    const float *h = j->hist_[axis <= COASTER_AXIS_AIR ? 0 : axis == COASTER_AXIS_SIDE ? 1 : 2];
    const float sign = axis == COASTER_AXIS_AIR || axis == COASTER_AXIS_FRONT ? -1.0f : 1.0f;
    const float last = coaster_limit_astm((coaster_axis)axis, 1e30f);
    float held = 0.0f;
    int k, i = j->head_;
    for (k = 1; k <= j->filled_; k++) {
        float x, d, limit;
        i = (i == 0 ? HISTORY : i) - 1;
        x = sign * h[i];
        if (k == 1 || x < held) held = x;
        if (!(held > 0.0f)) return;
        d = (float)(k - 1) / j->rate_;
        limit = coaster_limit_astm((coaster_axis)axis, d);
        if (limit > 0.0f && limit - held < j->worst_[axis].margin) record(j, axis, held, d, limit, s);
        if (!(last - held < j->worst_[axis].margin)) return;
    }
}

static void sample(coaster_meter *j, const coaster_ride_state *s)
{
    int a;
    j->hist_[0][j->head_] = j->out_[0];
    j->hist_[1][j->head_] = j->out_[1] < 0.0f ? -j->out_[1] : j->out_[1];
    j->hist_[2][j->head_] = j->out_[2];
    j->head_ = j->head_ + 1 == HISTORY ? 0 : j->head_ + 1;
    if (j->filled_ < HISTORY) j->filled_++;
    for (a = 0; a < COASTER_AXES; a++) scan(j, a, s);
}

/* A load the filter can take: finite and within 1e6 g (NaN fails too). Any other cannot be
 * judged, and would poison the filter's state for the rest of the ride. */
static int judgeable(float g) { return g >= -1e6f && g <= 1e6f; }

void coaster_priv_judge_add(coaster_meter *judge, const coaster_ride_state *s, double dt)
{
    float in[3], fdt;
    if (!(dt > 0.0) || !(dt < 1e30)) return;
    in[0] = s->g_vert;
    in[1] = s->g_lat;
    in[2] = s->g_long;
    fdt = (float)dt;
    if (!(fdt > 0.0f)) return;
    if (!judgeable(in[0]) || !judgeable(in[1]) || !judgeable(in[2])) { judge->exceeded_ = 1; return; }
    if (!judge->jany_ || fdt != judge->dt_) derive(judge, fdt);
    if (!judge->jany_) settle(judge, in);
    judge->jany_ = 1;
    filter(judge, in);
    if (due(judge, dt, fdt)) sample(judge, s);
}

void coaster_priv_judge_filtered(const coaster_meter *m, float out[3])
{
    out[0] = m->out_[0], out[1] = m->out_[1], out[2] = m->out_[2];
}

int coaster_priv_judge_block(const coaster_meter *m) { return m->block_; }
