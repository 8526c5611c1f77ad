/* hud.c - the heads-up display: mode, bank, camera, speed, loads, the loads chart, the
 * force envelope, messages and help, in stb_easy_font's vector glyphs. */
#include <stdio.h>
#include <string.h>
#include <stb/stb_easy_font.h>
#include "hud.h"
#include "scene.h"

/* stb_easy_font needs ~270 bytes of quads per character: draw line by line. */
static void text(float x, float y, float sc, const char *str, float r, float g, float b)
{
    static char buf[200000];
    char line[512];
    int row = 0;
    glColor3f(r, g, b);
    glEnableClientState(GL_VERTEX_ARRAY);
    while (*str) {
        size_t n = strcspn(str, "\n"), i;
        int quads;
        if (n >= sizeof line) n = sizeof line - 1;
        memcpy(line, str, n);
        line[n] = '\0';
        /* the font has glyphs for 32..126 only: anything else (UTF-8, a tab) shows as '?' */
        for (i = 0; i < n; i++)
            if ((unsigned char)line[i] < 32 || (unsigned char)line[i] > 126) line[i] = '?';
        quads = stb_easy_font_print(0, 0, line, NULL, buf, sizeof buf);
        glPushMatrix();
        glTranslatef(x, y + (float)row * 11.0f * sc, 0);
        glScalef(sc, sc, 1);
        glVertexPointer(2, GL_FLOAT, 16, buf);
        glDrawArrays(GL_QUADS, 0, quads * 4);
        glPopMatrix();
        str += n;
        if (*str == '\n') str++;
        row++;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* The width text() gives a line (the font knows 32..126 only; others are drawn as '?'). */
static float text_width(const char *str)
{
    char line[512];
    size_t i;
    for (i = 0; str[i] && str[i] != '\n' && i + 1 < sizeof line; i++)
        line[i] = (unsigned char)str[i] < 32 || (unsigned char)str[i] > 126 ? '?' : str[i];
    line[i] = '\0';
    return (float)stb_easy_font_width(line);
}

static void panel(float x0, float y0, float x1, float y1)
{
    glColor4f(0.05f, 0.07f, 0.1f, 0.6f);
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

/* The text scale: in proportion to the window's height (2 at 1080 lines), never below the
 * font's own size, so 320x180 is readable and 3840x2160 not tiny. */
static float hud_scale(int w, int h)
{
    float sc = (float)(h < w ? h : w) / 540.0f;
    return sc < 1.0f ? 1.0f : sc;
}

static void setup_2d(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, h, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_FOG);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

/* ---- the loads chart ------------------------------------------------------------------
 * The last 12 s of vertical, lateral and longitudinal load (scene_history's samples, the newest
 * at the right) on one chart, over the active limits shaded in each axis's colour; thin lines
 * mark the segment joints, brighter ones the laps; a legend above the box, the scale at its
 * right, both off the curves. */
#define CHART_AXES 3 /* vertical, lateral, longitudinal */
#define CHART_BANDS 6
static const float chart_rgb[CHART_AXES][3] = {
    {0.35f, 0.78f, 1.0f}, /* vertical: sky blue */
    {1.0f, 0.35f, 0.8f},  /* lateral: pink */
    {0.55f, 0.9f, 0.35f}, /* longitudinal: green */
};
static const char *const chart_name[CHART_AXES] = {"vert", "lat", "long"};
typedef struct chart_band { int axis; float lo, hi, alpha; } chart_band;

/* The active limits as bands: comfort's box (vertical and lateral: it does not limit the
 * longitudinal load) or, per axis, ASTM's limit for 0.2 s (pale) and for 12 s and more (deeper),
 * from the library. Returns how many. */
static int chart_bands(const hud_info *hud, chart_band *b)
{
    static const coaster_axis pos[CHART_AXES] = {COASTER_AXIS_UP, COASTER_AXIS_SIDE, COASTER_AXIS_BACK},
                              neg[CHART_AXES] = {COASTER_AXIS_AIR, COASTER_AXIS_SIDE, COASTER_AXIS_FRONT};
    static const float held[2] = {0.2f, 12.0f}, alpha[2] = {0.12f, 0.18f};
    int n = 0, i, j;
    if (hud->limits == HUD_LIMITS_ASTM) {
        for (j = 0; j < 2; j++)
            for (i = 0; i < CHART_AXES; i++, n++) {
                b[n].axis = i;
                b[n].lo = -coaster_limit_astm(neg[i], held[j]);
                b[n].hi = coaster_limit_astm(pos[i], held[j]);
                b[n].alpha = alpha[j];
            }
    } else {
        const coaster_limits l = hud->envelope ? hud->envelope->limits : coaster_limits_default();
        b[0].axis = 0, b[0].lo = l.vert_min, b[0].hi = l.vert_max, b[0].alpha = 0.3f;
        b[1].axis = 1, b[1].lo = -l.lat_max, b[1].hi = l.lat_max, b[1].alpha = 0.3f;
        n = 2;
    }
    return n;
}

static float sample_load(const scene_sample *p, int axis)
{
    return axis == 0 ? p->g_vert : axis == 1 ? p->g_lat : p->g_long;
}

/* The i-th sample shown, oldest first. */
static const scene_sample *chart_sample(const struct scene *s, int i)
{
    return &s->hist[(s->hist_head - s->hist_count + i + 2 * SCENE_HISTORY) % SCENE_HISTORY];
}

/* The loads' range shown: 0 to 1 g, the bands and the loads (within +-50 g), a little beyond. */
static void chart_range(const struct scene *s, const chart_band *b, int nb, float *lo, float *hi)
{
    float pad;
    int i, a;
    *lo = 0.0f;
    *hi = 1.0f;
    for (i = 0; i < nb; i++) {
        if (b[i].lo < *lo) *lo = b[i].lo;
        if (b[i].hi > *hi) *hi = b[i].hi;
    }
    for (i = 0; i < s->hist_count; i++)
        for (a = 0; a < CHART_AXES; a++) {
            float g = sample_load(chart_sample(s, i), a);
            if (g < *lo && g > -50.0f) *lo = g;
            if (g > *hi && g < 50.0f) *hi = g;
        }
    pad = 0.06f * (*hi - *lo);
    *lo -= pad;
    *hi += pad;
}

static void fill(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

/* Where a chart's box is and the loads it spans. */
typedef struct chart_box { float x, y, w, h, lo, hi; } chart_box;
static float chart_y(const chart_box *c, float g)
{
    float y = c->y + c->h * (c->hi - g) / (c->hi - c->lo);
    return !(y >= c->y) ? c->y : y > c->y + c->h ? c->y + c->h : y; /* a load that is not a number: the top */
}
static float chart_x(const chart_box *c, int count, int i)
{
    return c->x + c->w * (float)(SCENE_HISTORY - count + i) / (SCENE_HISTORY - 1);
}

/* The box's ground: opaque (the bands' colours do not depend on the scene), the bands, 0 g, the
 * joints and laps. */
static void chart_ground(const struct scene *s, const chart_box *c, const chart_band *b, int nb)
{
    int i;
    glColor4f(0.06f, 0.07f, 0.1f, 1.0f);
    fill(c->x, c->y, c->x + c->w, c->y + c->h);
    for (i = 0; i < nb; i++) {
        const float *rgb = chart_rgb[b[i].axis];
        glColor4f(rgb[0], rgb[1], rgb[2], b[i].alpha);
        fill(c->x, chart_y(c, b[i].hi), c->x + c->w, chart_y(c, b[i].lo));
    }
    glBegin(GL_LINES);
    glColor4f(1, 1, 1, 0.2f);
    glVertex2f(c->x, chart_y(c, 0)); glVertex2f(c->x + c->w, chart_y(c, 0));
    for (i = 1; i < s->hist_count; i++) {
        const scene_sample *p = chart_sample(s, i - 1), *q = chart_sample(s, i);
        if (p->segment == q->segment && p->lap == q->lap) continue;
        glColor4f(1, 1, 1, p->lap != q->lap ? 0.6f : 0.25f);
        glVertex2f(chart_x(c, s->hist_count, i), c->y); glVertex2f(chart_x(c, s->hist_count, i), c->y + c->h);
    }
    glEnd();
}

/* The three curves, lateral last (on the default track it mostly lies on 0 g, under the others),
 * then the box's edge. */
static void chart_curves(const struct scene *s, const chart_box *c, float sc)
{
    static const int order[CHART_AXES] = {0, 2, 1};
    int i, k;
    glLineWidth(sc < 1.5f ? 1.0f : (float)(int)(sc + 0.5f));
    for (k = 0; k < CHART_AXES; k++) {
        const int a = order[k];
        glColor4f(chart_rgb[a][0], chart_rgb[a][1], chart_rgb[a][2], 1.0f);
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < s->hist_count; i++)
            glVertex2f(chart_x(c, s->hist_count, i), chart_y(c, sample_load(chart_sample(s, i), a)));
        glEnd();
    }
    glLineWidth(1.0f);
    glColor4f(1, 1, 1, 0.3f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(c->x, c->y); glVertex2f(c->x + c->w, c->y);
    glVertex2f(c->x + c->w, c->y + c->h); glVertex2f(c->x, c->y + c->h);
    glEnd();
}

/* The legend in the line above the box; the bands' extremes and 0 g at its right. */
static void chart_labels(const hud_info *hud, const chart_box *c, const chart_band *b, int nb, float sc)
{
    char line[16];
    float x = c->x, top = b[0].hi, bottom = b[0].lo, ty = 3.5f * sc; /* half the glyphs' height */
    int i;
    for (i = 0; i < CHART_AXES; i++) {
        text(x, c->y - 11.0f * sc, sc, chart_name[i], chart_rgb[i][0], chart_rgb[i][1], chart_rgb[i][2]);
        x += (text_width(chart_name[i]) + 6.0f) * sc;
    }
    text(x, c->y - 11.0f * sc, sc,
         hud->limits == HUD_LIMITS_ASTM ? "g, last 12 s; astm 0.2/12 s" : "g, last 12 s; comfort limits", 0.75f, 0.75f,
         0.8f);
    for (i = 1; i < nb; i++) {
        if (b[i].hi > top) top = b[i].hi;
        if (b[i].lo < bottom) bottom = b[i].lo;
    }
    snprintf(line, sizeof line, "%+.1f", top);
    text(c->x + c->w + 3 * sc, chart_y(c, top) - ty, sc, line, 0.75f, 0.75f, 0.8f);
    snprintf(line, sizeof line, "%+.1f", bottom);
    text(c->x + c->w + 3 * sc, chart_y(c, bottom) - ty, sc, line, 0.75f, 0.75f, 0.8f);
    if (chart_y(c, bottom) - chart_y(c, 0) > 9.0f * sc && chart_y(c, 0) - chart_y(c, top) > 9.0f * sc)
        text(c->x + c->w + 3 * sc, chart_y(c, 0) - ty, sc, " 0", 0.75f, 0.75f, 0.8f);
}

/* The chart in w x h from (x, y): the legend's line, then the box, the scale at its right. */
static void chart(const struct scene *s, const hud_info *hud, float x, float y, float w, float h, float sc)
{
    chart_band b[CHART_BANDS];
    const int nb = chart_bands(hud, b);
    chart_box c;
    c.x = x;
    c.y = y + 11.0f * sc + 2.0f * sc;
    c.w = w - 30.0f * sc;
    c.h = h - (c.y - y);
    chart_range(s, b, nb, &c.lo, &c.hi);
    chart_ground(s, &c, b, nb);
    chart_curves(s, &c, sc);
    chart_labels(hud, &c, b, nb, sc);
}

/* Lines under the readouts, each with its colour: the random track's seed, where the car rolled
 * back or rests, a classic ride's constant-velocity rule, the program's note. Returns how many. */
#define HUD_NOTES 5
typedef struct hud_note { char text[96]; float r, g, b; } hud_note;
static void note(hud_note *n, const char *str, float r, float g, float b)
{
    snprintf(n->text, sizeof n->text, "%s", str);
    n->r = r; n->g = g; n->b = b;
}
static int notes(const hud_info *hud, hud_note *out)
{
    char line[96];
    int n = 0;
    if (hud->seeded) {
        snprintf(line, sizeof line, "random track, seed %llu", hud->seed);
        note(&out[n++], line, 0.8f, 0.8f, 0.9f);
    }
    if (hud->valley && hud->valley->at_rest) {
        snprintf(line, sizeof line, "VALLEY at %.0f m: the car could not crest", hud->valley->rest_at);
        note(&out[n++], line, 1.0f, 0.45f, 0.35f);
    } else if (hud->valley && hud->valley->rolled_back) {
        snprintf(line, sizeof line, "rolled back at %.0f m (still swinging)", hud->valley->back_at);
        note(&out[n++], line, 1.0f, 0.65f, 0.3f);
    }
    if (hud->classic == COASTER_CLASSIC_CONSTANT) { /* CLI_CLASSIC_CONSTANT_TEXT, on two lines to fit */
        note(&out[n++], "classic: constant velocity", 0.6f, 0.85f, 1.0f);
        note(&out[n++], "(the report's rule off its tuned curve)", 0.6f, 0.85f, 1.0f);
    }
    if (hud->note && *hud->note) note(&out[n++], hud->note, 1.0f, 0.85f, 0.95f);
    return n;
}

/* The first readouts: mode, speed, height, loads, the frame rate or the time. */
static void readout_lines(const coaster_ride_state *st, const hud_info *hud, float x, float y, float sc, float lh)
{
    char line[512];
    snprintf(line, sizeof line, "mode %s  bank %s  camera %s%s", coaster_mode_name(st->mode),
             hud->bank ? hud->bank : "auto", hud->camera, hud->paused ? "  PAUSED" : "");
    text(x, y, sc, line, 1, 1, 1);
    /* lift: a chain or the floor speed adds energy; in classic, the report's constant velocity */
    snprintf(line, sizeof line, "speed %5.1f m/s  %5.1f km/h%s", st->speed, st->speed * 3.6f,
             !st->lift ? "" : st->mode == COASTER_MODE_CLASSIC ? "  constant v" : "  lift");
    text(x, y + lh, sc, line, 1, 0.9f, 0.5f);
    snprintf(line, sizeof line, "height %5.1f m   lap %llu", st->height, (unsigned long long)st->lap);
    text(x, y + 2 * lh, sc, line, 1, 1, 1);
    snprintf(line, sizeof line, "g vertical %+5.2f  lateral %+5.2f  long %+5.2f", st->g_vert, st->g_lat, st->g_long);
    text(x, y + 3 * lh, sc, line, 0.7f, 1, 0.7f);
    if (hud->fps >= 0) snprintf(line, sizeof line, "%.0f fps   time x%.2g   H: help", hud->fps, hud->time_scale);
    else snprintf(line, sizeof line, "t = %.2f s", st->time_s);
    text(x, y + 4 * lh, sc, line, 0.8f, 0.8f, 0.9f);
}

/* Green with 40% of its limit or more to spare, through yellow to red once past it (a rider
 * seated at 1 g for 12 s keeps half of the 2 g limit: green). */
static void margin_rgb(float frac, float *r, float *g)
{
    *r = frac >= 0.4f ? 1.6f * (1.0f - frac) - 0.16f : 1.0f;
    *g = frac >= 0.4f ? 1.0f : frac > 0.0f ? 0.3f + 1.75f * frac : 0.3f;
    if (*r < 0.2f) *r = 0.2f;
}

/* The limits by duration: each axis's least margin so far (an axis that never held a load 0.2 s:
 * a dash), coloured by how much of its limit is left. */
static void margins(const coaster_judge *j, float x, float y, float sc)
{
    char word[32];
    int a;
    text(x, y, sc, "margin g", 0.75f, 0.75f, 0.8f);
    x += (text_width("margin g") + 6.0f) * sc;
    for (a = 0; a < COASTER_AXES; a++) {
        const coaster_event *e = &j->worst[a];
        float r = 0.6f, g = 0.6f;
        if (e->segment >= 0) {
            snprintf(word, sizeof word, "%s %+.1f", coaster_axis_name((coaster_axis)a), e->margin);
            margin_rgb(e->limit > 0.0f ? e->margin / e->limit : 1.0f, &r, &g);
        } else {
            snprintf(word, sizeof word, "%s -", coaster_axis_name((coaster_axis)a));
        }
        text(x, y, sc, word, r, g, 0.3f);
        x += (text_width(word) + 6.0f) * sc;
    }
}

/* The readouts, the notes, the chart and the envelope; returns the panel's bottom edge. */
static float readouts(const struct scene *s, const coaster_ride_state *st, const hud_info *hud, float sc, int h)
{
    char line[512];
    hud_note nt[HUD_NOTES];
    const int small = h < 300, nn = notes(hud, nt); /* small: no room for the chart */
    /* the chart: its legend's line and a box some 56 lines high (at scale 1) under it */
    const float lh = 11.0f * sc, x = 10, y = 10, chart_h = small ? 0.0f : lh + 60 * sc, chart_top = y + (5 + nn) * lh,
                below = chart_top + chart_h + 2 + lh * (hud->envelope ? 1 : 0),
                bottom = below + lh * (hud->judge && hud->limits == HUD_LIMITS_ASTM ? 1 : 0) + 6;
    int i;
    panel(x - 6, y - 6, x + 300 * sc, bottom);
    readout_lines(st, hud, x, y, sc, lh);
    for (i = 0; i < nn; i++) text(x, y + (5 + i) * lh, sc, nt[i].text, nt[i].r, nt[i].g, nt[i].b);
    if (!small) chart(s, hud, x, chart_top + 2, 290 * sc, chart_h - 4, sc);
    if (hud->envelope && hud->envelope->seconds > 0) {
        const coaster_envelope *e = hud->envelope;
        snprintf(line, sizeof line, "g %+.1f..%+.1f  lat %.2f  air %.1fs %s", e->vert_min, e->vert_max, e->lat_max,
                 e->airtime, e->outside ? "OUTSIDE" : "ok");
        text(x, chart_top + chart_h + 2, sc, line, e->outside ? 1.0f : 0.7f, e->outside ? 0.5f : 1.0f, 0.7f);
    }
    if (hud->judge && hud->limits == HUD_LIMITS_ASTM) margins(hud->judge, x, below, sc);
    return bottom;
}

/* One rating and its largest terms, on one line. */
static void rating_line(char *line, size_t n, const char *name, const coaster_rating *r)
{
    int i, k = snprintf(line, n, "%-10s %5.2f =", name, r->total);
    for (i = 0; i < r->count && i < 4 && k > 0 && (size_t)k < n; i++)
        k += snprintf(line + k, n - (size_t)k, "%s %s %+.2f", i ? "," : "", r->term[i].name, r->term[i].value);
}

/* The ride's statistics and its three ratings, bottom left (coaster-ride's summary, shortened). */
static void stats_panel(const coaster_stats *s, int h, float sc)
{
    char lines[5][160];
    coaster_ratings rt;
    const float lh = 11.0f * sc, y = (float)h - 7 * lh - 12; /* above the message line */
    int i;
    if (coaster_rate(s, &rt, NULL) != COASTER_OK) return;
    snprintf(lines[0], sizeof lines[0], "length %.0f m  height %.1f..%.1f m  drop %.1f m  top %.1f m/s  lap %.1f s",
             s->length, s->height_min, s->height_max, s->drop_max, s->speed_max, s->lap_time);
    snprintf(lines[1], sizeof lines[1], "inversions %d  airtime %.2f s (%d)  direction changes %d", s->inversions,
             s->airtime, s->air_moments, s->direction_changes);
    rating_line(lines[2], sizeof lines[2], "excitement", &rt.excitement);
    rating_line(lines[3], sizeof lines[3], "intensity", &rt.intensity);
    rating_line(lines[4], sizeof lines[4], "nausea", &rt.nausea);
    panel(4, y - 6, 16 + 430 * sc, y + 5 * lh + 4);
    for (i = 0; i < 5; i++) text(10, y + (float)i * lh, sc, lines[i], i < 2 ? 0.85f : 1.0f, i < 2 ? 0.9f : 0.85f, i < 2 ? 1.0f : 0.55f);
}

void hud_draw(const struct scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud)
{
    const float sc = hud_scale(w, h), lh = 11.0f * sc;
    float bottom;
    setup_2d(w, h);
    bottom = readouts(s, st, hud, sc, h);
    if (hud->stats && h >= 300 && (float)w >= 24 + 430 * sc) stats_panel(hud->stats, h, sc); /* room for it */
    if (hud->message && *hud->message) {
        panel(4, (float)h - lh - 16, 16 + text_width(hud->message) * sc, (float)h - 4);
        text(10, (float)h - lh - 10, sc, hud->message, 1, 1, 0.6f);
    }
    if (hud->help) { /* below the readouts, never over them */
        int lines = 1;
        const char *p;
        for (p = hud->help; *p; p++) lines += *p == '\n';
        panel(4, bottom + 8, 16 + 480 * sc, bottom + 20 + lines * lh);
        text(10, bottom + 14, sc, hud->help, 1, 1, 1);
    }
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
}
