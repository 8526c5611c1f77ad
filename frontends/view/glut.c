/* glut.c - see glut.h. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GLFW/glfw3.h>
#include "glut.h"

static GLFWwindow *win;
static glw_callbacks cbs;
static int running, captured, fullscreen, saved_x, saved_y, saved_w, saved_h;
static double last_cx, last_cy;
static int have_last;

static int map_key(int k)
{
    if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z) return 'A' + (k - GLFW_KEY_A);
    if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) return '0' + (k - GLFW_KEY_0);
    switch (k) {
    case GLFW_KEY_SPACE: return ' ';
    case GLFW_KEY_LEFT_BRACKET: return '[';
    case GLFW_KEY_RIGHT_BRACKET: return ']';
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: return '+';
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: return '-';
    case GLFW_KEY_ESCAPE: return GLW_KEY_ESCAPE;
    case GLFW_KEY_ENTER: return GLW_KEY_ENTER;
    case GLFW_KEY_TAB: return GLW_KEY_TAB;
    case GLFW_KEY_LEFT: return GLW_KEY_LEFT;
    case GLFW_KEY_RIGHT: return GLW_KEY_RIGHT;
    case GLFW_KEY_UP: return GLW_KEY_UP;
    case GLFW_KEY_DOWN: return GLW_KEY_DOWN;
    case GLFW_KEY_PAGE_UP: return GLW_KEY_PAGE_UP;
    case GLFW_KEY_PAGE_DOWN: return GLW_KEY_PAGE_DOWN;
    case GLFW_KEY_F1: return GLW_KEY_F1;
    case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT: return GLW_KEY_SHIFT;
    case GLFW_KEY_INSERT: return GLW_KEY_INSERT;
    case GLFW_KEY_DELETE: return GLW_KEY_DELETE;
    case GLFW_KEY_BACKSPACE: return GLW_KEY_BACKSPACE;
    }
    return -1;
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    int k = map_key(key), m = 0;
    (void)scancode;
    if (k < 0 || !cbs.keyboard) return;
    if (mods & GLFW_MOD_SHIFT) m |= GLW_MOD_SHIFT;
    if (mods & GLFW_MOD_CONTROL) m |= GLW_MOD_CTRL;
    if (mods & GLFW_MOD_ALT) m |= GLW_MOD_ALT;
    cbs.keyboard(glfwGetWindowUserPointer(w), k, m, action != GLFW_RELEASE);
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    double x, y;
    (void)mods;
    glfwGetCursorPos(w, &x, &y);
    if (cbs.mouse)
        cbs.mouse(glfwGetWindowUserPointer(w),
                  button == GLFW_MOUSE_BUTTON_RIGHT ? GLW_RIGHT_BUTTON : button == GLFW_MOUSE_BUTTON_MIDDLE ? GLW_MIDDLE_BUTTON : GLW_LEFT_BUTTON,
                  action == GLFW_PRESS ? GLW_DOWN : GLW_UP, (int)x, (int)y);
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    if (captured) {
        if (have_last && cbs.look) cbs.look(glfwGetWindowUserPointer(w), x - last_cx, y - last_cy);
        last_cx = x;
        last_cy = y;
        have_last = 1;
        return;
    }
    if (cbs.motion) cbs.motion(glfwGetWindowUserPointer(w), (int)x, (int)y);
}

static void on_resize(GLFWwindow *w, int fw, int fh)
{
    if (cbs.reshape) cbs.reshape(glfwGetWindowUserPointer(w), fw, fh);
}

static char last_error[256];
static int initialised;
static const char *prog_name = "glw"; /* the program's name in messages, given to glw_init */

/* Before the window exists, keep GLFW's reason for the one-line error; after, report it. */
static void on_error(int code, const char *msg)
{
    if (!initialised) snprintf(last_error, sizeof last_error, "%s", msg);
    else fprintf(stderr, "%s: GLFW error %d: %s\n", prog_name, code, msg);
}

static int samples_wanted;

void glw_samples(int n) { samples_wanted = n > 1 ? n : 0; }

