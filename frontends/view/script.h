/* script.h - key and mouse events at given frame numbers, so tests drive the
 * viewer the way a person does. One event per line: FRAME VERB ARGS
 *   key NAME | keydown NAME | keyup NAME      NAME: a letter or digit, [ ] + - space,
 *        esc tab left right up down pageup pagedown f1 shift insert delete backspace, with
 *        ctrl+ / shift+ prefixes (ctrl+z, ctrl+shift+z); keydown shift .. keyup shift holds Shift
 *   press X Y [left|right] | release X Y [left|right] | move X Y   (window pixels)
 *   screenshot FILE | quit
 * '#' starts a comment. Frames count from 1; events run before their frame is drawn.
 * A screenshot's FILE is the rest of the line (it may hold spaces). Anything else on a
 * line -- no frame number, an extra word, a line over SCRIPT_MAX_LINE bytes -- is an
 * error naming the file and line. */
#ifndef COASTER_SCRIPT_H
#define COASTER_SCRIPT_H
#include <stddef.h>

#define SCRIPT_MAX_EVENTS 4096
#define SCRIPT_MAX_LINE 4096
#define SCRIPT_MAX_BYTES (1 << 20)

/* What the events call, each given `user` (the program's state, as the window's callbacks are). */
typedef struct script_hooks {
    void (*key)(void *user, int key, int mods, int down);
    void (*mouse)(void *user, int button, int state, int x, int y);
    void (*motion)(void *user, int x, int y);
    void (*screenshot)(void *user, const char *path);
    void (*quit)(void *user);
    void *user;
} script_hooks;

typedef struct script_event {
    long frame;
    int verb, key, mods, x, y, button;
    int line;                   /* where it is in the script */
    char path[1024];            /* longer file names are refused, not cut */
} script_event;

typedef struct script {
    script_hooks hooks;
    int count, next;
    script_event ev[SCRIPT_MAX_EVENTS];
} script;

/* Parse a script from memory (`name` for messages). Returns 0, or -1 with "name:line: what" in err. */
int script_parse(script *s, const char *name, const char *text, size_t len, const script_hooks *hooks, char *err,
                 size_t errlen);
/* Read a script file (a regular file of at most SCRIPT_MAX_BYTES) and parse it. */
int script_load(script *s, const char *path, const script_hooks *hooks, char *err, size_t errlen);
/* The file of the i-th screenshot event (counting from 0) and its line, or NULL past the last. */
const char *script_shot_file(const script *s, int i, int *line);
/* Run the events due at this frame. */
void script_run(script *s, long frame);
#endif
