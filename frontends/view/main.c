/* coaster-view - the classic OpenGL 1.x viewer in a window (GLFW), structured as a GLUT program. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <GL/gl.h>
#include "camera.h"
#include "cli.h"
#include "edit.h"
#include "trackmem.h"
#include "glut.h"
#include "png_write.h"
#include "scene.h"
#include "script.h"
#include "guard.h"
#include "trackload.h"
#include "train.h"
#include "tracksave.h"
#include "vec.h"

#define MORPH_SECONDS 2.0f
#define PICK_RADIUS 15.0f
#ifndef CAM_FOVY_DEG
#define CAM_FOVY_DEG 60.0f /* the scene's vertical field of view */
#endif

static const char keys_text[] =
    "C cycle camera   1 2 3 free / follow / ride\n"
    "W A S D  fly (free camera), Q E down / up, Shift faster\n"
    "Tab or right button  capture the mouse to look around\n"
    "R new random track (morphs in)   T back to the start track, or to your edits\n"
    "O reload the track files (a bad file keeps the running track; asks first over edits)\n"
    "M cycle mode: physics, classic, constant   B bank: auto / none\n"
    "K show control points; click or [ ] to select, drag on the ground (Shift: up / down)\n"
    "  a handle's opposite mirrors it (C1); J breaks the joints for a kink, or mends them\n"
    "arrows move the selected point, PageUp / PageDown height\n"
    "N or Insert split the selected segment; Delete or Backspace remove it\n"
    "Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo (127 steps; a drag is one)\n"
    "Ctrl+S save the track (comments kept)   L the report's line strip\n"
    "Space pause   + - time scale   P screenshot\n"
    "I ride statistics and ratings   V train / teapot   G frame the whole track (free camera)\n"
    "U HUD: compact / full / off   F fullscreen   H this help   Esc quit";

/* Printed as an interactive window opens (not with --frames or --script): the main keys. */
static const char keys_line[] =
    "coaster-view: C camera, W A S D fly, R new track, K edit points, Space pause, H for help, Esc quit\n";

static const char usage_head[] =
    "Usage: coaster-view [OPTION]...\n"
    "Watch and edit the coaster in a window (OpenGL 1.x through GLFW).\n"
    "\n" CLI_TRACK_HELP
    "  --camera CAM          free | follow | ride (default follow)\n"
    "  --car train|teapot    a train of four cars (default) or the report's teapot (the V key swaps)\n"
    "  --no-scenery          no trees around the layout\n"
    "  --aa N                anti-aliasing: a framebuffer of N samples a pixel where the driver has\n"
    "                        one (1..16; default 1: off, as Mesa's software renderer pays for each)\n"
    "  --size WxH            window size (default 1280x720)\n"
    "  --fullscreen          start fullscreen\n"
    "  --save FILE           where Ctrl+S saves the track (default coaster-track.txt): the track files'\n"
    "                        text one after another, their comments and unchanged lines kept\n"
    "  --save-in-place       Ctrl+S writes each --track file back in place instead (those that changed)\n"
    "  --frames N            quit after N frames (scripts, tests)\n"
    "  --screenshot FILE     save the last frame as PNG\n"
    "  --script FILE         key and mouse events at given frames (see the man page)\n"
    "  --frame-dt S          advance S seconds per frame instead of the wall clock\n"
    "  --print-controls      print each control point's pixel on the first frame\n"
    "  --help, --version\n"
    "Outputs are checked before the window opens: one that cannot be created fails (exit 1), one that\n"
    "names an input (a track file, the script) or another output is refused (exit 2); --save may name a\n"
    "track file. Exit 0, 1 on a runtime failure (no window, an output not written), 2 on bad usage or\n"
    "input; on SIGHUP, SIGINT, SIGTERM, SIGQUIT, SIGPIPE (sent), SIGUSR1 or SIGALRM the temporaries go\n"
    "and it dies by that signal.\n"
    "\n"
    "Keys:\n";

typedef struct config {
    cli_track_opts track;
    cam_mode camera;
    int w, h, fullscreen;
    const char *save, *screenshot, *script;
    int save_given;             /* --save was given (else the default name, not checked for writing) */
    int save_in_place;          /* --save-in-place: Ctrl+S writes each track file back */
    long frames;
    double frame_dt;
    int print_controls;
    int teapot;                 /* --car teapot */
    int aa;                     /* --aa N: samples a pixel asked of the driver */
    int no_scenery;             /* --no-scenery: no trees */
} config;

/* The viewer's whole state. One instance, in static storage (its four tracks are ~900 KiB
 * each, the undo ring ~370 KiB), made in main and handed by pointer to every callback
 * (glw_set_callbacks' and the script's user pointer): no function but main names it. */
