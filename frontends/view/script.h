/* script.h - key and mouse events at given frame numbers, so tests drive the
 * viewer the way a person does. One event per line: FRAME VERB ARGS
 *   key NAME | keydown NAME | keyup NAME      NAME: a letter or digit, [ ] + - space,
 *        esc tab left right up down pageup pagedown f1, with ctrl+ / shift+ prefixes
 *   press X Y [left|right] | release X Y [left|right] | move X Y   (window pixels)
 *   screenshot FILE | quit
 * '#' starts a comment. Frames count from 1; events run before their frame is drawn. */
#ifndef COASTER_SCRIPT_H
#define COASTER_SCRIPT_H
#include <stddef.h>

#define SCRIPT_MAX_EVENTS 4096

typedef struct script_hooks {
    void (*key)(int key, int mods, int down);
    void (*mouse)(int button, int state, int x, int y);
    void (*motion)(int x, int y);
    void (*screenshot)(const char *path);
    void (*quit)(void);
} script_hooks;

typedef struct script_event {
    long frame;
    int verb, key, mods, x, y, button;
    char path[300];
} script_event;

typedef struct script {
    script_hooks hooks;
    int count, next;
    script_event ev[SCRIPT_MAX_EVENTS];
} script;

/* Returns 0, or -1 with "file:line: what" in err. */
int script_load(script *s, const char *path, const script_hooks *hooks, char *err, size_t errlen);
/* Run the events due at this frame. */
void script_run(script *s, long frame);
#endif
