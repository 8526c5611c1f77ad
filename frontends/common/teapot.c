/* teapot.c - see teapot.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "teapot.h"

static int next_line(FILE *f, char *buf, size_t n, int *line)
{
    while (fgets(buf, (int)n, f)) {
        char *p = buf;
        (*line)++;
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') p++;
        if (*p) return 1;
    }
    return 0;
}

int teapot_load(teapot *t, const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    char buf[256];
    int line = 0, n, i, k;
    memset(t, 0, sizeof *t);
    if (!f) { snprintf(err, errlen, "%s: %s", path, strerror(errno)); return -1; }
    if (!next_line(f, buf, sizeof buf, &line) || sscanf(buf, "%d", &n) != 1 || n < 1 || n > TEAPOT_MAX_PATCHES) {
        snprintf(err, errlen, "%s:%d: expected a patch count 1..%d", path, line, TEAPOT_MAX_PATCHES);
        fclose(f);
        return -1;
    }
    for (i = 0; i < n; i++) {
        int du, dv;
        if (!next_line(f, buf, sizeof buf, &line) || sscanf(buf, "%d %d", &du, &dv) != 2 || du != 3 || dv != 3) {
            snprintf(err, errlen, "%s:%d: expected '3 3' (a bicubic patch)", path, line);
            fclose(f);
            return -1;
        }
        for (k = 0; k < 16; k++) {
            float x, y, z;
            char extra;
            if (!next_line(f, buf, sizeof buf, &line) || sscanf(buf, "%f %f %f %c", &x, &y, &z, &extra) != 3 ||
                !isfinite(x) || !isfinite(y) || !isfinite(z)) {
                snprintf(err, errlen, "%s:%d: expected a control point x y z", path, line);
                fclose(f);
                return -1;
            }
            t->cp[i][k].x = x;
            t->cp[i][k].y = y;
            t->cp[i][k].z = z;
        }
    }
    fclose(f);
    t->count = n;
    return 0;
}
