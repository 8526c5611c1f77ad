/* hud.c - the heads-up display: speed, height, loads, the loads chart and the force envelope's
 * verdict in words (compact, the default), or the full panel (mode, bank, camera, time, loads so
 * far, margins); messages, help and the statistics panel. Text is stb_easy_font's glyphs, which
 * are quads on a whole-unit grid: drawn at whole-pixel positions and a whole-number scale they
 * land on pixels exactly, with no blended edge. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stb/stb_easy_font.h>
#include "hud.h"
#include "scene.h"

#define LINE 11.0f /* a text line's height, in font units */

static FILE *hud_out; /* --print-hud: where text() also writes its lines */
static int hud_shadow; /* compact: no panel behind the text, a dark copy one step down and right */

static const char *const layout_name[HUD_LAYOUTS] = {"compact", "full", "off"};
int hud_layout_parse(const char *name)
{
    int i;
    for (i = 0; i < HUD_LAYOUTS; i++)
        if (strcmp(name, layout_name[i]) == 0) return i;
    return -1;
}

static void glyphs(const char *buf, float x, float y, float sc, int quads)
{
    glPushMatrix();
    glTranslatef(x, y, 0);
    glScalef(sc, sc, 1);
    glVertexPointer(2, GL_FLOAT, 16, buf);
    glDrawArrays(GL_QUADS, 0, quads * 4);
    glPopMatrix();
}

/* Lines of text from (x, y), rounded to whole pixels; print: also to hud_out. stb_easy_font needs
 * ~270 bytes of quads per character: drawn line by line. */