int glw_init(const char *prog, int w, int h, const char *title, int fs, char *err, unsigned long errlen)
{
    GLFWmonitor *mon = NULL;
    if (prog) prog_name = prog;
    glfwSetErrorCallback(on_error);
    if (!glfwInit()) {
        snprintf(err, errlen, "cannot open a window: no display? (DISPLAY='%s'; GLFW: %s)",
                 getenv("DISPLAY") ? getenv("DISPLAY") : "", last_error);
        return -1;
    }
    /* a compatibility context: fixed-function calls fail in a core profile */
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, samples_wanted); /* a multisampled framebuffer, where the driver has one */
    if (fs) {
        const GLFWvidmode *mode;
        mon = glfwGetPrimaryMonitor();
        mode = mon ? glfwGetVideoMode(mon) : NULL;
        if (mode) { w = mode->width; h = mode->height; }
    }
    win = glfwCreateWindow(w, h, title, mon, NULL);
    if (!win) {
        snprintf(err, errlen, "cannot open a %dx%d OpenGL 2.1 compatibility window: %s", w, h, last_error);
        glfwTerminate();
        return -1;
    }
    fullscreen = mon != NULL;
    initialised = 1;
    glfwMakeContextCurrent(win);
    if (samples_wanted) glEnable(GL_MULTISAMPLE);
    glfwSwapInterval(1); /* vsync */
    glfwSetKeyCallback(win, on_key);
    glfwSetMouseButtonCallback(win, on_button);
    glfwSetCursorPosCallback(win, on_cursor);
    glfwSetFramebufferSizeCallback(win, on_resize);
    return 0;
}

/* The program's pointer rides on the window (GLFW's user pointer): each event callback
 * reads it back from the window it came from. */
void glw_set_callbacks(const glw_callbacks *cb, void *user)
{
    cbs = *cb;
    glfwSetWindowUserPointer(win, user);
}

void glw_main_loop(void)
{
    void *user = glfwGetWindowUserPointer(win);
    int fw, fh;
    running = 1;
    glfwGetFramebufferSize(win, &fw, &fh);
    if (cbs.reshape) cbs.reshape(user, fw, fh);
    while (running && !glfwWindowShouldClose(win)) {
        glfwPollEvents();
        if (cbs.idle) cbs.idle(user);
        if (!running) break;
        if (cbs.display) cbs.display(user);
    }
}

void glw_leave_main_loop(void) { running = 0; }
void glw_swap_buffers(void) { glfwSwapBuffers(win); }
double glw_time(void) { return glfwGetTime(); }

void glw_to_framebuffer(double x, double y, float *fx, float *fy)
{
    int ww, wh, fw, fh;
    glfwGetWindowSize(win, &ww, &wh);
    glfwGetFramebufferSize(win, &fw, &fh);
    *fx = (float)(x * (ww > 0 ? (double)fw / ww : 1.0));
    *fy = (float)(y * (wh > 0 ? (double)fh / wh : 1.0));
}

void glw_capture_cursor(int on)
{
    captured = on;
    have_last = 0;
    glfwSetInputMode(win, GLFW_CURSOR, on ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
}

int glw_cursor_captured(void) { return captured; }

void glw_toggle_fullscreen(void)
{
    GLFWmonitor *mon = glfwGetPrimaryMonitor();
    const GLFWvidmode *mode = mon ? glfwGetVideoMode(mon) : NULL;
    if (!fullscreen && mode) {
        glfwGetWindowPos(win, &saved_x, &saved_y);
        glfwGetWindowSize(win, &saved_w, &saved_h);
        glfwSetWindowMonitor(win, mon, 0, 0, mode->width, mode->height, mode->refreshRate);
        fullscreen = 1;
    } else if (fullscreen) {
        glfwSetWindowMonitor(win, NULL, saved_x, saved_y, saved_w > 0 ? saved_w : 1280, saved_h > 0 ? saved_h : 720, 0);
        fullscreen = 0;
    }
}


void glw_shutdown(void)
{
    if (win) glfwDestroyWindow(win);
    win = NULL;
    glfwTerminate();
}