struct app {
    config c;
    coaster_track track, base;
    coaster_track target;       /* R's random track (the morph keeps its own copy), then tracksave's work track */
    coaster_track fresh;        /* O reads the files into this, and morphs in only if they were good */
    coaster_morph morph;
    void *morph_mem;            /* the morph's memory, sized for the larger track */
    coaster_ride ride;
    camera cam;
    scene sc;
    teapot pot;
    script scr;
    view v;
    coaster_ride_state st; /* this frame's state, from idle, drawn by display */
    int fb_w, fb_h;
    int paused, show_help, held[512];
    float time_scale, fps;
    char message[4400];
    double message_until, last, fps_t;
    long frame, fps_n;
    uint64_t next_seed;
    int seeded, base_seeded;    /* the running track (or the one morphing in) and a->base are random ones */
    uint64_t seed, base_seed;   /* ... with these seeds (an edit makes the track no seed's) */
    int dragging;
    edit ed;                    /* the edits: C1 mirror, drag constraint, insert, delete, undo ring */
    tracksave ts;               /* the track files' text, for Ctrl+S */
    char note[96];              /* the HUD's edit line */
    char shot[4096];
    coaster_meter meter;        /* what the ride met since the track, its bank or the mode last changed: the
                                   HUD's verdict, loads so far and margins, and the I key's statistics */
    int hud_layout;             /* U: HUD_COMPACT, HUD_FULL, HUD_OFF */
    int show_stats;
    int failed;                 /* a save or screenshot failed: the window still runs, the exit is 1 */
    int unsaved;                /* control points moved since the last save: T returns to them */
    double confirm_until;       /* O over unsaved edits asks to be pressed again before this */
    char status[256];           /* the HUD's standing line while nothing else is said */
    unsigned char *px;          /* the screenshots' pixels, grown as the framebuffer does */
    size_t px_cap;
};

static void say(struct app *a, const char *fmt, const char *arg)
{
    snprintf(a->message, sizeof a->message, fmt, arg);
    a->message_until = glw_time() + 4.0;
}

/* An output could not be written: said on stderr and the HUD, and the exit status is 1. */
static void output_failed(struct app *a, const char *err)
{
    fprintf(stderr, "coaster-view: %s\n", err);
    say(a, "%s", err);
    a->failed = 1;
}

/* Start the meter afresh from where the ride is (its state counted as the start). */
static void meter_restart(struct app *a)
{
    coaster_ride_state now;
    coaster_ride_query(&a->ride, &a->track, 0.0f, &now, NULL);
    coaster_meter_init(&a->meter, &a->track, NULL, NULL);
    coaster_meter_add(&a->meter, &now, 0.0);
}

/* The ride sim seconds on, half a tick at a time, so that the meter takes every tick's state
 * (cut so, the clock runs the same ticks as one feed of sim); returns the fraction of a tick left. */
static float ride_on(struct app *a, double sim)
{
    const double dt = coaster_ride_tick_seconds(&a->ride), half = 0.5 * dt;
    float alpha = 0.0f;
    coaster_ride_state s;
    do {
        const double piece = sim < half ? sim : half, t = coaster_ride_time(&a->ride);
        sim -= piece;
        coaster_ride_advance(&a->ride, &a->track, piece, &alpha, NULL);
        if (coaster_ride_time(&a->ride) == t) continue;
        coaster_ride_query(&a->ride, &a->track, 0.0f, &s, NULL);
        coaster_meter_add(&a->meter, &s, dt);
    } while (sim > 0);
    return alpha;
}

/* The track changed: redraw it, and start the meter afresh. */
static void track_edited(struct app *a)
{
    scene_track_changed(&a->sc);
    meter_restart(a);
}

/* Roll the running track for the ride now. A morph only brings control points, so the
 * tracks it morphs to need no bank of their own; a reload banks by a->c.track. */
static void rebank(struct app *a, coaster_bank mode)
{
    a->c.track.bank = mode;
    coaster_track_set_bank(&a->track, mode, &a->c.track.desc, NULL);
    track_edited(a);
}

/* The track was edited (or an edit undone): T now returns to this track, and the HUD says
 * whether it is unsaved. */
static void point_edited(struct app *a)
{
    track_edited(a);
    trackmem_assign_or_die(&a->base, &a->track);
    edit_mark_base(&a->ed);
    a->unsaved = !edit_is_saved(&a->ed, &a->track);
    a->seeded = a->base_seeded = 0;
}

/* Before an edit: a running morph stops where it stands, and that shape is a step of its own; a
 * drag under way ends (its step taken). */
static void edit_prepare(struct app *a)
{
    coaster_morph_stop(&a->morph);
    edit_morph_end(&a->ed, &a->track);
    if (a->dragging) edit_drag_end(&a->ed, &a->track);
    a->dragging = 0;
}

/* Ctrl+S: to --save (the track files' text one after another, kept where unchanged) or, with
 * --save-in-place, into each track file that changed. The files written are named on the HUD
 * and the terminal (stdout; stderr when an output is stdout). */
static void save_track(struct app *a)
{
    char err[4200], wrote[4096], line[4400];
    const signed char *origin = edit_origins(&a->ed, &a->track);
    int kept = 1, s, from_files = 0;
    for (s = 0; origin && s < a->track.count; s++) from_files |= origin[s] >= 0;
    if (a->c.save_in_place) {
        if (tracksave_write_each(&a->ts, &a->track, origin, &a->target, wrote, sizeof wrote, err, sizeof err) != 0) {
            output_failed(a, err);
            return;
        }
        if (wrote[0]) snprintf(line, sizeof line, "saved %s (in place)", wrote);
        else snprintf(line, sizeof line, "nothing to save: the track files hold the track");
    } else {
        if (tracksave_write_one(&a->ts, &a->track, origin, &a->target, a->c.save, &kept, err, sizeof err) != 0) {
            output_failed(a, err);
            return;
        }
        snprintf(line, sizeof line, "saved %s%s", cli_shown(a->c.save),
                 from_files && !kept ? " (whole: the track files' text could not be kept)" : "");
    }
    edit_mark_saved(&a->ed, &a->track);
    a->unsaved = 0;
    fprintf(!strcmp(a->c.save, "-") || (a->c.track.save_track && !strcmp(a->c.track.save_track, "-")) ? stderr : stdout,
            "coaster-view: %s\n", line);
    fflush(stdout);
    say(a, "%s", line);
}

