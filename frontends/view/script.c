/* script.c - see script.h. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "glut.h"
#include "script.h"

enum { V_KEY, V_KEYDOWN, V_KEYUP, V_PRESS, V_RELEASE, V_MOVE, V_SHOT, V_QUIT };

static int parse_key(const char *name, int *key, int *mods)
{
    static const struct { const char *n; int k; } named[] = {
        {"esc", GLUT_KEY_ESCAPE}, {"tab", GLUT_KEY_TAB}, {"enter", GLUT_KEY_ENTER}, {"left", GLUT_KEY_LEFT},
        {"right", GLUT_KEY_RIGHT}, {"up", GLUT_KEY_UP}, {"down", GLUT_KEY_DOWN}, {"pageup", GLUT_KEY_PAGE_UP},
        {"pagedown", GLUT_KEY_PAGE_DOWN}, {"f1", GLUT_KEY_F1}, {"space", ' '}, {"shift", GLUT_KEY_SHIFT},
    };
    size_t i;
    *mods = 0;
    for (;;) {
        if (strncmp(name, "ctrl+", 5) == 0) { *mods |= GLUT_MOD_CTRL; name += 5; }
        else if (strncmp(name, "shift+", 6) == 0) { *mods |= GLUT_MOD_SHIFT; name += 6; }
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

int script_load(script *s, const char *path, const script_hooks *hooks, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    char line[512];
    int n = 0;
    long last = 0;
    memset(s, 0, sizeof *s);
    s->hooks = *hooks;
    if (!f) { snprintf(err, errlen, "%s: %s", path, strerror(errno)); return -1; }
    while (fgets(line, sizeof line, f)) {
        char verb[32], a1[300], a2[32], a3[32];
        long frame;
        int got;
        script_event *e;
        char *hash = strchr(line, '#');
        n++;
        if (hash) *hash = '\0';
        a1[0] = a2[0] = a3[0] = '\0';
        got = sscanf(line, "%ld %31s %299s %31s %31s", &frame, verb, a1, a2, a3);
        if (got <= 0) continue;
        if (got < 2 || frame < 1) { snprintf(err, errlen, "%s:%d: expected 'FRAME VERB ...' with FRAME >= 1", path, n); fclose(f); return -1; }
        if (frame < last) { snprintf(err, errlen, "%s:%d: frames must not go backwards", path, n); fclose(f); return -1; }
        if (s->count >= SCRIPT_MAX_EVENTS) { snprintf(err, errlen, "%s:%d: more than %d events", path, n, SCRIPT_MAX_EVENTS); fclose(f); return -1; }
        last = frame;
        e = &s->ev[s->count];
        memset(e, 0, sizeof *e);
        e->frame = frame;
        if (strcmp(verb, "key") == 0 || strcmp(verb, "keydown") == 0 || strcmp(verb, "keyup") == 0) {
            e->verb = verb[3] == '\0' ? V_KEY : verb[3] == 'd' ? V_KEYDOWN : V_KEYUP;
            if (got < 3 || parse_key(a1, &e->key, &e->mods) != 0) {
                snprintf(err, errlen, "%s:%d: unknown key '%s'", path, n, a1);
                fclose(f);
                return -1;
            }
        } else if (strcmp(verb, "press") == 0 || strcmp(verb, "release") == 0 || strcmp(verb, "move") == 0) {
            char *end1, *end2;
            e->verb = verb[0] == 'p' ? V_PRESS : verb[0] == 'r' ? V_RELEASE : V_MOVE;
            e->x = (int)strtol(a1, &end1, 10);
            e->y = (int)strtol(a2, &end2, 10);
            if (got < 4 || *end1 || *end2) { snprintf(err, errlen, "%s:%d: expected '%s X Y'", path, n, verb); fclose(f); return -1; }
            e->button = GLUT_LEFT_BUTTON;
            if (got == 5) {
                if (strcmp(a3, "right") == 0) e->button = GLUT_RIGHT_BUTTON;
                else if (strcmp(a3, "left") != 0) { snprintf(err, errlen, "%s:%d: button '%s' is not left or right", path, n, a3); fclose(f); return -1; }
            }
        } else if (strcmp(verb, "screenshot") == 0) {
            e->verb = V_SHOT;
            if (got < 3) { snprintf(err, errlen, "%s:%d: screenshot needs a file", path, n); fclose(f); return -1; }
            snprintf(e->path, sizeof e->path, "%s", a1);
        } else if (strcmp(verb, "quit") == 0) {
            e->verb = V_QUIT;
        } else {
            snprintf(err, errlen, "%s:%d: unknown event '%s'", path, n, verb);
            fclose(f);
            return -1;
        }
        s->count++;
    }
    fclose(f);
    return 0;
}

void script_run(script *s, long frame)
{
    while (s->next < s->count && s->ev[s->next].frame <= frame) {
        const script_event *e = &s->ev[s->next++];
        switch (e->verb) {
        case V_KEY: s->hooks.key(e->key, e->mods, 1); s->hooks.key(e->key, e->mods, 0); break;
        case V_KEYDOWN: s->hooks.key(e->key, e->mods, 1); break;
        case V_KEYUP: s->hooks.key(e->key, e->mods, 0); break;
        case V_PRESS: s->hooks.motion(e->x, e->y); s->hooks.mouse(e->button, GLUT_DOWN, e->x, e->y); break;
        case V_RELEASE: s->hooks.motion(e->x, e->y); s->hooks.mouse(e->button, GLUT_UP, e->x, e->y); break;
        case V_MOVE: s->hooks.motion(e->x, e->y); break;
        case V_SHOT: s->hooks.screenshot(e->path); break;
        case V_QUIT: s->hooks.quit(); break;
        }
    }
}
