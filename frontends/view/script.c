/* script.c - see script.h. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "glut.h"
#include "script.h"
#include "trackload.h"

enum { V_KEY, V_KEYDOWN, V_KEYUP, V_PRESS, V_RELEASE, V_MOVE, V_SHOT, V_QUIT };

static int parse_key(const char *name, int *key, int *mods)
{
    static const struct { const char *n; int k; } named[] = {
        {"esc", GLW_KEY_ESCAPE}, {"tab", GLW_KEY_TAB}, {"enter", GLW_KEY_ENTER}, {"left", GLW_KEY_LEFT},
        {"right", GLW_KEY_RIGHT}, {"up", GLW_KEY_UP}, {"down", GLW_KEY_DOWN}, {"pageup", GLW_KEY_PAGE_UP},
        {"pagedown", GLW_KEY_PAGE_DOWN}, {"f1", GLW_KEY_F1}, {"space", ' '}, {"shift", GLW_KEY_SHIFT},
        {"insert", GLW_KEY_INSERT}, {"delete", GLW_KEY_DELETE}, {"backspace", GLW_KEY_BACKSPACE},
    };
    size_t i;
    *mods = 0;
    for (;;) {
        if (strncmp(name, "ctrl+", 5) == 0) { *mods |= GLW_MOD_CTRL; name += 5; }
        else if (strncmp(name, "shift+", 6) == 0) { *mods |= GLW_MOD_SHIFT; name += 6; }
        else break;
    }
    for (i = 0; i < sizeof named / sizeof named[0]; i++)
        if (strcmp(name, named[i].n) == 0) { *key = named[i].k; return 0; }
    if (strlen(name) == 1) {
        char c = name[0];
        if (c >= 'a' && c <= 'z') c = (char)(c - 'a' + 'A');
        if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || strchr("[]+-", c)) { *key = c; return 0; }
    }
    return -1;
}

static int blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
static char *skip(char *p) { while (blank(*p)) p++; return p; }

/* Split s into words in place; returns how many there are (w holds at most max). */
static int split(char *s, char **w, int max)
{
    int n = 0;
    s = skip(s);
    while (*s) {
        if (n < max) w[n] = s;
        n++;
        while (*s && !blank(*s)) s++;
        if (*s) *s++ = '\0';
        s = skip(s);
    }
    return n;
}

static int bad(char *err, size_t errlen, const char *name, int line, const char *what, const char *arg)
{
    snprintf(err, errlen, "%s:%d: %s%s%s%s", cli_shown(name), line, what, arg ? " '" : "", arg ? arg : "", arg ? "'" : "");
    return -1;
}

static int pointer(script_event *e, const char *verb, char *rest, const char *name, int line, char *err, size_t errlen)
{
    char *w[3], *end;
    long v;
    int n = split(rest, w, 3);
    e->verb = verb[0] == 'p' ? V_PRESS : verb[0] == 'r' ? V_RELEASE : V_MOVE;
    if (n < 2 || n > (e->verb == V_MOVE ? 2 : 3)) return bad(err, errlen, name, line, "expected X Y (and left or right) after", verb);
    v = strtol(w[0], &end, 10);
    if (*end || v < -100000 || v > 100000) return bad(err, errlen, name, line, "not a pixel x:", w[0]);
    e->x = (int)v;
    v = strtol(w[1], &end, 10);
    if (*end || v < -100000 || v > 100000) return bad(err, errlen, name, line, "not a pixel y:", w[1]);
    e->y = (int)v;
    e->button = GLW_LEFT_BUTTON;
    if (n == 3 && strcmp(w[2], "right") == 0) e->button = GLW_RIGHT_BUTTON;
    else if (n == 3 && strcmp(w[2], "left") != 0) return bad(err, errlen, name, line, "button is not left or right:", w[2]);
    return 0;
}

/* The event after the frame number: VERB and what follows it. */
static int event(script_event *e, char *verb, char *rest, const char *name, int line, char *err, size_t errlen)
{
    char *w[2];
    if (!strcmp(verb, "key") || !strcmp(verb, "keydown") || !strcmp(verb, "keyup")) {
        e->verb = verb[3] == '\0' ? V_KEY : verb[3] == 'd' ? V_KEYDOWN : V_KEYUP;
        if (split(rest, w, 2) != 1) return bad(err, errlen, name, line, "expected one key name after", verb);
        if (parse_key(w[0], &e->key, &e->mods) != 0) return bad(err, errlen, name, line, "unknown key", w[0]);
        return 0;
    }
    if (!strcmp(verb, "press") || !strcmp(verb, "release") || !strcmp(verb, "move"))
        return pointer(e, verb, rest, name, line, err, errlen);
    if (!strcmp(verb, "screenshot")) {
        e->verb = V_SHOT;
        if (!*rest) return bad(err, errlen, name, line, "screenshot needs a file", NULL);
        if (strlen(rest) >= sizeof e->path) return bad(err, errlen, name, line, "file name too long", NULL);
        snprintf(e->path, sizeof e->path, "%s", rest); /* the rest of the line: it may hold spaces */
        return 0;
    }
    if (!strcmp(verb, "quit")) {
        e->verb = V_QUIT;
        return *rest ? bad(err, errlen, name, line, "unexpected", rest) : 0;
    }
    return bad(err, errlen, name, line, "unknown event", verb);
}