/* The free camera overlooks the whole of `tr` (the track morphing in, or the running one: G). */
static void frame_track(struct app *a, const coaster_track *tr)
{
    camera_frame(&a->cam, tr, (float)a->fb_w / (float)(a->fb_h > 0 ? a->fb_h : 1));
}

/* The running track morphs into `to`: the track given room for the larger of the two, the morph
 * its memory. 0, or -1 (out of memory, or the library refused: nothing changed). */
static int morph_to(struct app *a, const coaster_track *to)
{
    int n = a->track.count > to->count ? a->track.count : to->count;
    size_t bytes = coaster_morph_bytes(n);
    void *mem = realloc(a->morph_mem, bytes);
    if (!mem || trackmem_grow(&a->track, n) != 0) return -1;
    a->morph_mem = mem;
    return coaster_morph_start(&a->morph, mem, bytes, &a->track, to, MORPH_SECONDS, NULL) == COASTER_OK ? 0 : -1;
}

/* R: the next seed's random track morphs in; the seed goes to stdout and the HUD, so that
 * --random SEED rides it again. */
static void random_track(struct app *a)
{
    char line[160];
    uint64_t seed = a->next_seed++;
    trackmem_init_or_die(&a->target, COASTER_RANDOM_SEGMENTS);
    if (coaster_track_random(&a->target, seed, NULL) != COASTER_OK ||
        morph_to(a, &a->target) != 0)
        return;
    edit_morph_start(&a->ed, NULL, a->target.count); /* no line of the files holds it */
    frame_track(a, &a->target);
    printf("coaster-view: random track seed %llu\n", (unsigned long long)seed);
    fflush(stdout);
    a->seeded = 1;
    a->seed = seed;
    snprintf(line, sizeof line, "random track seed %llu morphing in%s", (unsigned long long)seed,
             a->unsaved ? " (T brings your edits back)" : "");
    say(a, "%s", line);
}

static void select_step(struct app *a, int dir)
{
    int n = a->track.count * 3, k; /* each segment's points 0..2; point 3 is the next one's 0 */
    if (!a->sc.show_controls) a->sc.show_controls = 1;
    k = a->sc.sel_seg < 0 ? (dir > 0 ? -1 : 0) : a->sc.sel_seg * 3 + a->sc.sel_pt;
    k = ((k + dir) % n + n) % n;
    a->sc.sel_seg = k / 3;
    a->sc.sel_pt = k % 3;
}

/* The arrows and PageUp / PageDown: one step each. */
static void move_selected(struct app *a, coaster_vec3 d)
{
    coaster_vec3 p;
    coaster_status st;
    if (a->sc.sel_seg < 0 || a->sc.sel_seg >= a->track.count) return;
    edit_prepare(a);
    p = vec_add(a->track.cp[a->sc.sel_seg][a->sc.sel_pt], d);
    if (edit_move(&a->ed, &a->track, a->sc.sel_seg, a->sc.sel_pt, p, &st) != 0) { say(a, "%s", st.message); return; }
    edit_commit(&a->ed, &a->track);
    point_edited(a);
}

/* An edit of segment s is about to be made: 1 if s is selected (and edit_prepare has run: a
 * morph stopped, a drag ended), else 0 with the HUD saying how to select one. */
static int selection_or_say(struct app *a, int s)
{
    if (s < 0 || s >= a->track.count) {
        say(a, "%s", "select a point first (K, then click or [ ])");
        return 0;
    }
    edit_prepare(a);
    return 1;
}

/* N / Insert: the selected segment split at its middle, the new joint selected. */
static void insert_segment(struct app *a)
{
    coaster_status st;
    char line[96];
    int s = a->sc.sel_seg;
    if (!selection_or_say(a, s)) return;
    if (edit_insert(&a->ed, &a->track, s, &st) != 0) { say(a, "%s", st.message); return; }
    a->sc.sel_seg = s + 1;
    a->sc.sel_pt = 0;
    point_edited(a);
    snprintf(line, sizeof line, "segment %d split in two (%d segments)", s, a->track.count);
    say(a, "%s", line);
}

/* Delete / Backspace: the selected segment removed, the one before it spanning both (selected). */
static void delete_segment(struct app *a)
{
    coaster_status st;
    char line[96];
    int s = a->sc.sel_seg;
    if (!selection_or_say(a, s)) return;
    if (edit_delete(&a->ed, &a->track, s, &st) != 0) { say(a, "%s", st.message); return; }
    a->sc.sel_seg = s > 0 ? s - 1 : a->track.count - 1;
    a->sc.sel_pt = 0;
    point_edited(a);
    snprintf(line, sizeof line, "segment %d removed, its neighbours joined (%d segments)", s, a->track.count);
    say(a, "%s", line);
}

