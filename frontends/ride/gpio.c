/* gpio.c - what every GPIO backend shares. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include "gpio.h"

void gpio_open_error(const char *chip, int err_no, char *err, size_t errlen)
{
    char path[300];
    struct stat st;
    snprintf(path, sizeof path, strchr(chip, '/') ? "%s" : "/dev/%s", chip);
    /* say what the name is when it is not a chip at all, rather than libgpiod's last errno */
    if (stat(path, &st) == 0 && !S_ISCHR(st.st_mode))
        snprintf(err, errlen, "%s: not a GPIO chip (%s)", chip, S_ISDIR(st.st_mode) ? "a directory" : S_ISREG(st.st_mode) ? "a regular file" : "not a character device");
    else
        snprintf(err, errlen, "%s: cannot open GPIO chip: %s", chip, strerror(err_no ? err_no : ENODEV));
}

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
