/* led.c - see led.h. */
#include <math.h>
#include "led.h"

void led_init(led *l, led_mode mode, int n, double max_speed, double pwm_hz, double blink_hz)
{
    l->mode = mode;
    l->n = n;
    l->max_speed = max_speed;
    l->pwm_hz = pwm_hz;
    l->blink_hz = blink_hz;
    l->level = 0.0;
    l->blink_on = 0;
    l->blink_last = 0.0;
}

void led_set_speed(led *l, double speed, double now)
{
    double v = speed / l->max_speed;
    (void)now;
    l->level = v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

static double blink_half(const led *l) { return 0.5 / (l->blink_hz * l->level); }

void led_values(led *l, double now, int *values)
{
    int i, on = 0;
    const double eps = 1e-9;
    switch (l->mode) {
    case LED_PWM: {
        double period = 1.0 / l->pwm_hz, k = floor(now / period + eps), phase = now - k * period;
        on = l->level >= 1.0 || (l->level > 0.0 && phase < l->level * period - eps);
        for (i = 0; i < l->n; i++) values[i] = on;
        return;
    }
    case LED_BLINK:
        if (l->level <= 0.0) {
            l->blink_on = 0;
            l->blink_last = now;
        } else {
            while (now + eps >= l->blink_last + blink_half(l)) { /* due toggles (at most a few) */
                l->blink_last += blink_half(l);
                l->blink_on = !l->blink_on;
                if (l->blink_last < now - 1.0) l->blink_last = now; /* after a long stop, resync */
            }
        }
        for (i = 0; i < l->n; i++) values[i] = l->blink_on;
        return;
    case LED_BAR: {
        /* one more line per step of max_speed / n */
        int lit = (int)floor(l->level * l->n + eps);
        for (i = 0; i < l->n; i++) values[i] = i < lit;
        return;
    }
    }
}

double led_next_change(const led *l, double now)
{
    const double eps = 1e-9;
    switch (l->mode) {
    case LED_PWM: {
        double period = 1.0 / l->pwm_hz, k = floor(now / period + eps), off = k * period + l->level * period;
        if (l->level <= 0.0 || l->level >= 1.0) return INFINITY; /* steady until the speed changes */
        if (l->level > 0.0 && l->level < 1.0 && off > now + eps) return off;
        return (k + 1.0) * period;
    }
    case LED_BLINK:
        return l->level > 0.0 ? l->blink_last + blink_half(l) : INFINITY;
    case LED_BAR: return INFINITY;
    }
    return INFINITY;
}