/* Ctrl+Z / Ctrl+Y, Ctrl+Shift+Z. */
static void undo_redo(struct app *a, int redo)
{
    char line[96];
    edit_prepare(a);
    if (!(redo ? edit_redo(&a->ed, &a->track) : edit_undo(&a->ed, &a->track))) {
        say(a, "%s", redo ? "nothing to redo" : "nothing to undo");
        return;
    }
    if (a->sc.sel_seg >= a->track.count) a->sc.sel_seg = a->track.count - 1;
    point_edited(a);
    snprintf(line, sizeof line, "%s (%d more to undo, %d to redo)", redo ? "redone" : "undone", edit_can_undo(&a->ed),
             edit_can_redo(&a->ed));
    say(a, "%s", line);
}

/* Camera-relative ground directions for the arrow keys. */
static void ground_axes(const struct app *a, coaster_vec3 *fwd, coaster_vec3 *right)
{
    coaster_vec3 h = vec_sub(a->v.target, a->v.eye);
    float l = vec_len_xz(h);
    *fwd = l < 1e-6f ? vec_make(0, 0, -1) : vec_make(h.x / l, 0, h.z / l);
    *right = vec_make(-fwd->z, 0, fwd->x);
}

static void screenshot(struct app *a, const char *path)
{
    char err[4200];
    size_t need = (size_t)a->fb_w * (size_t)a->fb_h * 4;
    if (need > a->px_cap) {
        free(a->px);
        a->px = malloc(need);
        a->px_cap = a->px ? need : 0;
        if (!a->px) { output_failed(a, "screenshot: out of memory"); return; }
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, a->fb_w, a->fb_h, GL_RGBA, GL_UNSIGNED_BYTE, a->px);
    if (png_write_rgba(path, a->px, a->fb_w, a->fb_h, 1, err, sizeof err) != 0) {
        output_failed(a, err);
        return;
    }
    say(a, "screenshot %s", path);
}

/* O: the track files read again morph in (a bad file keeps the running track); Ctrl+S keeps
 * their text from now on, and the undo steps before it keep their shapes. */
static void reload_files(struct app *a)
{
    char err[4200];
    if (a->unsaved && glw_time() > a->confirm_until) { /* the files would replace the edits */
        a->confirm_until = glw_time() + 4.0;
        say(a, "unsaved edits: O again reloads the files and drops them (Ctrl+S saves to %s)",
            a->c.save_in_place ? "the track files" : cli_shown(a->c.save));
        return;
    }
    if (trackload_load(&a->fresh, &a->c.track, err, sizeof err) != 0) {
        /* the running track stays; the reason goes to the HUD and the terminal */
        fprintf(stderr, "coaster-view: reload: %s\n", err);
        say(a, "reload failed: %s", err);
        return;
    }
    if (tracksave_load(&a->ts, &a->c.track, &a->fresh, &a->target, err, sizeof err) != 0)
        fprintf(stderr, "coaster-view: warning: %s: Ctrl+S writes the track whole\n", err);
    trackmem_assign_or_die(&a->base, &a->fresh);
    a->unsaved = 0;
    a->base_seeded = a->c.track.random;
    a->base_seed = a->c.track.seed;
    if (morph_to(a, &a->base) == 0) {
        edit_files_reread(&a->ed, a->c.track.random ? 0 : a->base.count);
        edit_mark_saved(&a->ed, &a->base);
        frame_track(a, &a->base);
        a->seeded = a->base_seeded;
        a->seed = a->base_seed;
        say(a, "reloaded the track%s", "");
    }
}

/* R T O: another track morphs in; M B: the ride's mode and the track's bank. */
static void track_key(struct app *a, int key)
{
    switch (key) {
    case 'R': random_track(a); return;
    case 'T':
        if (morph_to(a, &a->base) == 0) {
            edit_morph_start(&a->ed, edit_base_origins(&a->ed), a->base.count);
            a->seeded = a->base_seeded;
            a->seed = a->base_seed;
            say(a, "back to %s", a->unsaved ? "your edited track (unsaved)" : "the start track");
        }
        return;
    case 'O': reload_files(a); return;
    case 'M': {
        coaster_mode m = coaster_ride_mode(&a->ride) == COASTER_MODE_PHYSICS ? COASTER_MODE_CLASSIC
                         : coaster_ride_mode(&a->ride) == COASTER_MODE_CLASSIC ? COASTER_MODE_CONSTANT : COASTER_MODE_PHYSICS;
        coaster_ride_set_mode(&a->ride, &a->track, m, NULL);
        a->c.track.desc.mode = m;
        rebank(a, a->c.track.bank); /* auto-bank follows the ride's speed (constant mode: --speed); restarts the envelope */
        say(a, "mode %s", coaster_mode_name(m));
        return;
    }
    case 'B':
        rebank(a, a->c.track.bank == COASTER_BANK_AUTO ? COASTER_BANK_NONE : COASTER_BANK_AUTO);
        say(a, "bank %s", coaster_bank_name(a->c.track.bank));
        return;
    }
}

/* The editor's keys: Ctrl+S, Ctrl+Z, Ctrl+Y (Ctrl+Shift+Z), J, N or Insert, Delete or Backspace. */
static int edit_key(struct app *a, int key, int mods)
{
    if (mods & GLW_MOD_CTRL) {
        if (key == 'S') save_track(a);
        else if (key == 'Z' || key == 'Y') undo_redo(a, key == 'Y' || (mods & GLW_MOD_SHIFT));
        return key == 'S' || key == 'Z' || key == 'Y';
    }
    switch (key) {
    case 'J':
        a->ed.broken = !a->ed.broken;
        say(a, "%s", a->ed.broken ? "joints broken: a handle moves alone (a kink); J mends them"
                                  : "joints C1: a handle's opposite mirrors it");
        return 1;
    case 'N': case GLW_KEY_INSERT: insert_segment(a); return 1;
    case GLW_KEY_DELETE: case GLW_KEY_BACKSPACE: delete_segment(a); return 1;
    }
    return 0;
}

