/* glut.h - a small GLUT-like layer over GLFW: the viewer registers display,
 * reshape, keyboard, mouse, motion and idle callbacks as a GLUT program does,
 * and scripts inject events through the same entry points. Each callback gets the
 * `user` pointer the program registered with glw_set_callbacks (kept as the GLFW window's
 * user pointer), so the program's state travels by pointer, not in globals. Its names have their
 * own prefix (glw_, GLW_): the values are not GLUT's (GLW_DOWN is 1, GLUT_DOWN is 0),
 * so they must not pass for GLUT's, and the header can sit beside <GL/glut.h>. */
#ifndef COASTER_GLW_H
#define COASTER_GLW_H

/* Key codes: printable keys are their upper-case ASCII; the rest below. */
enum {
    GLW_KEY_ESCAPE = 256, GLW_KEY_ENTER, GLW_KEY_TAB, GLW_KEY_LEFT, GLW_KEY_RIGHT, GLW_KEY_UP,
    GLW_KEY_DOWN, GLW_KEY_PAGE_UP, GLW_KEY_PAGE_DOWN, GLW_KEY_F1, GLW_KEY_SHIFT, GLW_KEY_INSERT,
    GLW_KEY_DELETE, GLW_KEY_BACKSPACE
};
enum { GLW_MOD_SHIFT = 1, GLW_MOD_CTRL = 2, GLW_MOD_ALT = 4 };
enum { GLW_LEFT_BUTTON = 0, GLW_RIGHT_BUTTON = 1, GLW_MIDDLE_BUTTON = 2 };
enum { GLW_DOWN = 1, GLW_UP = 0 };

typedef struct glw_callbacks {
    void (*display)(void *user);
    void (*reshape)(void *user, int fb_w, int fb_h);
    void (*keyboard)(void *user, int key, int mods, int down);   /* down: 1 press/repeat, 0 release */
    void (*mouse)(void *user, int button, int state, int x, int y);
    void (*motion)(void *user, int x, int y);                   /* pointer moved (buttons held or not) */
    void (*look)(void *user, double dx, double dy);             /* relative motion while the cursor is captured */
    void (*idle)(void *user);                                   /* once per loop, before display */
} glw_callbacks;

/* Before glw_init: ask for a framebuffer of n samples a pixel (anti-aliasing; 1: none). A driver
 * without one gives a plain framebuffer. */
void glw_samples(int n);
/* prog names the program in the messages GLFW's later errors print on stderr. */
int glw_init(const char *prog, int w, int h, const char *title, int fullscreen, char *err, unsigned long errlen);
/* After glw_init: the callbacks, and the pointer each of them is given. */
void glw_set_callbacks(const glw_callbacks *cb, void *user);
void glw_main_loop(void);
void glw_leave_main_loop(void);
void glw_swap_buffers(void);
double glw_time(void);
/* Window coordinates to framebuffer pixels (high-DPI). */
void glw_to_framebuffer(double x, double y, float *fx, float *fy);
void glw_capture_cursor(int on);
int glw_cursor_captured(void);
void glw_toggle_fullscreen(void);
void glw_shutdown(void);
#endif