/* One line: FRAME VERB ARGS, or blank, or a comment. */
static int one_line(script *s, char *text, long *last, const char *name, int line, char *err, size_t errlen)
{
    char *p, *end, *verb;
    long frame;
    script_event *e;
    size_t n;
    for (p = text; *p; p++) /* a comment starts with a '#' at the start of a word: shot#1.png is a name */
        if (*p == '#' && (p == text || blank(p[-1]))) { *p = '\0'; break; }
    for (n = strlen(text); n > 0 && blank(text[n - 1]); n--) text[n - 1] = '\0';
    p = skip(text);
    if (!*p) return 0;
    if (*p < '0' || *p > '9') return bad(err, errlen, name, line, "expected a frame number, found", p);
    frame = strtol(p, &end, 10);
    if (frame < 1 || frame > 1000000000L || (*end && !blank(*end))) return bad(err, errlen, name, line, "frame must be a number from 1", NULL);
    if (frame < *last) return bad(err, errlen, name, line, "frames must not go backwards", NULL);
    if (s->count >= SCRIPT_MAX_EVENTS) return bad(err, errlen, name, line, "too many events (SCRIPT_MAX_EVENTS)", NULL);
    verb = skip(end);
    if (!*verb) return bad(err, errlen, name, line, "expected an event after the frame number", NULL);
    for (p = verb; *p && !blank(*p); p++) {
    }
    if (*p) *p++ = '\0';
    e = &s->ev[s->count];
    memset(e, 0, sizeof *e);
    e->frame = frame;
    e->line = line;
    if (event(e, verb, skip(p), name, line, err, errlen) != 0) return -1;
    *last = frame;
    s->count++;
    return 0;
}

int script_parse(script *s, const char *name, const char *text, size_t len, const script_hooks *hooks, char *err,
                 size_t errlen)
{
    static char line[SCRIPT_MAX_LINE + 1];
    size_t at = 0, end;
    int n = 0;
    long last = 0;
    s->count = s->next = 0; /* not the whole struct: the events are written as they are parsed */
    if (hooks) s->hooks = *hooks;
    while (at < len) {
        size_t start = at;
        while (at < len && text[at] != '\n') {
            if (text[at] == '\0') return bad(err, errlen, name, n + 1, "NUL byte in the script", NULL);
            at++;
        }
        n++;
        end = at > start && text[at - 1] == '\r' ? at - 1 : at; /* CRLF counts like LF */
        if (end - start > SCRIPT_MAX_LINE) return bad(err, errlen, name, n, "line longer than 4096 bytes", NULL);
        memcpy(line, text + start, end - start);
        line[end - start] = '\0';
        if (at < len) at++;
        if (one_line(s, line, &last, name, n, err, errlen) != 0) return -1;
    }
    return 0;
}

int script_load(script *s, const char *path, const script_hooks *hooks, char *err, size_t errlen)
{
    static char buf[SCRIPT_MAX_BYTES + 1];
    size_t len;
    if (trackload_read(path, buf, sizeof buf, &len, err, errlen) != 0) return -1; /* regular files only */
    return script_parse(s, path, buf, len, hooks, err, errlen);
}

const char *script_shot_file(const script *s, int i, int *line)
{
    int k;
    for (k = 0; k < s->count; k++)
        if (s->ev[k].verb == V_SHOT && i-- == 0) {
            *line = s->ev[k].line;
            return s->ev[k].path;
        }
    return NULL;
}

void script_run(script *s, long frame)
{
    while (s->next < s->count && s->ev[s->next].frame <= frame) {
        const script_event *e = &s->ev[s->next++];
        const script_hooks *h = &s->hooks;
        switch (e->verb) {
        case V_KEY: h->key(h->user, e->key, e->mods, 1); h->key(h->user, e->key, e->mods, 0); break;
        case V_KEYDOWN: h->key(h->user, e->key, e->mods, 1); break;
        case V_KEYUP: h->key(h->user, e->key, e->mods, 0); break;
        case V_PRESS: h->motion(h->user, e->x, e->y); h->mouse(h->user, e->button, GLW_DOWN, e->x, e->y); break;
        case V_RELEASE: h->motion(h->user, e->x, e->y); h->mouse(h->user, e->button, GLW_UP, e->x, e->y); break;
        case V_MOVE: h->motion(h->user, e->x, e->y); break;
        case V_SHOT: h->screenshot(h->user, e->path); break;
        case V_QUIT: h->quit(h->user); break;
        }
    }
}