/* The train (1) or the report's teapot (0); the cameras take its size. */
static void set_car(struct app *a, int train)
{
    a->sc.train = train;
    if (train) camera_seat(&a->cam, TRAIN_EYE_AHEAD, TRAIN_EYE_UP, TRAIN_LENGTH);
    else camera_seat(&a->cam, CAM_TEAPOT_AHEAD, CAM_TEAPOT_UP, 0.0f);
}

static void keyboard(void *user, int key, int mods, int down)
{
    struct app *a = user;
    coaster_vec3 f, r, d = {0, 0, 0};
    if (key >= 0 && key < 512) a->held[key] = down;
    if (!down || edit_key(a, key, mods)) return;
    switch (key) {
    case GLW_KEY_ESCAPE: glw_leave_main_loop(); return;
    case 'C': a->cam.mode = (cam_mode)((a->cam.mode + 1) % CAM_COUNT); return;
    case '1': a->cam.mode = CAM_FREE; return;
    case '2': a->cam.mode = CAM_FOLLOW; return;
    case '3': a->cam.mode = CAM_RIDE; return;
    case GLW_KEY_TAB: glw_capture_cursor(!glw_cursor_captured()); return;
    case 'R': case 'T': case 'O': case 'M': case 'B': track_key(a, key); return;
    case 'K':
        a->sc.show_controls = !a->sc.show_controls;
        if (!a->sc.show_controls) a->sc.sel_seg = a->sc.sel_pt = -1;
        return;
    case '[': select_step(a, -1); return;
    case ']': select_step(a, 1); return;
    case 'L': a->sc.show_curve = !a->sc.show_curve; return;
    case ' ': a->paused = !a->paused; return;
    case '+': if (a->time_scale < 16) a->time_scale *= 2; return;
    case '-': if (a->time_scale > 1.0f / 16) a->time_scale /= 2; return;
    case 'H': case GLW_KEY_F1: a->show_help = !a->show_help; return;
    case 'I': a->show_stats = !a->show_stats; return;
    case 'U': a->hud_layout = (a->hud_layout + 1) % HUD_LAYOUTS; return;
    case 'V': set_car(a, !a->sc.train); return;
    case 'G': frame_track(a, &a->track); return;
    case 'F': glw_toggle_fullscreen(); return;
    case 'P': {
        char name[64];
        time_t now = time(NULL);
        strftime(name, sizeof name, "coaster-%Y%m%d-%H%M%S.png", localtime(&now));
        snprintf(a->shot, sizeof a->shot, "%s", name); /* taken after this frame is drawn */
        return;
    }
    }
    ground_axes(a, &f, &r);
    switch (key) {
    case GLW_KEY_LEFT: d.x = -r.x * 0.5f; d.z = -r.z * 0.5f; break;
    case GLW_KEY_RIGHT: d.x = r.x * 0.5f; d.z = r.z * 0.5f; break;
    case GLW_KEY_UP: d.x = f.x * 0.5f; d.z = f.z * 0.5f; break;
    case GLW_KEY_DOWN: d.x = -f.x * 0.5f; d.z = -f.z * 0.5f; break;
    case GLW_KEY_PAGE_UP: d.y = 0.5f; break;
    case GLW_KEY_PAGE_DOWN: d.y = -0.5f; break;
    default: return;
    }
    move_selected(a, d);
}

static int pick(struct app *a, float x, float y)
{
    int s, i, best_s = -1, best_i = -1;
    float best = PICK_RADIUS * PICK_RADIUS;
    for (s = 0; s < a->track.count; s++)
        for (i = 0; i < 3; i++) {
            float px, py, d;
            if (!scene_project(&a->sc, a->track.cp[s][i], &px, &py)) continue;
            d = (px - x) * (px - x) + (py - y) * (py - y);
            if (d < best) { best = d; best_s = s; best_i = i; }
        }
    if (best_s < 0) return 0;
    a->sc.sel_seg = best_s;
    a->sc.sel_pt = best_i;
    return 1;
}

/* The ray from the eye through framebuffer pixel (x, y) of the last frame's view, with the view's
 * axes as the scene builds them (scene.c: forward, right, up; CAM_FOVY_DEG high). */
static coaster_vec3 cursor_ray(const struct app *a, float x, float y)
{
    const float w = (float)(a->fb_w > 0 ? a->fb_w : 1), h = (float)(a->fb_h > 0 ? a->fb_h : 1);
    const float t = tanf(CAM_FOVY_DEG * 0.5f * 3.14159265f / 180.0f);
    coaster_vec3 f = vec_unit(vec_sub(a->v.target, a->v.eye)), r = vec_unit(vec_cross(f, a->v.up)), u = vec_cross(r, f);
    return vec_add(f, vec_add(vec_scale(r, (2.0f * x / w - 1.0f) * t * w / h), vec_scale(u, (1.0f - 2.0f * y / h) * t)));
}

