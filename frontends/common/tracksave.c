/* tracksave.c - see tracksave.h. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "outfile.h"
#include "trackload.h"
#include "tracksave.h"

static const char bom[] = "\xEF\xBB\xBF";

/* ---- a growing text ------------------------------------------------------------------ */

typedef struct sbuf { char *p; size_t n, cap; int failed; } sbuf;

static void put(sbuf *b, const char *s, size_t n)
{
    if (b->failed) return;
    if (b->n + n + 1 > b->cap) {
        size_t c = b->cap ? b->cap : 4096;
        char *q;
        while (c < b->n + n + 1) c *= 2;
        if (!(q = realloc(b->p, c))) { b->failed = 1; return; }
        b->p = q;
        b->cap = c;
    }
    memcpy(b->p + b->n, s, n);
    b->n += n;
    b->p[b->n] = '\0';
}

/* ---- what each line of a file is ----------------------------------------------------- */

static int is_sep(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\v' || c == '\f'; }

/* The track format's keywords (any case): a lift, bank or section line. */
static int keyword(const char *s, size_t n)
{
    static const char *const words[] = {"lift", "bank", "brake", "station", "launch"};
    size_t i, k;
    for (i = 0; i < sizeof words / sizeof words[0]; i++) {
        for (k = 0; k < n && words[i][k]; k++)
            if ((s[k] >= 'A' && s[k] <= 'Z' ? s[k] - 'A' + 'a' : s[k]) != words[i][k]) break;
        if (k == n && !words[i][k]) return 1;
    }
    return 0;
}

/* 'c' (nothing but blanks and a comment), 'd' (a keyword first) or 'p' (a point), as parse.c reads it. */
static char classify(const char *s, size_t len)
{
    size_t i = 0, b;
    while (i < len && is_sep(s[i])) i++;
    if (i >= len || s[i] == '#') return 'c';
    b = i;
    while (i < len && !is_sep(s[i]) && s[i] != '#') i++;
    return keyword(s + b, i - b) ? 'd' : 'p';
}

/* The file's lines, each given its kind and segment (the points' count tells them). */
static int scan(tracksave_file *f)
{
    size_t at = 0;
    int n = 0, points = 0, i;
    for (at = 0; at < f->len; n++) {
        const char *nl = memchr(f->text + at, '\n', f->len - at);
        at = nl ? (size_t)(nl - f->text) + 1 : f->len;
    }
    if (!(f->line = calloc((size_t)n + 1, sizeof *f->line))) return -1;
    for (at = 0, i = 0; i < n; i++) {
        tracksave_line *l = &f->line[i];
        const char *nl = memchr(f->text + at, '\n', f->len - at);
        size_t end = nl ? (size_t)(nl - f->text) : f->len, skip = i == 0 && f->len >= 3 && !memcmp(f->text, bom, 3) ? 3 : 0;
        l->at = at + skip;
        l->eol = nl ? 1 : 0;
        if (nl && end > at && f->text[end - 1] == '\r') { end--; l->eol = 2; } /* CRLF counts like LF */
        l->len = end - l->at;
        l->kind = classify(f->text + l->at, l->len);
        if (l->kind == 'p') l->point = (signed char)(points++ % 4);
        at = end + l->eol;
    }
    f->lines = n;
    for (i = 0, points = 0; i < n; i++) { /* a comment or keyword line goes with the next point */
        tracksave_line *l = &f->line[i];
        l->seg = points / 4 < f->nseg ? f->first_seg + points / 4 : -1;
        points += l->kind == 'p';
    }
    for (i = 0; i < n && f->line[i].kind == 'c'; i++) f->line[i].seg = -2; /* the file's own: kept */
    return points == 4 * f->nseg ? 0 : -1;
}

/* ---- the loaded track ---------------------------------------------------------------- */

/* Segment s's own fields (field by field: the padding stays zero, so equal ones compare equal). */
static void take(const coaster_track *tr, int s, tracksave_seg *out)
{
    int k;
    memset(out, 0, sizeof *out);
    memcpy(out->cp, tr->cp[s], sizeof out->cp);
    out->lift = tr->lift[s];
    out->lift_speed = tr->lift_speed[s];
    out->bank_fixed = tr->bank_fixed[s];
    out->bank_deg = tr->bank_deg[s];
    for (k = 0; k < COASTER_SECTIONS; k++) {
        out->section[k].kind = tr->section[s][k].kind;
        out->section[k].speed = tr->section[s][k].speed;
        out->section[k].from = tr->section[s][k].from;
        out->section[k].to = tr->section[s][k].to;
    }
}

/* 1 if the two tracks' segments are the same, bit for bit. */
static int same_track(const coaster_track *a, const coaster_track *b)
{
    tracksave_seg x, y;
    int s;
    if (a->count != b->count) return 0;
    for (s = 0; s < a->count; s++) {
        take(a, s, &x);
        take(b, s, &y);
        if (memcmp(&x, &y, sizeof x) != 0) return 0;
    }
    return 1;
}

void tracksave_free(tracksave *ts)
{
    int i;
    for (i = 0; i < ts->nfiles; i++) {
        free(ts->file[i].text);
        free(ts->file[i].now);
        free(ts->file[i].line);
    }
    free(ts->seg);
    memset(ts, 0, sizeof *ts);
}

/* Read file i into ts and parse it onto scratch. 0, or -1 with "path: what" in err. */
static int read_one(tracksave *ts, int i, const char *path, coaster_track *scratch, char *err, size_t errlen)
{
    tracksave_file *f = &ts->file[i];
    coaster_status st;
    char *fit;
    f->path = path;
    if (!(f->text = malloc(TRACKLOAD_MAX_FILE + 1))) {
        snprintf(err, errlen, "%s: out of memory", cli_shown(path));
        return -1;
    }
    if (trackload_read(path, f->text, TRACKLOAD_MAX_FILE + 1, &f->len, err, errlen) != 0) return -1;
    if ((fit = realloc(f->text, f->len + 1)) != NULL) f->text = fit; /* the megabyte back */
    f->first_seg = scratch->count;
    if (trackload_parse(scratch, path, f->text, f->len, &st) != COASTER_OK) {
        snprintf(err, errlen, "%s:%d: %s (changed since it was read)", cli_shown(path), st.line, st.message);
        return -1;
    }
    f->nseg = scratch->count - f->first_seg;
    if (scan(f) != 0) {
        snprintf(err, errlen, "%s: its lines could not be told apart", cli_shown(path));
        return -1;
    }
    return 0;
}

int tracksave_load(tracksave *ts, const cli_track_opts *o, const coaster_track *loaded, coaster_track *scratch,
                   char *err, size_t errlen)
{
    const char *files[CLI_MAX_TRACKS];
    int n, i;
    tracksave_free(ts);
    n = trackload_files(o, files);
    trackmem_init_or_die(scratch, 32);
    for (i = 0; i < n; i++) {
        ts->nfiles = i + 1;
        if (read_one(ts, i, files[i], scratch, err, errlen) != 0) return -1;
    }
    for (i = 0; i < n; i++) { /* what each file holds now: what was read */
        tracksave_file *f = &ts->file[i];
        if (!(f->now = malloc(f->len + 1))) { snprintf(err, errlen, "%s: out of memory", cli_shown(f->path)); return -1; }
        memcpy(f->now, f->text, f->len + 1);
        f->now_len = f->len;
    }
    if (n > 0) coaster_track_close(scratch, NULL);
    if (n > 0 && !same_track(scratch, loaded)) {
        snprintf(err, errlen, "%s: the track files changed since they were read", cli_shown(files[0]));
        return -1;
    }
    if (!(ts->seg = malloc(sizeof *ts->seg * (size_t)(loaded->count ? loaded->count : 1)))) {
        snprintf(err, errlen, "%s: out of memory", n > 0 ? cli_shown(files[0]) : "track");
        return -1;
    }
    ts->count = loaded->count;
    for (i = 0; i < loaded->count; i++) take(loaded, i, &ts->seg[i]);
    ts->ok = n > 0;
    return 0;
}

/* ---- the new text -------------------------------------------------------------------- */

/* Segment s of tr as coaster_track_format writes it: its lift/bank/section lines, its points. */
typedef struct seg_text { char buf[1024]; const char *dirs, *pt[4]; size_t ndirs, npt[4]; } seg_text;

static int format_seg(coaster_track *scratch, const coaster_track *tr, int s, seg_text *out)
{
    size_t n, at = 0;
    int k = 0;
    const char *lines[6 + COASTER_SECTIONS]; /* lift, bank, the sections, four points */
    size_t lens[6 + COASTER_SECTIONS];
    scratch->count = 1;
    memcpy(scratch->cp[0], tr->cp[s], sizeof tr->cp[0]);
    scratch->lift[0] = tr->lift[s];
    scratch->lift_speed[0] = tr->lift_speed[s];
    scratch->bank_fixed[0] = tr->bank_fixed[s];
    scratch->bank_deg[0] = tr->bank_deg[s];
    memcpy(scratch->section[0], tr->section[s], sizeof tr->section[0]);
    if (coaster_track_format(scratch, out->buf, sizeof out->buf, &n, NULL) != COASTER_OK) return -1;
    while (at < n) { /* the lines that are not comments: lift, bank, sections, then the four points */
        const char *nl = memchr(out->buf + at, '\n', n - at);
        size_t end = nl ? (size_t)(nl - out->buf) : n;
        if (out->buf[at] != '#' && k < 6 + COASTER_SECTIONS) { lines[k] = out->buf + at; lens[k++] = end - at; }
        at = end + 1;
    }
    if (k < 4) return -1;
    out->dirs = lines[0];
    out->ndirs = k > 4 ? (size_t)(lines[k - 5] + lens[k - 5] - lines[0]) + 1 : 0; /* with their newlines */
    for (n = 0; n < 4; n++) { out->pt[n] = lines[k - 4 + (int)n]; out->npt[n] = lens[k - 4 + (int)n]; }
    return 0;
}

/* Formatted lines (one per '\n'-ended line of s) with the file's line end. */
static void put_lines(sbuf *b, const char *s, size_t n, const char *eol, size_t neol)
{
    while (n > 0) {
        const char *nl = memchr(s, '\n', n);
        size_t len = nl ? (size_t)(nl - s) : n;
        put(b, s, len);
        put(b, eol, neol);
        n -= nl ? len + 1 : len;
        s += nl ? len + 1 : len;
    }
}

static void put_line(sbuf *b, const tracksave_file *f, const tracksave_line *l)
{
    put(b, f->text + l->at, l->len + l->eol);
}

static const char *eol_of(const tracksave_line *l) { return l->eol == 2 ? "\r\n" : "\n"; }

/* A point line with a new point: the line's comment (and the blanks before it) kept. */
static void put_point(sbuf *b, const tracksave_file *f, const tracksave_line *l, const char *pt, size_t n)
{
    const char *s = f->text + l->at, *hash = memchr(s, '#', l->len);
    put(b, pt, n);
    if (hash) {
        while (hash > s && (hash[-1] == ' ' || hash[-1] == '\t')) hash--;
        put(b, hash, (size_t)(s + l->len - hash));
    }
    put(b, eol_of(l), l->eol == 2 ? 2 : 1);
}

/* Loaded segment o's lines for tr's segment s: each kept unless what it says changed. */
static int put_kept(sbuf *b, const tracksave *ts, const tracksave_file *f, int o, const coaster_track *tr, int s,
                    coaster_track *scratch)
{
    tracksave_seg now;
    seg_text ft;
    int i, formatted = 0, dirs_same;
    take(tr, s, &now);
    dirs_same = now.lift == ts->seg[o].lift && !memcmp(&now.lift_speed, &ts->seg[o].lift_speed, sizeof now.lift_speed) &&
                now.bank_fixed == ts->seg[o].bank_fixed && !memcmp(&now.bank_deg, &ts->seg[o].bank_deg, sizeof now.bank_deg) &&
                !memcmp(now.section, ts->seg[o].section, sizeof now.section);
    for (i = 0; i < f->lines; i++) {
        const tracksave_line *l = &f->line[i];
        int changed;
        if (l->seg != o) continue;
        if (l->kind == 'c' || (l->kind == 'd' && dirs_same)) { put_line(b, f, l); continue; }
        if (l->kind == 'd') continue; /* replaced before the first point */
        changed = memcmp(&now.cp[(int)l->point], &ts->seg[o].cp[(int)l->point], sizeof now.cp[0]) != 0;
        if ((changed || (l->point == 0 && !dirs_same)) && !formatted) {
            if (format_seg(scratch, tr, s, &ft) != 0) return -1;
            formatted = 1;
        }
        if (l->point == 0 && !dirs_same) put_lines(b, ft.dirs, ft.ndirs, eol_of(l), l->eol == 2 ? 2 : 1);
        if (changed) put_point(b, f, l, ft.pt[(int)l->point], ft.npt[(int)l->point]);
        else put_line(b, f, l);
    }
    return 0;
}

/* A new segment, whole, with the file's line end. */
static int put_new(sbuf *b, const tracksave_file *f, const coaster_track *tr, int s, coaster_track *scratch)
{
    seg_text ft;
    const char *eol = f->lines > 0 && f->line[0].eol == 2 ? "\r\n" : "\n";
    int k;
    if (format_seg(scratch, tr, s, &ft) != 0) return -1;
    put_lines(b, ft.dirs, ft.ndirs, eol, strlen(eol));
    for (k = 0; k < 4; k++) {
        put(b, ft.pt[k], ft.npt[k]);
        put(b, eol, strlen(eol));
    }
    return 0;
}

/* The file holding loaded segment o. */
static int file_of_loaded(const tracksave *ts, int o)
{
    int f;
    for (f = 0; f < ts->nfiles; f++)
        if (o >= ts->file[f].first_seg && o < ts->file[f].first_seg + ts->file[f].nseg) return f;
    return 0;
}

/* Each segment's file: its origin's; a new one goes with the segment before it (those before the
 * first loaded one: with it). Returns how many came from the files, -1 if origin is unusable
 * (not increasing, out of range). */
static int assign(const tracksave *ts, const coaster_track *tr, const signed char *origin, int *file_of)
{
    int s, last = -1, kept = 0, f = -1;
    for (s = 0; s < tr->count; s++) {
        int o = origin ? origin[s] : -1;
        file_of[s] = -1;
        if (o < 0) continue;
        if (o <= last || o >= ts->count) return -1;
        last = o;
        kept++;
        file_of[s] = file_of_loaded(ts, o);
    }
    for (s = 0; s < tr->count; s++) /* the new ones before the first kept one */
        if (file_of[s] >= 0) { f = file_of[s]; break; }
    for (s = 0; s < tr->count; s++) {
        if (file_of[s] < 0) file_of[s] = f < 0 ? 0 : f;
        f = file_of[s];
    }
    return kept;
}

/* File f's new text for tr, appended to b (from_start: b starts the file, its BOM kept). */
static int file_text(const tracksave *ts, int f, const coaster_track *tr, const signed char *origin,
                     const int *file_of, coaster_track *scratch, sbuf *b, int from_start)
{
    const tracksave_file *fl = &ts->file[f];
    int s, i, r = 0;
    if (from_start && fl->len >= 3 && !memcmp(fl->text, bom, 3)) put(b, bom, 3);
    for (i = 0; i < fl->lines; i++)
        if (fl->line[i].seg == -2) put_line(b, fl, &fl->line[i]);
    for (s = 0; s < tr->count && r == 0; s++) {
        if (file_of[s] != f) continue;
        r = origin && origin[s] >= 0 ? put_kept(b, ts, fl, origin[s], tr, s, scratch) : put_new(b, fl, tr, s, scratch);
    }
    for (i = 0; i < fl->lines; i++)
        if (fl->line[i].seg == -1) put_line(b, fl, &fl->line[i]);
    return r != 0 || b->failed ? -1 : 0;
}

/* 1 if the texts, parsed one after another and closed, are tr. */
static int parses_to(const sbuf *parts, int n, const coaster_track *tr, coaster_track *scratch)
{
    int i;
    trackmem_init_or_die(scratch, 32);
    for (i = 0; i < n; i++)
        if (parts[i].n > TRACKLOAD_MAX_FILE ||
            trackload_parse(scratch, "saved", parts[i].p ? parts[i].p : "", parts[i].n, NULL) != COASTER_OK)
            return 0;
    coaster_track_close(scratch, NULL);
    return same_track(scratch, tr);
}

/* ---- writing ------------------------------------------------------------------------- */

static int write_text(const char *path, const sbuf *b, char *err, size_t errlen)
{
    static outfile o;
    if (outfile_open(&o, path, err, errlen) != 0) return -1;
    outfile_write(&o, b->p ? b->p : "", b->n); /* a failed write is kept in o.err: the commit reports it */
    return outfile_commit(&o, err, errlen);
}

/* The files' texts one after another (a line end between where one lacks it). */
static int one_text(const tracksave *ts, const coaster_track *tr, const signed char *origin, coaster_track *scratch,
                    sbuf *b)
{
    int *file_of = malloc(sizeof(int) * (size_t)(tr->count + 1)), f, r = -1;
    if (file_of && ts->ok && origin && assign(ts, tr, origin, file_of) > 0) {
        for (f = 0; f < ts->nfiles; f++) {
            if (b->n > 0 && b->p[b->n - 1] != '\n') put(b, "\n", 1);
            if (file_text(ts, f, tr, origin, file_of, scratch, b, b->n == 0) != 0) break;
        }
        r = f == ts->nfiles && parses_to(b, 1, tr, scratch) ? 0 : -1;
    }
    free(file_of);
    return r;
}

int tracksave_write_one(const tracksave *ts, const coaster_track *tr, const signed char *origin, coaster_track *scratch,
                        const char *path, int *kept, char *err, size_t errlen)
{
    sbuf b = {NULL, 0, 0, 0};
    int ok = one_text(ts, tr, origin, scratch, &b) == 0, r;
    if (kept) *kept = ok;
    r = ok ? write_text(path, &b, err, errlen) : trackload_save(tr, path, err, errlen);
    free(b.p);
    return r;
}

static int refuse(char *err, size_t errlen, const char *what, const char *path)
{
    if (path) snprintf(err, errlen, "%s: %s", cli_shown(path), what);
    else snprintf(err, errlen, "%s", what);
    return -1;
}

/* Every file's new text into parts: 0, or -1 with why in err. */
static int each_text(const tracksave *ts, const coaster_track *tr, const signed char *origin, coaster_track *scratch,
                     sbuf *parts, int *file_of, char *err, size_t errlen)
{
    int count[CLI_MAX_TRACKS] = {0}, f, s;
    if (!ts->nfiles) return refuse(err, errlen, "no track files to write back (a random track)", NULL);
    if (!ts->ok) return refuse(err, errlen, "the track files changed since they were read: not written back", ts->file[0].path);
    if (assign(ts, tr, origin, file_of) < 0) return refuse(err, errlen, "the track's segments are out of order", NULL);
    for (s = 0; s < tr->count; s++) count[file_of[s]]++;
    for (f = 0; f < ts->nfiles; f++)
        if (!count[f])
            return refuse(err, errlen, "would hold no segment (its segments were removed): nothing written back",
                          ts->file[f].path);
    for (f = 0; f < ts->nfiles; f++)
        if (file_text(ts, f, tr, origin, file_of, scratch, &parts[f], 1) != 0)
            return refuse(err, errlen, "out of memory", ts->file[f].path);
    if (!parses_to(parts, ts->nfiles, tr, scratch))
        return refuse(err, errlen, "the files' text could not be kept: nothing written back", NULL);
    return 0;
}

int tracksave_write_each(tracksave *ts, const coaster_track *tr, const signed char *origin, coaster_track *scratch,
                         char *wrote, size_t wrotelen, char *err, size_t errlen)
{
    static sbuf parts[CLI_MAX_TRACKS];
    int f, r, *file_of = malloc(sizeof(int) * (size_t)(tr->count + 1));
    size_t at = 0;
    memset(parts, 0, sizeof parts);
    wrote[0] = '\0';
    r = file_of ? each_text(ts, tr, origin, scratch, parts, file_of, err, errlen) : refuse(err, errlen, "out of memory", NULL);
    free(file_of);
    for (f = 0; f < ts->nfiles && r == 0; f++) {
        tracksave_file *fl = &ts->file[f];
        char *now;
        if (parts[f].n == fl->now_len && (!fl->now_len || !memcmp(parts[f].p, fl->now, fl->now_len))) continue; /* as it is */
        if ((r = write_text(fl->path, &parts[f], err, errlen)) != 0) {
            size_t n = strlen(err);
            if (at) snprintf(err + n, errlen - n, " (written already: %s)", wrote);
            break;
        }
        if ((now = realloc(fl->now, parts[f].n + 1)) != NULL) {
            memcpy(now, parts[f].p, parts[f].n + 1);
            fl->now = now;
            fl->now_len = parts[f].n;
        }
        at += (size_t)snprintf(wrote + at, at < wrotelen ? wrotelen - at : 0, "%s%s", at ? ", " : "", cli_shown(fl->path));
        if (at >= wrotelen) at = wrotelen - 1;
    }
    for (f = 0; f < ts->nfiles; f++) free(parts[f].p);
    return r;
}
