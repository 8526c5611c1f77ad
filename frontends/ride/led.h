/* led.h - speed shown on GPIO lines: software PWM, blink rate, or a bar graph.
 * Pure timing logic: it says what each line should be at a time and when the
 * next change is due; the caller drives the lines (gpio.h). */
#ifndef COASTER_LED_H
#define COASTER_LED_H
#include "gpio.h"

typedef enum led_mode { LED_PWM, LED_BLINK, LED_BAR } led_mode;

typedef struct led {
    led_mode mode;
    int n;                 /* lines */
    double max_speed;      /* speed for full duty / fastest blink / all bars */
    double pwm_hz;         /* PWM frequency */
    double blink_hz;       /* blink rate at max_speed */
    double level;          /* speed / max_speed, clamped to [0,1] */
    int blink_on;
    double blink_last;     /* time of the last blink toggle */
} led;

void led_init(led *l, led_mode mode, int n, double max_speed, double pwm_hz, double blink_hz);
/* A new speed at time now (once per simulation tick). */
void led_set_speed(led *l, double speed, double now);
/* The logical values the lines should have at time now. */
void led_values(led *l, double now, int *values);
/* The next time after now at which a value can change (INFINITY: none until the next speed). */
double led_next_change(const led *l, double now);
#endif