static void mouse(void *user, int button, int state, int x, int y)
{
    struct app *a = user;
    float fx, fy;
    glw_to_framebuffer(x, y, &fx, &fy);
    if (button == GLW_RIGHT_BUTTON && state == GLW_DOWN) {
        glw_capture_cursor(!glw_cursor_captured());
        return;
    }
    if (button != GLW_LEFT_BUTTON) return;
    if (state == GLW_UP) {
        if (a->dragging) edit_drag_end(&a->ed, &a->track); /* press to release: one undo step */
        a->dragging = 0;
        return;
    }
    if (a->sc.show_controls && pick(a, fx, fy)) {
        edit_prepare(a);
        a->dragging = 1;
        edit_drag_begin(&a->ed, a->track.cp[a->sc.sel_seg][a->sc.sel_pt], a->v.eye, cursor_ray(a, fx, fy),
                        a->held[GLW_KEY_SHIFT]);
    }
}

/* A drag keeps the point under the cursor on the ground plane through it, or with Shift held on
 * the upright plane facing the view, moving it up and down only. */
static void motion(void *user, int x, int y)
{
    struct app *a = user;
    float fx, fy;
    coaster_vec3 at, to;
    coaster_status st;
    if (!a->dragging || a->sc.sel_seg < 0 || a->sc.sel_seg >= a->track.count) return;
    glw_to_framebuffer(x, y, &fx, &fy);
    at = a->track.cp[a->sc.sel_seg][a->sc.sel_pt];
    if (!edit_drag_to(&a->ed, at, a->v.eye, cursor_ray(a, fx, fy), a->held[GLW_KEY_SHIFT], &to) ||
        !memcmp(&to, &at, sizeof to))
        return;
    if (edit_move(&a->ed, &a->track, a->sc.sel_seg, a->sc.sel_pt, to, &st) == 0) point_edited(a);
    else say(a, "%s", st.message);
}

static void look(void *user, double dx, double dy)
{
    struct app *a = user;
    if (a->cam.mode != CAM_FREE) return;
    camera_look(&a->cam, (float)dx * 0.003f, (float)-dy * 0.003f);
}

static void reshape(void *user, int w, int h)
{
    struct app *a = user;
    a->fb_w = w > 0 ? w : 1;
    a->fb_h = h > 0 ? h : 1;
}

static void fly(struct app *a, float dt)
{
    float sp = (a->held[GLW_KEY_SHIFT] ? 60.0f : 20.0f) * dt, fw = 0, rt = 0, up = 0;
    if (a->cam.mode != CAM_FREE) return;
    if (a->held['W']) fw += sp;
    if (a->held['S']) fw -= sp;
    if (a->held['D']) rt += sp;
    if (a->held['A']) rt -= sp;
    if (a->held['E']) up += sp;
    if (a->held['Q']) up -= sp;
    if (fw != 0 || rt != 0 || up != 0) camera_move(&a->cam, fw, rt, up);
}

static void idle(void *user)
{
    struct app *a = user;
    double now = glw_time(), dt = a->c.frame_dt > 0 ? a->c.frame_dt : now - a->last;
    float sim;
    a->last = now;
    if (dt > 0.25) dt = 0.25; /* after a stall, do not jump */
    if (dt < 0) dt = 0;
    a->frame++;
    script_run(&a->scr, a->frame);
    fly(a, (float)dt);
    sim = a->paused ? 0.0f : (float)dt * a->time_scale;
    if (coaster_morph_active(&a->morph) && sim > 0) {
        int done = 0;
        if (coaster_morph_advance(&a->morph, &a->track, sim, &done, NULL) == COASTER_OK) track_edited(a);
        if (done) edit_morph_end(&a->ed, &a->track); /* landed: one undo step */
    }
    a->fps_n++;
    if (now - a->fps_t >= 0.5) {
        a->fps = (float)(a->fps_n / (now - a->fps_t));
        a->fps_t = now;
        a->fps_n = 0;
    }
    {
        float alpha = ride_on(a, sim);
        coaster_ride_query(&a->ride, &a->track, alpha, &a->st, NULL);
        camera_update(&a->cam, &a->st, (float)dt);
        scene_history(&a->sc, &a->st);
    }
}

static void display(void *user)
{
    struct app *a = user;
    const coaster_ride_state *st = &a->st;
    hud_info hud;
    coaster_valley valley;
    coaster_meter_report met;
    camera_view(&a->cam, st, &a->v);
    memset(&hud, 0, sizeof hud);
    hud.camera = camera_name(a->cam.mode);
    hud.bank = coaster_bank_name(coaster_track_bank(&a->track));
    hud.layout = a->hud_layout;
    hud.meter = coaster_meter_read(&a->meter, &met, NULL) == COASTER_OK ? &met : NULL;
    hud.fps = a->fps;
    hud.paused = a->paused;
    hud.time_scale = a->time_scale;
    hud.help = a->show_help ? keys_text : NULL;
    hud.seeded = a->seeded;
    hud.limits = a->c.track.limits;
    hud.stats = a->show_stats;
    hud.seed = (unsigned long long)a->seed;
    if (coaster_ride_valley(&a->ride, &valley)) hud.valley = &valley;
    hud.classic = coaster_ride_classic_rule(&a->ride);
    hud.message = glw_time() < a->message_until || a->c.frame_dt > 0 ? a->message : NULL;
    if (!hud.message && a->unsaved) { /* until saved, the HUD keeps saying so */
        if (a->c.save_in_place) snprintf(a->status, sizeof a->status, "unsaved edits (Ctrl+S writes the track files back)");
        else snprintf(a->status, sizeof a->status, "unsaved edits (Ctrl+S saves to %s)", cli_shown(a->c.save));
        hud.message = a->status;
    }
    if (a->sc.show_controls || a->ed.broken) { /* the edit mode, while editing or while it kinks */
        snprintf(a->note, sizeof a->note, "edit: %s joints (J)  undo %d  redo %d", a->ed.broken ? "BROKEN" : "C1",
                 edit_can_undo(&a->ed), edit_can_redo(&a->ed));
        hud.note = a->note;
    }
    scene_draw(&a->sc, &a->track, st, &a->v, a->fb_w, a->fb_h, &hud);
    if (a->c.print_controls && a->frame == 1) {
        int s, i;
        for (s = 0; s < a->track.count; s++)
            for (i = 0; i < 3; i++) {
                float x, y;
                if (scene_project(&a->sc, a->track.cp[s][i], &x, &y)) printf("control %d %d %.1f %.1f\n", s, i, x, y);
            }
        fflush(stdout);
    }
    if (a->shot[0]) { screenshot(a, a->shot); a->shot[0] = '\0'; }
    if (a->c.frames > 0 && a->frame >= a->c.frames) {
        if (a->c.screenshot) screenshot(a, a->c.screenshot);
        glw_leave_main_loop();
    }
    glw_swap_buffers();
}