static void draw_text(float x, float y, float sc, const char *str, float r, float g, float b, int print)
{
    static char buf[200000];
    char line[512];
    int row = 0;
    x = floorf(x + 0.5f);
    y = floorf(y + 0.5f);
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
        if (print && hud_out) fprintf(hud_out, "%s\n", line);
        quads = stb_easy_font_print(0, 0, line, NULL, buf, sizeof buf);
        if (hud_shadow) {
            glColor4f(0, 0, 0, 0.7f);
            glyphs(buf, x + sc, y + (float)row * LINE * sc + sc, sc, quads);
        }
        glColor3f(r, g, b);
        glyphs(buf, x, y + (float)row * LINE * sc, sc, quads);
        str += n;
        if (*str == '\n') str++;
        row++;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* A line of the HUD's own text (--print-hud says it); label: the chart's scale, the help. */
static void text(float x, float y, float sc, const char *str, float r, float g, float b)
{
    draw_text(x, y, sc, str, r, g, b, 1);
}
static void label(float x, float y, float sc, const char *str, float r, float g, float b)
{
    draw_text(x, y, sc, str, r, g, b, 0);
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

static void fill(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

static void panel(float x0, float y0, float x1, float y1)
{
    glColor4f(0.05f, 0.07f, 0.1f, 0.6f);
    fill(x0, y0, x1, y1);
}

/* The text scale: a whole number (crisp glyphs), from the frame's height: 1 up to 719 lines,
 * 2 at 720p, 3 at 1080p, 6 at 2160p; never below the font's own size. */
static float hud_scale(int w, int h)
{
    int sc = (h < w ? h : w) / 360;
    return sc < 1 ? 1.0f : (float)sc;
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

/* ---- the envelope in words ------------------------------------------------------------ */

/* "lateral 0.69 g over 0.5 g for 0.19 s at 312 m" */
static void excursion_words(char *line, size_t n, const coaster_envelope *x)
{
    static const char *const what[4] = {"", "vertical %+.2f g over %+.3g g", "vertical %+.2f g under %+.3g g",
                                        "lateral %.2f g over %.3g g"};
    int k = snprintf(line, n, what[x->over_axis], x->over_load, x->over_limit);
    if (k > 0 && (size_t)k < n) snprintf(line + k, n - (size_t)k, " for %.2f s at %.0f m", x->over_s, x->over_at);
}

/* The limits by duration's verdict: ok, or the axis with the least margin, past its limit. */
static int astm_verdict(const coaster_meter_report *j, char *line, size_t n)
{
    const coaster_event *w = NULL;
    int a;
    for (a = 0; a < COASTER_AXES; a++)
        if (j->worst[a].segment >= 0 && (!w || j->worst[a].margin < w->margin)) w = &j->worst[a];
    if (!j->exceeded) {
        snprintf(line, n, "ok - within the astm limits");
        return 0;
    }
    if (w && w->margin < 0.0f)
        snprintf(line, n, "%s %.2f g over its %.3g g limit for %.2f s at %.0f m",
                 coaster_axis_name((coaster_axis)(w - j->worst)), w->load, w->limit, w->seconds, w->distance);
    else
        snprintf(line, n, "outside the astm limits (a load that is not a number)");
    return 1;
}

/* The verdict of the active limits in words and its colour: 1 if there is one yet. */
static int verdict(const hud_info *hud, char *line, size_t n, float rgb[3])
{
    int out;
    if (hud->limits == HUD_LIMITS_ASTM) {
        if (!hud->meter || !(hud->meter->envelope.seconds > 0)) return 0;
        out = astm_verdict(hud->meter, line, n);
    } else {
        const coaster_envelope *e = hud->meter ? &hud->meter->envelope : NULL;
        if (!e || !(e->seconds > 0)) return 0;
        out = e->outside;
        if (!out) snprintf(line, n, "ok - within comfort");
        else if (e->over_axis) excursion_words(line, n, e);
        else snprintf(line, n, "outside comfort (a load that is not a number)");
    }
    rgb[0] = out ? 1.0f : 0.7f;
    rgb[1] = out ? 0.5f : 1.0f;
    rgb[2] = 0.7f;
    return 1;
}

/* ---- the loads chart ------------------------------------------------------------------
 * The last 12 s of vertical, lateral and longitudinal load (scene_history's samples, the newest
 * at the right) on one chart, over the active limits shaded in each axis's colour; thin lines
 * mark the segment joints, brighter ones the laps. The legend is the line above the box, the g
 * scale at its left and the seconds under it: nothing is drawn over the curves. */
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
        const coaster_limits l = hud->meter ? hud->meter->envelope.limits : coaster_limits_default();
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
    glLineWidth(sc);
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

#define GREY 0.75f, 0.75f, 0.8f

/* A tick of sc pixels' width from (x0, y0) to (x1, y1), in the labels' grey. */
static void tick(float x0, float y0, float x1, float y1)
{
    glColor4f(GREY, 1.0f);
    fill(x0, y0, x1, y1);
}

/* The g scale's marks: the bands' extremes and 0 g. Returns the widest label, in font units. */
typedef struct g_marks { float g[3]; char text[3][16]; } g_marks;
static float chart_marks(const chart_band *b, int nb, g_marks *m)
{
    float wide = 0.0f;
    int i;
    m->g[0] = b[0].hi, m->g[1] = b[0].lo, m->g[2] = 0.0f;
    for (i = 1; i < nb; i++) {
        if (b[i].hi > m->g[0]) m->g[0] = b[i].hi;
        if (b[i].lo < m->g[1]) m->g[1] = b[i].lo;
    }
    for (i = 0; i < 3; i++) {
        snprintf(m->text[i], sizeof m->text[i], i == 2 ? "0" : "%+.1f", m->g[i]);
        if (text_width(m->text[i]) > wide) wide = text_width(m->text[i]);
    }
    return wide;
}

/* The g axis at the box's left: the marks (0 g when clear of the others), right-aligned, ticked. */
static void chart_g_axis(const chart_box *c, const g_marks *m, float sc)
{
    int i, n = 2;
    if (chart_y(c, m->g[1]) - chart_y(c, 0) > 8.0f * sc && chart_y(c, 0) - chart_y(c, m->g[0]) > 8.0f * sc) n = 3;
    for (i = 0; i < n; i++) {
        const float y = floorf(chart_y(c, m->g[i]) + 0.5f), half = (float)(int)(sc / 2);
        tick(c->x - 3 * sc, y - half, c->x, y - half + sc);
        label(c->x - (text_width(m->text[i]) + 4) * sc, y - 3.0f * sc, sc, m->text[i], GREY);
    }
}

/* The seconds under the box: 12 s ago at its left, 6 s, now at its right; ticked. */
static void chart_t_axis(const chart_box *c, float sc)
{
    static const char *const name[3] = {"-12 s", "-6 s", "now"};
    const float y = c->y + c->h;
    int i;
    for (i = 0; i < 3; i++) {
        const float x = floorf(c->x + c->w * (float)i / 2.0f + 0.5f), tw = text_width(name[i]) * sc;
        const float at = i == 0 ? x : i == 1 ? x - tw / 2 : x - tw;
        tick(x - (i == 2 ? sc : 0), y, x + (i == 2 ? 0 : sc), y + 3 * sc);
        label(at, y + 4 * sc, sc, name[i], GREY);
    }
}

/* The legend, above the box: the unit, each curve's name in its colour, the limits shaded. */
static void chart_legend(const hud_info *hud, float x, float y, float sc)
{
    int i;
    label(x, y, sc, "g:", GREY);
    x += (text_width("g:") + 4.0f) * sc;
    for (i = 0; i < CHART_AXES; i++) {
        label(x, y, sc, chart_name[i], chart_rgb[i][0], chart_rgb[i][1], chart_rgb[i][2]);
        x += (text_width(chart_name[i]) + 5.0f) * sc;
    }
    label(x, y, sc, hud->limits == HUD_LIMITS_ASTM ? "astm 0.2/12 s" : "comfort", GREY);
}

/* The chart from (x, y): the legend's line, then a bw x bh box (font units) with its g scale at
 * the left (as wide as its marks) and the seconds under it. Returns the bottom of the seconds' line. */
static float chart(const struct scene *s, const hud_info *hud, float x, float y, float bw, float bh, float sc)
{
    chart_band b[CHART_BANDS];
    const int nb = chart_bands(hud, b);
    chart_box c;
    g_marks m;
    c.x = floorf(x + (chart_marks(b, nb, &m) + 4.0f) * sc);
    c.y = floorf(y + (LINE + 1.0f) * sc);
    c.w = bw * sc;
    c.h = bh * sc;
    chart_range(s, b, nb, &c.lo, &c.hi);
    chart_ground(s, &c, b, nb);
    chart_curves(s, &c, sc);
    chart_legend(hud, c.x, y, sc);
    chart_g_axis(&c, &m, sc);
    chart_t_axis(&c, sc);
    return c.y + c.h + 12.0f * sc;
}

/* ---- the readouts ------------------------------------------------------------------------ */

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

/* The notes from y, one a line; returns the y under them. */
static float draw_notes(const hud_info *hud, float x, float y, float sc)
{
    hud_note nt[HUD_NOTES];
    const int nn = notes(hud, nt);
    int i;
    for (i = 0; i < nn; i++) text(x, y + (float)i * LINE * sc, sc, nt[i].text, nt[i].r, nt[i].g, nt[i].b);
    return y + (float)nn * LINE * sc;
}

/* A chain or the floor speed adds energy (lift); in classic, the report's constant velocity. */
static const char *lift_word(const coaster_ride_state *st)
{
    return !st->lift ? "" : st->mode == COASTER_MODE_CLASSIC ? "  constant v" : "  lift";
}

/* Compact: speed and height, the loads, the verdict, the notes and a small chart, on no panel. */
static float compact(const struct scene *s, const coaster_ride_state *st, const hud_info *hud, float sc, int h)
{
    char line[512];
    float rgb[3], x = 10, y = 10;
    snprintf(line, sizeof line, "%.1f m/s  %.0f km/h  height %.1f m%s%s", st->speed, st->speed * 3.6f, st->height,
             lift_word(st), hud->paused ? "  PAUSED" : "");
    text(x, y, sc, line, 1, 0.9f, 0.5f);
    snprintf(line, sizeof line, "g vert %+.2f  lat %+.2f  long %+.2f", st->g_vert, st->g_lat, st->g_long);
    text(x, y += LINE * sc, sc, line, 0.7f, 1, 0.7f);
    y += LINE * sc;
    if (verdict(hud, line, sizeof line, rgb)) {
        text(x, y, sc, line, rgb[0], rgb[1], rgb[2]);
        y += LINE * sc;
    }
    y = draw_notes(hud, x, y, sc);
    if (h >= 300) y = chart(s, hud, x, y + 2 * sc, 120, 32, sc); /* below 300 lines: no room for it */
    return y;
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
static void margins(const coaster_meter_report *j, float x, float y, float sc)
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

/* The full panel's first readouts: mode, speed, height, loads, the frame rate or the time. */
static void readout_lines(const coaster_ride_state *st, const hud_info *hud, float x, float y, float sc)
{
    char line[512];
    const float lh = LINE * sc;
    snprintf(line, sizeof line, "mode %s  bank %s  camera %s%s", coaster_mode_name(st->mode),
             hud->bank ? hud->bank : "auto", hud->camera, hud->paused ? "  PAUSED" : "");
    text(x, y, sc, line, 1, 1, 1);
    snprintf(line, sizeof line, "speed %5.1f m/s  %5.1f km/h%s", st->speed, st->speed * 3.6f, lift_word(st));
    text(x, y + lh, sc, line, 1, 0.9f, 0.5f);
    snprintf(line, sizeof line, "height %5.1f m   lap %llu", st->height, (unsigned long long)st->lap);
    text(x, y + 2 * lh, sc, line, 1, 1, 1);
    snprintf(line, sizeof line, "g vertical %+5.2f  lateral %+5.2f  long %+5.2f", st->g_vert, st->g_lat, st->g_long);
    text(x, y + 3 * lh, sc, line, 0.7f, 1, 0.7f);
    if (hud->fps >= 0) snprintf(line, sizeof line, "%.0f fps   time x%.2g   H: help   U: HUD", hud->fps, hud->time_scale);
    else snprintf(line, sizeof line, "t = %.2f s", st->time_s);
    text(x, y + 4 * lh, sc, line, 0.8f, 0.8f, 0.9f);
}

/* The full panel's lines under the chart: the verdict, the loads so far, a brief excursion (under
 * the hold time, so not outside), the margins. Drawn when draw is set; returns the y under them. */
static float envelope_lines(const hud_info *hud, float x, float y, float sc, int draw)
{
    char line[512];
    float rgb[3];
    const coaster_envelope *e = hud->meter ? &hud->meter->envelope : NULL;
    const float lh = LINE * sc;
    if (verdict(hud, line, sizeof line, rgb)) {
        if (draw) text(x, y, sc, line, rgb[0], rgb[1], rgb[2]);
        y += lh;
    }
    if (e && e->seconds > 0) {
        snprintf(line, sizeof line, "so far: vertical %+.1f to %+.1f g, lateral up to %.2f g, airtime %.1f s",
                 e->vert_min, e->vert_max, e->lat_max, e->airtime);
        if (draw) text(x, y, sc, line, 0.8f, 0.8f, 0.9f);
        y += lh;
        if (!e->outside && e->over_axis && hud->limits != HUD_LIMITS_ASTM) {
            int k = snprintf(line, sizeof line, "briefly ");
            excursion_words(line + k, sizeof line - (size_t)k, e);
            if (draw) text(x, y, sc, line, 0.9f, 0.9f, 0.6f);
            y += lh;
        }
    }
    if (hud->meter && hud->limits == HUD_LIMITS_ASTM) {
        if (draw) margins(hud->meter, x, y, sc);
        y += lh;
    }
    return y;
}

/* Full: the panel of readouts, notes, the chart and the envelope; returns its bottom edge. */
static float full(const struct scene *s, const coaster_ride_state *st, const hud_info *hud, float sc, int h)
{
    const float x = 10, y = 10, top = y + 5 * LINE * sc;
    hud_note nt[HUD_NOTES];
    const int small = h < 300; /* no room for the chart */
    const float chart_top = top + (float)notes(hud, nt) * LINE * sc,
                chart_h = small ? 0.0f : (LINE + 1 + 56 + 12 + 2) * sc,
                bottom = envelope_lines(hud, x, chart_top + chart_h, sc, 0) + 6;
    panel(x - 6, y - 6, x + 372 * sc, bottom);
    readout_lines(st, hud, x, y, sc);
    draw_notes(hud, x, top, sc);
    if (!small) chart(s, hud, x, chart_top + 2 * sc, 290, 56, sc);
    envelope_lines(hud, x, chart_top + chart_h, sc, 1);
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
static void stats_panel(const coaster_meter_report *m, int h, float sc)
{
    char lines[5][160];
    const coaster_stats *s = &m->stats;
    const coaster_ratings *r = &m->ratings;
    const float lh = LINE * sc, y = (float)h - 7 * lh - 12; /* above the message line */
    int i;
    snprintf(lines[0], sizeof lines[0], "length %.0f m  height %.1f..%.1f m  drop %.1f m  top %.1f m/s  lap %.1f s",
             s->length, s->height_min, s->height_max, s->drop_max, s->speed_max, s->lap_time);
    snprintf(lines[1], sizeof lines[1], "inversions %d  airtime %.2f s (%d)  direction changes %d", s->inversions,
             s->airtime, s->air_moments, s->direction_changes);
    rating_line(lines[2], sizeof lines[2], "excitement", &r->excitement);
    rating_line(lines[3], sizeof lines[3], "intensity", &r->intensity);
    rating_line(lines[4], sizeof lines[4], "nausea", &r->nausea);
    panel(4, y - 6, 16 + 430 * sc, y + 5 * lh + 4);
    for (i = 0; i < 5; i++) text(10, y + (float)i * lh, sc, lines[i], i < 2 ? 0.85f : 1.0f, i < 2 ? 0.9f : 0.85f, i < 2 ? 1.0f : 0.55f);
}

void hud_draw(const struct scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud)
{
    const float sc = hud_scale(w, h), lh = LINE * sc;
    float bottom = 4;
    setup_2d(w, h);
    hud_out = hud->print;
    hud_shadow = hud->layout == HUD_COMPACT;
    if (hud->layout == HUD_FULL) bottom = full(s, st, hud, sc, h);
    else if (hud->layout != HUD_OFF) bottom = compact(s, st, hud, sc, h);
    hud_shadow = 0; /* the panels below have their own ground */
    if (hud->layout != HUD_OFF && hud->stats && hud->meter && h >= 300 && (float)w >= 24 + 430 * sc) /* room for it */
        stats_panel(hud->meter, h, sc);
    if (hud->message && *hud->message) {
        panel(4, (float)h - lh - 16, 16 + text_width(hud->message) * sc, (float)h - 4);
        text(10, (float)h - lh - 10, sc, hud->message, 1, 1, 0.6f);
    }
    if (hud->help) { /* below the readouts, never over them */
        int lines = 1;
        const char *p;
        for (p = hud->help; *p; p++) lines += *p == '\n';
        panel(4, bottom + 8, 16 + 480 * sc, bottom + 20 + lines * lh);
        label(10, bottom + 14, sc, hud->help, 1, 1, 1);
    }
    if (hud_out) fprintf(hud_out, "\n"); /* the frame's lines end */
    hud_out = NULL;
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
}
