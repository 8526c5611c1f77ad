/* teapot.h - Newell's teapot: bicubic patches from a .bpt file. */
#ifndef COASTER_TEAPOT_H
#define COASTER_TEAPOT_H
#include <stddef.h>
#include "coaster.h"

#define TEAPOT_MAX_PATCHES 64
typedef struct teapot {
    int count;
    coaster_vec3 cp[TEAPOT_MAX_PATCHES][16]; /* row-major, as in the file (z up) */
} teapot;

/* Parse a .bpt file ("N", then per patch "3 3" and 16 lines "x y z").
 * Returns 0, or -1 with "file:line: what" in err. */
int teapot_load(teapot *t, const char *path, char *err, size_t errlen);
#endif