/* Script actions reach the program through the same callbacks as the window's events. */
static void script_shot(void *user, const char *path)
{
    struct app *a = user;
    snprintf(a->shot, sizeof a->shot, "%s", path);
}
static void script_quit(void *user) { (void)user; glw_leave_main_loop(); }

#ifdef __GNUC__
__attribute__((noreturn))
#endif
static void help(void)
{
    static char text[sizeof usage_head + sizeof keys_text + 1];
    snprintf(text, sizeof text, "%s%s\n", usage_head, keys_text);
    cli_print_exit(text);
}

/* A script's screenshot is an output like --screenshot: a PNG name, not an input nor another output. */
static void check_script_shot_or_die(const config *c, const char *path, int line)
{
    char flag[4300];
    snprintf(flag, sizeof flag, "%s:%d: screenshot", cli_shown(c->script), line);
    cli_png_name(flag, path);
    guard_output_or_die(flag, path, &c->track);
    guard_distinct_or_die(flag, path, "--screenshot", c->screenshot);
    guard_distinct_or_die(flag, path, "--save", c->save_given ? c->save : NULL);
    guard_distinct_or_die(flag, path, "--save-track", c->track.save_track);
}

/* Before the window: every output can be written and names no input (the track files, the
 * script, the teapot) nor another output. --save may name a track file (that is how an edited
 * track is kept); the default --save is only checked against the inputs. */
static void check_outputs_or_die(const config *c, const script *scr)
{
    const char *shot, *save = c->save_given ? c->save : NULL; /* the default name is no output asked for */
    int i, line;
    guard_input("the script", c->script);
    guard_input("the teapot", trackload_data_path("teapot.bpt"));
    guard_output_or_die("--screenshot", c->screenshot, &c->track);
    guard_output_or_die("--save-track", c->track.save_track, &c->track);
    if (c->save_given) guard_output_or_die("--save", c->save, NULL);
    else guard_not_input_or_die("--save", c->save, NULL);
    for (i = 0; c->save_in_place && i < c->track.ntracks; i++) { /* written back: each writable, and once */
        int j;
        guard_output_or_die("--save-in-place", c->track.tracks[i], NULL);
        for (j = 0; j < i; j++) guard_distinct_or_die("--save-in-place: --track", c->track.tracks[j], "--track", c->track.tracks[i]);
    }
    guard_distinct_or_die("--screenshot", c->screenshot, "--save-track", c->track.save_track);
    guard_distinct_or_die("--screenshot", c->screenshot, "--save", save);
    guard_distinct_or_die("--save-track", c->track.save_track, "--save", save);
    for (i = 0; (shot = script_shot_file(scr, i, &line)) != NULL; i++) check_script_shot_or_die(c, shot, line);
}

enum { O_CAMERA = 4000, O_SIZE, O_FULL, O_SAVE, O_INPLACE, O_FRAMES, O_SHOT, O_SCRIPT, O_DT, O_PRINT, O_HELP, O_VERSION,
       O_CAR, O_AA, O_NOSCENERY };

