/* gpio.c - what every GPIO backend shares. */
#include <stdio.h>
#include <string.h>
#include "gpio.h"

void gpio_dev_setup(gpio_dev *d, const char *chip, const gpio_ops *ops, void *impl, const unsigned *offsets, int n,
                    int active_low)
{
    memset(d, 0, sizeof *d);
    snprintf(d->chip, sizeof d->chip, "%s", chip);
    d->ops = ops;
    d->impl = impl;
    d->n = n < GPIO_MAX_LINES ? n : GPIO_MAX_LINES;
    d->active_low = active_low ? 1 : 0;
    memcpy(d->offsets, offsets, sizeof(unsigned) * (size_t)d->n);
}
