/* where.c - see where.h. The track holds each segment's line but not its file: the files are
 * counted again (each parsed alone), as trackload read them, in order. */
#include <limits.h>
#include <stdio.h>
#include "trackload.h"
#include "where.h"

#define MAX_TRACK_FILE (1 << 20)

/* The file holding `segment`: the one whose segments, counted from the first file, reach it. */
static const char *file_of(const cli_track_opts *o, int segment)
{
    static coaster_track scratch;
    static char text[MAX_TRACK_FILE + 1];
    static char defaults[3][PATH_MAX + 128];
    char err[600], name[32];
    const char *f = "?";
    int i, before = 0, n = o->ntracks ? o->ntracks : 3;
    for (i = 0; i < n; i++) {
        size_t len;
        f = o->ntracks ? o->tracks[i] : NULL;
        if (!f) {
            snprintf(name, sizeof name, "track-%d.txt", i + 1);
            snprintf(defaults[i], sizeof defaults[i], "%s", trackload_data_path(name));
            f = defaults[i];
        }
        trackmem_init_or_die(&scratch, 32);
        if (trackload_read(f, text, sizeof text, &len, err, sizeof err) != 0 ||
            trackload_parse(&scratch, f, text, len, NULL) != COASTER_OK)
            return f; /* it was read a moment ago: a file changed meanwhile is named, not counted */
        before += scratch.count;
        if (segment < before) return f;
    }
    return f;
}

const char *where_segment(const cli_track_opts *o, const coaster_track *t, int segment)
{
    static char buf[PATH_MAX + 64];
    if (o->random)
        snprintf(buf, sizeof buf, "--random %llu, segment %d", (unsigned long long)o->seed, segment);
    else
        snprintf(buf, sizeof buf, "%s:%d", cli_shown(file_of(o, segment)),
                 segment >= 0 && segment < t->count && t->src_line[segment] > 0 ? t->src_line[segment] : 1);
    return buf;
}