static void parse_args(config *c, int argc, char **argv)
{
    static const struct option opts[] = {
        CLI_TRACK_LONGOPTS,
        {"camera", required_argument, 0, O_CAMERA}, {"size", required_argument, 0, O_SIZE},
        {"fullscreen", no_argument, 0, O_FULL},     {"save", required_argument, 0, O_SAVE},
        {"frames", required_argument, 0, O_FRAMES}, {"screenshot", required_argument, 0, O_SHOT},
        {"script", required_argument, 0, O_SCRIPT}, {"frame-dt", required_argument, 0, O_DT},
        {"print-controls", no_argument, 0, O_PRINT}, {"help", no_argument, 0, O_HELP},
        {"save-in-place", no_argument, 0, O_INPLACE}, {"version", no_argument, 0, O_VERSION},
        {"car", required_argument, 0, O_CAR},       {"aa", required_argument, 0, O_AA},
        {"no-scenery", no_argument, 0, O_NOSCENERY},
        {0, 0, 0, 0},
    };
    int opt;
    memset(c, 0, sizeof *c);
    c->camera = CAM_FOLLOW;
    c->w = 1280;
    c->h = 720;
    c->save = "coaster-track.txt";
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
        if (cli_track_option(&c->track, opt, optarg)) continue;
        switch (opt) {
        case O_CAMERA:
            if (camera_parse(optarg, &c->camera) != 0) cli_die(EXIT_USAGE, "--camera: '%s' is not free, follow or ride", optarg);
            break;
        case O_SIZE: cli_size("--size", optarg, 16384, 16384, &c->w, &c->h); break;
        case O_FULL: c->fullscreen = 1; break;
        case O_SAVE: c->save = optarg; c->save_given = 1; break;
        case O_INPLACE: c->save_in_place = 1; break;
        case O_FRAMES: c->frames = cli_long("--frames", optarg, 1, 100000000L); break;
        case O_SHOT: c->screenshot = optarg; cli_png_name("--screenshot", optarg); break;
        case O_SCRIPT: c->script = optarg; break;
        case O_DT: c->frame_dt = cli_double("--frame-dt", optarg, 1e-4, 1.0); break;
        case O_PRINT: c->print_controls = 1; break;
        case O_CAR: c->teapot = !train_or_die("--car", optarg); break;
        case O_AA: c->aa = (int)cli_long("--aa", optarg, 1, 16); break;
        case O_NOSCENERY: c->no_scenery = 1; break;
        case 'h':
        case O_HELP: help();
        case O_VERSION: {
            char v[128];
            snprintf(v, sizeof v, "coaster-view %s (libcoaster %s, GLFW, OpenGL 1.x)\n", COASTER_VERSION, coaster_version());
            cli_print_exit(v);
        }
        default: cli_bad_option(opt, argv, opts);
        }
    }
    cli_check_rest(&c->track, argc, argv);
    if (c->screenshot && !c->frames) cli_die(EXIT_USAGE, "--screenshot needs --frames N (the last frame is saved)");
    if (c->save_in_place && c->save_given) cli_die(EXIT_USAGE, "--save-in-place and --save: Ctrl+S writes one or the other");
    if (c->save_in_place && !c->track.ntracks)
        cli_die(EXIT_USAGE, "--save-in-place writes the --track files back: name them (not --random, not the default track)");
}

/* Everything before the window: the track and the script read, the outputs checked, the ride,
 * cameras and scene set up. */
static void setup(struct app *a, int argc, char **argv)
{
    char err[4200];
    int rc;
    script_hooks hooks;
    parse_args(&a->c, argc, argv);
    rc = trackload_load(&a->base, &a->c.track, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
    if (tracksave_load(&a->ts, &a->c.track, &a->base, &a->target, err, sizeof err) != 0) {
        if (a->c.save_in_place) cli_die(EXIT_USAGE, "--save-in-place: %s", err);
        fprintf(stderr, "coaster-view: warning: %s: Ctrl+S writes the track whole\n", err);
    }
    hooks.key = keyboard;
    hooks.mouse = mouse;
    hooks.motion = motion;
    hooks.screenshot = script_shot;
    hooks.quit = script_quit;
    hooks.user = a;
    if (a->c.script && script_load(&a->scr, a->c.script, &hooks, err, sizeof err) != 0) cli_die(EXIT_USAGE, "%s", err);
    check_outputs_or_die(&a->c, &a->scr);
    trackload_save_or_die(&a->base, &a->c.track);
    trackmem_assign_or_die(&a->track, &a->base);
    edit_init(&a->ed, &a->track, !a->c.track.random);
    if (teapot_load(&a->pot, trackload_data_path("teapot.bpt"), err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    coaster_ride_init(&a->ride, &a->track, &a->c.track.desc, NULL);
    meter_restart(a);
    a->next_seed = a->c.track.random ? a->c.track.seed + 1 : 1;
    a->seeded = a->base_seeded = a->c.track.random;
    a->seed = a->base_seed = a->c.track.seed;
    a->time_scale = 1;
    camera_init(&a->cam, a->c.camera, &a->track);
    scene_init(&a->sc, &a->pot);
    set_car(a, !a->c.teapot);
    a->sc.no_scenery = a->c.no_scenery;
}

int main(int argc, char **argv)
{
    static struct app the_app; /* named here only: every function below main is handed a pointer */
    struct app *a = &the_app;
    char err[4200];
    glw_callbacks cb;
    cli_prog = "coaster-view";
    guard_signals_start(0); /* before GLFW and Mesa start threads */
    setup(a, argc, argv);
    glw_samples(a->c.aa);
    if (glw_init(cli_prog, a->c.w, a->c.h, "coaster", a->c.fullscreen, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    memset(&cb, 0, sizeof cb);
    cb.display = display;
    cb.reshape = reshape;
    cb.keyboard = keyboard;
    cb.mouse = mouse;
    cb.motion = motion;
    cb.look = look;
    cb.idle = idle;
    glw_set_callbacks(&cb, a);
    if (!a->c.frames && !a->c.script) { /* a window for a person, not a batch or scripted run */
        fputs(keys_line, stdout);
        fflush(stdout);
    }
    a->last = a->fps_t = glw_time();
    glw_main_loop();
    scene_free(&a->sc);
    glw_shutdown();
    free(a->px);
    tracksave_free(&a->ts);
    return a->failed ? EXIT_RUNTIME : 0;
}
