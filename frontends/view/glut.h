/* glut.h - a small GLUT-like layer over GLFW: the viewer registers display,
 * reshape, keyboard, mouse, motion and idle callbacks as a GLUT program does,
 * and scripts inject events through the same entry points. */
#ifndef COASTER_GLUT_H
#define COASTER_GLUT_H

/* Key codes: printable keys are their upper-case ASCII; the rest below. */
enum {
    GLUT_KEY_ESCAPE = 256, GLUT_KEY_ENTER, GLUT_KEY_TAB, GLUT_KEY_LEFT, GLUT_KEY_RIGHT, GLUT_KEY_UP,
    GLUT_KEY_DOWN, GLUT_KEY_PAGE_UP, GLUT_KEY_PAGE_DOWN, GLUT_KEY_F1, GLUT_KEY_SHIFT
};
enum { GLUT_MOD_SHIFT = 1, GLUT_MOD_CTRL = 2, GLUT_MOD_ALT = 4 };
enum { GLUT_LEFT_BUTTON = 0, GLUT_RIGHT_BUTTON = 1, GLUT_MIDDLE_BUTTON = 2 };
enum { GLUT_DOWN = 1, GLUT_UP = 0 };

typedef struct glut_callbacks {
    void (*display)(void);
    void (*reshape)(int fb_w, int fb_h);
    void (*keyboard)(int key, int mods, int down);   /* down: 1 press/repeat, 0 release */
    void (*mouse)(int button, int state, int x, int y);
    void (*motion)(int x, int y);                   /* pointer moved (buttons held or not) */
    void (*look)(double dx, double dy);             /* relative motion while the cursor is captured */
    void (*idle)(void);                             /* once per loop, before display */
} glut_callbacks;

int glut_init(int w, int h, const char *title, int fullscreen, char *err, unsigned long errlen);
void glut_set_callbacks(const glut_callbacks *cb);
void glut_main_loop(void);
void glut_leave_main_loop(void);
void glut_swap_buffers(void);
double glut_time(void);
/* Window coordinates to framebuffer pixels (high-DPI). */
void glut_to_framebuffer(double x, double y, float *fx, float *fy);
void glut_capture_cursor(int on);
int glut_cursor_captured(void);
void glut_toggle_fullscreen(void);
void glut_shutdown(void);
#endif
