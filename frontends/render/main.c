/* coaster-render - the scene offscreen through OSMesa, to PNG, or to a video through ffmpeg. */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <GL/osmesa.h>
#include "camera.h"
#include "cli.h"
#include "guard.h"
#include "outfile.h"
#include "png_write.h"
#include "scene.h"
#include "supports.h"
#include "trackload.h"
#include "train.h"
#include "vec.h"

#define MAX_SIDE 16384
/* Anti-aliasing passes by default: none, as each pass costs a frame on Mesa's software renderer
 * (2 passes 2.4x, 4 passes 3.9x the frame time at 1280x720 here: make bench prints it), past the
 * 2x a default may cost. */
#define AA_DEFAULT 1
#define AA_DEFAULT_TEXT "1, off"

typedef struct config {
    cli_track_opts track;
    cam_mode camera;
    double time;
    int w, h;
    const char *out;
    int out_given;
    const char *video;  /* --video FILE.mp4 | FILE.webm: the frames through ffmpeg, not PNG */
    int webm;
    long frames;
    double fps;
    int print_car;
    int print_supports;
    int hud;            /* --hud: HUD_COMPACT, HUD_FULL, HUD_OFF (--no-hud) */
    int print_hud;      /* --print-hud: the HUD's text lines on stdout */
    int stats;          /* --stats: the HUD's statistics and ratings panel */
    int immediate;
    int show_curve, show_controls;
    int teapot;         /* --car teapot: the report's car instead of the train */
    int aa;             /* --aa N: jittered passes into the accumulation buffer (1: none) */
    int no_scenery;     /* --no-scenery: no trees */
    long bench;
} config;

static const char usage_text[] =
    "Usage: coaster-render [OPTION]...\n"
    "Draw the coaster scene offscreen (OpenGL 1.x through OSMesa) to PNG, or to a video through ffmpeg.\n"
    "\n" CLI_TRACK_HELP
    "  --camera CAM          free | follow | ride (default follow)\n"
    "  --aa N                anti-aliasing: N jittered passes averaged in the accumulation buffer\n"
    "                        (1..16; default " AA_DEFAULT_TEXT "; 1 turns it off)\n"
    "  --no-scenery          no trees around the layout\n"
    "  --car train|teapot    a train of four cars (default; the ride camera in the front seat) or the\n"
    "                        report's teapot\n"
    "  --time S              ride S seconds, then draw (default 10)\n"
    "  --size WxH            image size (default 1280x720)\n"
    "  --out FILE.png        output (default coaster.png); with --frames, one %d field (frame%04d.png);\n"
    "                        a numbered output's directory is made if missing (frames/ of frames/%04d.png)\n"
    "  --video FILE.mp4      the frames as one video instead (.mp4: H.264, even sizes only; .webm: VP9),\n"
    "                        piped to ffmpeg, which must be installed; the file is put in place only\n"
    "                        when ffmpeg succeeds\n"
    "  --frames N            a numbered sequence (or video) of N frames, 1/fps apart (default 1)\n"
    "  --fps F               sequence frame rate (default 30); a sequence of over a second's work says\n"
    "                        its progress on stderr (frame n of N, the time left)\n"
    "  --curve               also draw the report's line strip of the 1000-step table\n"
    "  --controls            show the control polygon and points\n"
    "  --hud MODE            compact (default), full or off (--no-hud)\n"
    "  --print-hud           print each frame's HUD text on stdout\n"
    "  --stats               the HUD's statistics and ratings panel (bottom left): the ride from\n"
    "                        its start to the frame, as coaster-ride's summary says them\n"
    "  --print-car           print the car's pixel position in each frame (for scripts): frame N time S\n"
    "                        car X Y front, or car 0.0 0.0 behind when it is behind the eye\n"
    "  --print-supports      print the track's posts, one a line (x z y_top y_ground distance\n"
    "                        arm_x arm_z, metres), and exit without drawing\n"
    "  --immediate           draw as the report did, every vertex every frame (benchmark)\n"
    "  --bench N             draw N frames without writing them and print the frame rate\n"
    "  --help, --version\n";
/* (two strings: C99 compilers need not take one over 4095 bytes) */
static const char usage_more[] =
    "\n"
    "Examples:\n"
    "  coaster-render --camera ride --time 16 --out drop.png\n"
    "  coaster-render --frames 300 --fps 30 --video ride.mp4\n"
    "  coaster-render --frames 300 --fps 30 --out frames/%04d.png\n"
    "\n"
    "Exit status: 0 done, 1 runtime failure (cannot write, no OSMesa, no ffmpeg or it failed), 2 bad usage or\n"
    "input; on SIGHUP, SIGINT, SIGTERM, SIGQUIT, SIGPIPE (sent), SIGUSR1 or SIGALRM it removes its temporaries\n"
    "(and ends ffmpeg) and dies by that signal.\n";

/* The output name's %d-style fields (%d, %5d, %05d): a sequence needs exactly one. -1 if a %
 * starts anything else, -2 if a width is over 255 (no file name is longer). */
static int count_fields(const char *p)
{
    int n = 0;
    for (; *p; p++) {
        long width = 0;
        if (*p != '%') continue;
        if (p[1] == '%') { p++; continue; }
        for (p++; *p >= '0' && *p <= '9'; p++)
            if ((width = width * 10 + (*p - '0')) > 255) return -2;
        if (*p != 'd') return -1;
        n++;
    }
    return n;
}

/* 1 if the name ends in ext (".mp4"), in any case. */
static int ends_with(const char *name, const char *ext)
{
    size_t n = strlen(name), k = strlen(ext), i;
    if (n <= k || name[n - k - 1] == '/') return 0;
    for (i = 0; i < k; i++) {
        char ch = name[n - k + i];
        if ((ch >= 'A' && ch <= 'Z' ? ch + 32 : ch) != ext[i]) return 0;
    }
    return 1;
}

/* --out is PNG: another image format's ending, or a video's, is refused (exit 2). */
static void out_name(const char *path)
{
    if (ends_with(path, ".mp4") || ends_with(path, ".webm"))
        cli_die(EXIT_USAGE, "--out %s: --out writes PNG; --video %s writes a video", cli_shown(path), cli_shown(path));
    cli_png_name("--out", path);
}

/* What --video writes, by its name's ending: 0 .mp4, 1 .webm; any other exits 2. */
static int video_kind(const char *path)
{
    if (ends_with(path, ".mp4")) return 0;
    if (ends_with(path, ".webm")) return 1;
    cli_die(EXIT_USAGE, "--video %s: give the name a .mp4 (H.264) or .webm (VP9) ending", cli_shown(path));
}

/* --video takes the place of --out; H.264 in 4:2:0 (what players play) halves the chroma both
 * ways, so an .mp4 needs even sides. */
static void video_args_or_die(const config *c)
{
    if (c->out_given) cli_die(EXIT_USAGE, "--out and --video: one output at a time");
    if (!c->webm && (c->w % 2 || c->h % 2))
        cli_die(EXIT_USAGE, "--size %dx%d: an .mp4 (H.264, 4:2:0) needs an even width and height", c->w, c->h);
}

enum { O_CAMERA = 3000, O_TIME, O_SIZE, O_OUT, O_FRAMES, O_FPS, O_PRINT, O_NOHUD, O_HUD, O_PRINT_HUD, O_STATS, O_IMM, O_CURVE, O_CONTROLS,
       O_HELP, O_VERSION, O_BENCH, O_SUPPORTS, O_VIDEO, O_CAR, O_AA, O_NOSCENERY };

#ifdef __GNUC__
__attribute__((noreturn))
#endif
static void help(void)
{
    static char text[sizeof usage_text + sizeof usage_more];
    snprintf(text, sizeof text, "%s%s", usage_text, usage_more);
    cli_print_exit(text);
}

static void defaults(config *c)
{
    memset(c, 0, sizeof *c);
    c->camera = CAM_FOLLOW;
    c->time = 10;
    c->w = 1280;
    c->h = 720;
    c->out = "coaster.png";
    c->frames = 1;
    c->fps = 30;
    c->aa = AA_DEFAULT;
}

/* --out's %d fields: one for a sequence, none for a single picture. */
static void out_fields_or_die(const config *c)
{
    int fields = count_fields(c->out);
    if (fields == -2) cli_die(EXIT_USAGE, "--out: '%s' has a %%d field wider than 255", c->out);
    if (fields < 0) cli_die(EXIT_USAGE, "--out: '%s' has a %% field other than %%d", c->out);
    if (c->frames > 1 && fields != 1) cli_die(EXIT_USAGE, "--out: '%s' needs one %%d field for --frames %ld", c->out, c->frames);
    if (c->frames == 1 && fields > 1) cli_die(EXIT_USAGE, "--out: '%s' has more than one %%d field", c->out);
}

/* The picture's look: the car, anti-aliasing, the scenery. 1 if opt was one of them. */
static int look_option(config *c, int opt)
{
    switch (opt) {
    case O_CAR: c->teapot = !train_or_die("--car", optarg); return 1;
    case O_AA: c->aa = (int)cli_long("--aa", optarg, 1, 16); return 1;
    case O_NOSCENERY: c->no_scenery = 1; return 1;
    default: return 0;
    }
}

static void parse_args(config *c, int argc, char **argv)
{
    static const struct option opts[] = {
        CLI_TRACK_LONGOPTS,
        {"camera", required_argument, 0, O_CAMERA}, {"time", required_argument, 0, O_TIME},
        {"size", required_argument, 0, O_SIZE},     {"out", required_argument, 0, O_OUT},
        {"frames", required_argument, 0, O_FRAMES}, {"fps", required_argument, 0, O_FPS},
        {"print-car", no_argument, 0, O_PRINT},     {"no-hud", no_argument, 0, O_NOHUD},
        {"stats", no_argument, 0, O_STATS},         {"hud", required_argument, 0, O_HUD},
        {"print-hud", no_argument, 0, O_PRINT_HUD},
        {"immediate", no_argument, 0, O_IMM},       {"curve", no_argument, 0, O_CURVE},
        {"controls", no_argument, 0, O_CONTROLS},   {"help", no_argument, 0, O_HELP},
        {"version", no_argument, 0, O_VERSION},     {"bench", required_argument, 0, O_BENCH},
        {"print-supports", no_argument, 0, O_SUPPORTS}, {"video", required_argument, 0, O_VIDEO},
        {"car", required_argument, 0, O_CAR},       {"aa", required_argument, 0, O_AA},
        {"no-scenery", no_argument, 0, O_NOSCENERY},
        {0, 0, 0, 0},
    };
    int opt;
    defaults(c);
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
        if (cli_track_option(&c->track, opt, optarg) || look_option(c, opt)) continue;
        switch (opt) {
        case O_CAMERA:
            if (camera_parse(optarg, &c->camera) != 0) cli_die(EXIT_USAGE, "--camera: '%s' is not free, follow or ride", optarg);
            break;
        case O_TIME: c->time = cli_double("--time", optarg, 0, 1e6); break;
        case O_SIZE: cli_size("--size", optarg, MAX_SIDE, MAX_SIDE, &c->w, &c->h); break;
        case O_OUT: c->out = optarg; c->out_given = 1; out_name(optarg); break;
        case O_VIDEO: c->video = optarg; c->webm = video_kind(optarg); break;
        case O_FRAMES: c->frames = cli_long("--frames", optarg, 1, 1000000); break;
        case O_FPS: c->fps = cli_double("--fps", optarg, 0.001, 10000); break;
        case O_PRINT: c->print_car = 1; break;
        case O_SUPPORTS: c->print_supports = 1; break;
        case O_NOHUD: c->hud = HUD_OFF; break;
        case O_HUD:
            if ((c->hud = hud_layout_parse(optarg)) < 0) cli_die(EXIT_USAGE, "--hud: '%s' is not full, compact or off", optarg);
            break;
        case O_PRINT_HUD: c->print_hud = 1; break;
        case O_STATS: c->stats = 1; break;
        case O_IMM: c->immediate = 1; break;
        case O_CURVE: c->show_curve = 1; break;
        case O_CONTROLS: c->show_controls = 1; break;
        case O_BENCH: c->bench = cli_long("--bench", optarg, 1, 1000000); break;
        case 'h':
        case O_HELP: help();
        case O_VERSION: {
            char v[128];
            snprintf(v, sizeof v, "coaster-render %s (libcoaster %s, OSMesa)\n", COASTER_VERSION, coaster_version());
            cli_print_exit(v);
        }
        default: cli_bad_option(opt, argv, opts);
        }
    }
    cli_check_rest(&c->track, argc, argv);
    if (c->video) video_args_or_die(c);
    else out_fields_or_die(c);
}

static coaster_track track;
static coaster_ride ride;
static teapot pot;

/* What prints to stdout besides an output named "-": one of them at most. */
static void claim_stdout(const config *c)
{
    if (c->print_supports) guard_stdout_or_die("--print-supports");
    else if (c->bench) guard_stdout_or_die("--bench");
    else if (c->print_car) guard_stdout_or_die("--print-car");
    else if (c->print_hud) guard_stdout_or_die("--print-hud");
}

/* ---- progress ------------------------------------------------------------------------ */

/* A sequence's progress on stderr, once it looks like more than a second's work: rewritten in
 * place on a terminal, else a line every tenth (a log is not flooded). */
typedef struct progress {
    long n;
    double t0, t1, last; /* the start, the end of the first frame (the ride up to --time), the last line */
    int tty, shown, tenth;
} progress;

static progress prog;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void progress_start(long n)
{
    prog.n = n;
    prog.t0 = now_s();
    prog.tty = isatty(STDERR_FILENO);
}

/* One line, or on a terminal the line rewritten in place (padded over a longer one before). */
static void progress_say(const char *line, int end)
{
    if (prog.tty) fprintf(stderr, "\r%s: %-40s%s", cli_prog, line, end ? "\n" : "");
    else fprintf(stderr, "%s: %s\n", cli_prog, line);
}

/* `done` frames of n are written. The first one, which rides up to --time, is left out of the
 * rate. */
static void progress_frame(long done)
{
    double t = now_s(), left;
    int tenth = (int)(done * 10 / prog.n);
    char line[96];
    if (done == 1) prog.t1 = t;
    if (done < 2 || done == prog.n) return;
    left = (t - prog.t1) / (double)(done - 1) * (double)(prog.n - done);
    if (t - prog.t0 < 0.5 || t - prog.t0 + left <= 1.0) return; /* (the first frames' rate is unsteady) */
    if (prog.tty ? t - prog.last < 0.1 : tenth == prog.tenth) return;
    snprintf(line, sizeof line, "frame %ld of %ld, %.1f s left", done, prog.n, left);
    progress_say(line, 0);
    prog.last = t;
    prog.tenth = tenth;
    prog.shown = 1;
}

/* After the last frame, or before an error's line: a line in place is ended. */
static void progress_end(int finished)
{
    char line[96];
    if (!prog.shown) return;
    snprintf(line, sizeof line, "%ld frames in %.1f s", prog.n, now_s() - prog.t0);
    if (finished) progress_say(line, 1);
    else if (prog.tty) fputc('\n', stderr);
    prog.shown = 0;
}

/* ---- video --------------------------------------------------------------------------- */

/* ffmpeg, reading raw frames from a pipe. It writes to outfile's temporary through /dev/fd/3,
 * never by a name of its own: guard.c's unlink on a signal cannot race its open, and the user's
 * name is never parsed by ffmpeg (a name starting with '-', a "proto:"). */
typedef struct video {
    outfile o;
    pid_t pid;
    int fd;              /* the pipe to ffmpeg's stdin */
    unsigned char *rgb;  /* one frame, top row first */
} video;

static video vid;
static char ffmpeg_path[4096];
extern char **environ;

/* The ffmpeg that PATH names into path; 0, or -1 if there is none. */
static int find_ffmpeg(char *path, size_t n)
{
    const char *p = getenv("PATH");
    if (!p) p = "/usr/bin:/bin";
    for (;;) {
        const char *end = strchr(p, ':');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        struct stat st;
        int k = snprintf(path, n, "%.*s/ffmpeg", (int)len, len ? p : ".");
        if (k > 0 && (size_t)k < n && stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0) return 0;
        if (!end) return -1;
        p = end + 1;
    }
}

/* In the child, between fork and exec (async-signal-safe calls only): the pipe as stdin, the
 * temporary as fd 3, the signals guard.c blocks unblocked, and SIGKILL when this process dies
 * (a signal ends it at once, and a half-fed ffmpeg must not live on). */
static void exec_ffmpeg(const char *path, char *const *argv, int in, int out, pid_t parent)
{
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
    if (getppid() != parent) _exit(127);
    in = fcntl(in, F_DUPFD_CLOEXEC, 10); /* above 0 and 3, whichever they were */
    out = fcntl(out, F_DUPFD_CLOEXEC, 10);
    if (in < 0 || out < 0 || dup2(in, 0) < 0 || dup2(out, 3) < 0) _exit(127);
    execve(path, argv, environ);
    _exit(127);
}

/* Start ffmpeg on the temporary beside --video (exit 1 if it cannot be). */
static void video_start(const config *c, const char *ffmpeg)
{
    char err[4200], size[32], fps[32];
    const char *mp4[] = {"-c:v", "libx264", "-preset", "medium", "-crf", "20", "-pix_fmt", "yuv420p", "-f", "mp4", NULL};
    const char *webm[] = {"-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-deadline", "good", "-cpu-used", "4",
                          "-row-mt", "1", "-pix_fmt", "yuv420p", "-f", "webm", NULL};
    const char *argv[48] = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-nostats", "-f", "rawvideo", "-pix_fmt",
                            "rgb24", "-s", size, "-r", fps, "-i", "-"};
    const char **codec = c->webm ? webm : mp4;
    int n = 15, p[2];
    pid_t parent = getpid();
    snprintf(size, sizeof size, "%dx%d", c->w, c->h);
    snprintf(fps, sizeof fps, "%.9g", c->fps);
    while (*codec) argv[n++] = *codec++;
    argv[n++] = "-y"; /* the temporary, made empty by outfile_open */
    argv[n++] = "/dev/fd/3";
    vid.rgb = malloc((size_t)c->w * (size_t)c->h * 3);
    if (!vid.rgb) cli_die(EXIT_RUNTIME, "--size %dx%d: out of memory for a video frame", c->w, c->h);
    if (outfile_open(&vid.o, c->video, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "--video %s", err);
    if (pipe(p) != 0) {
        outfile_abort(&vid.o);
        cli_die(EXIT_RUNTIME, "--video: cannot make a pipe: %s", strerror(errno));
    }
    fcntl(p[0], F_SETFD, FD_CLOEXEC);
    fcntl(p[1], F_SETFD, FD_CLOEXEC); /* else ffmpeg would hold its own input open */
    vid.pid = fork();
    if (vid.pid == 0) exec_ffmpeg(ffmpeg, (char *const *)argv, p[0], fileno(vid.o.f), parent);
    close(p[0]);
    vid.fd = p[1];
    if (vid.pid < 0) {
        outfile_abort(&vid.o);
        cli_die(EXIT_RUNTIME, "--video: cannot start ffmpeg: %s", strerror(errno));
    }
}

/* Wait for ffmpeg; its exit status, or 128 + the signal that ended it. */
static int video_wait(void)
{
    int status;
    close(vid.fd);
    vid.fd = -1;
    while (waitpid(vid.pid, &status, 0) < 0)
        if (errno != EINTR) return 127;
    return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

/* ffmpeg failed: the old file (if any) stays, the temporary goes. */
static void video_fail_or_die(const config *c, int rc, const char *what)
{
    outfile_abort(&vid.o);
    progress_end(0);
    if (rc == 127) cli_die(EXIT_RUNTIME, "--video %s: ffmpeg could not run%s; the file is as it was", cli_shown(c->video), what);
    cli_die(EXIT_RUNTIME, "--video %s: ffmpeg failed (exit status %d)%s; the file is as it was", cli_shown(c->video), rc, what);
}

/* One frame to ffmpeg: RGB, rows flipped (GL reads bottom-up). */
static void video_frame_or_die(const config *c, const unsigned char *rgba)
{
    size_t row = (size_t)c->w * 3, left = row * (size_t)c->h;
    const unsigned char *at = vid.rgb;
    int x, y;
    for (y = 0; y < c->h; y++) {
        const unsigned char *src = rgba + (size_t)(c->h - 1 - y) * (size_t)c->w * 4;
        unsigned char *dst = vid.rgb + (size_t)y * row;
        for (x = 0; x < c->w; x++, src += 4, dst += 3) memcpy(dst, src, 3);
    }
    while (left > 0) {
        ssize_t k = write(vid.fd, at, left);
        if (k > 0) { at += k; left -= (size_t)k; }
        else if (k < 0 && errno == EINTR) continue;
        else video_fail_or_die(c, video_wait(), " before the last frame"); /* EPIPE: it left */
    }
}

/* The last frame is in: ffmpeg finishes the file, which is then put in place. */
static void video_finish_or_die(const config *c)
{
    char err[4200];
    int rc = video_wait();
    if (rc != 0) video_fail_or_die(c, rc, "");
    if (outfile_commit(&vid.o, err, sizeof err) != 0) {
        progress_end(0);
        cli_die(EXIT_RUNTIME, "--video %s", err);
    }
    free(vid.rgb);
}

/* ---- PNG frames ---------------------------------------------------------------------- */

/* The file name of frame f: --out with its %d field filled, or --out itself; 0 if it does not
 * fit in n bytes. */
static int frame_name(const config *c, long f, char *name, size_t n)
{
    int k;
    if (c->frames > 1 || count_fields(c->out) == 1) {
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
#endif
        k = snprintf(name, n, c->out, (int)f); /* validated: exactly one %d field, at most 255 wide */
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
    } else {
        k = snprintf(name, n, "%s", c->out);
    }
    return k >= 0 && (size_t)k < n;
}

/* Every frame gets its own name: the first two and the last differ (one %d field makes them
 * all differ; this says so of the names themselves), and each fits. */
static void check_names_or_die(const config *c)
{
    static char a[4096], b[4096], z[4096];
    if (!frame_name(c, 0, a, sizeof a) || !frame_name(c, c->frames > 1 ? 1 : 0, b, sizeof b) ||
        !frame_name(c, c->frames - 1, z, sizeof z))
        cli_die(EXIT_USAGE, "--out: '%s' makes a file name that is too long", cli_shown(c->out));
    if (c->frames > 1 && (strcmp(a, b) == 0 || strcmp(a, z) == 0 || (c->frames > 2 && strcmp(b, z) == 0)))
        cli_die(EXIT_USAGE, "--out: '%s' does not give each of the %ld frames its own name", cli_shown(c->out), c->frames);
}

/* A numbered output's directory (frames/ of frames/%04d.png) is made if it is missing, when
 * every frame is in it (a %d field in the directory's name makes none); exit 1 if it cannot be. */
static void sequence_dir_or_die(const config *c)
{
    static char first[4096], last[4096];
    char err[4200];
    const char *s0, *s1;
    if (c->frames == 1 && count_fields(c->out) != 1) return;
    frame_name(c, 0, first, sizeof first);
    frame_name(c, c->frames - 1, last, sizeof last);
    s0 = strrchr(first, '/');
    s1 = strrchr(last, '/');
    if (!s0 || !s1 || s0 - first != s1 - last || strncmp(first, last, (size_t)(s0 - first)) != 0) return;
    if (outfile_make_dir(first, err, sizeof err) < 0) cli_die(EXIT_RUNTIME, "--out %s", err);
}

/* Before any work: the ride's ticks are bounded, and every frame's file can be written and
 * is not an input (a pattern like t-%d.txt could name one).
 * A sequence's directory is made here (and removed at exit if no frame is written). */
static void check_or_die(const config *c, double tick_seconds)
{
    char name[4096];
    long f;
    guard_ticks_or_die("--time", c->time + (double)c->frames / c->fps, tick_seconds);
    if (c->video) {
        guard_output_or_die("--video", c->video, &c->track);
        guard_distinct_or_die("--video", c->video, "--save-track", c->track.save_track);
        if (find_ffmpeg(ffmpeg_path, sizeof ffmpeg_path) != 0)
            cli_die(EXIT_RUNTIME, "--video: ffmpeg is not installed (none on PATH); install it, or write PNG frames with --out");
        return;
    }
    check_names_or_die(c);
    sequence_dir_or_die(c);
    for (f = 0; f < c->frames; f++) {
        frame_name(c, f, name, sizeof name);
        guard_output_or_die("--out", name, &c->track);
        guard_distinct_or_die("--out", name, "--save-track", c->track.save_track);
    }
}

/* Write frame f; a failure names the frames already written, so a sequence is never
 * silently left half old and half new. */
static void write_frame_or_die(const config *c, long f, const unsigned char *buf)
{
    char name[4096], err[4200];
    frame_name(c, f, name, sizeof name);
    if (png_write_rgba(name, buf, c->w, c->h, 1, err, sizeof err) == 0) return;
    progress_end(0);
    if (c->frames > 1 && f > 0) cli_die(EXIT_RUNTIME, "%s (frames 0..%ld were written; the rest are as they were)", err, f - 1);
    cli_die(EXIT_RUNTIME, "%s", err);
}

/* The offscreen context and what draws into it. */
typedef struct stage {
    OSMesaContext ctx;
    unsigned char *buf;
    camera cam;
    scene sc;
    coaster_ride_state st;
    double dt;
    int keep;             /* the statistics and the limits follow the ride from its start */
    coaster_meter meter;  /* what the ride met: the HUD's verdict, margins and statistics */
} stage;

/* A frame's time up to which the HUD's statistics follow the whole ride: past it, the frames
 * come from a ride run fast without looking, and the panel is left out. */
#define STATS_MAX_SECONDS 600.0

static void context_or_die(stage *g, const config *c)
{
    static unsigned char probe[4 * 4];
    GLint maxw = 0, maxh = 0;
    g->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, c->aa > 1 ? 16 : 0, NULL); /* 16-bit accumulation */
    if (!g->ctx) cli_die(EXIT_RUNTIME, "OSMesa: cannot create a context");
    if (!OSMesaMakeCurrent(g->ctx, probe, GL_UNSIGNED_BYTE, 1, 1)) cli_die(EXIT_RUNTIME, "OSMesa: cannot make a context current");
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxh);
    if (c->w > maxw || c->h > maxh)
        cli_die(EXIT_USAGE, "--size: %dx%d is beyond what OSMesa can hold (%dx%d)", c->w, c->h, (int)maxw, (int)maxh);
    g->buf = malloc((size_t)c->w * (size_t)c->h * 4);
    if (!g->buf) cli_die(EXIT_RUNTIME, "--size %dx%d: out of memory for the framebuffer", c->w, c->h);
    if (!OSMesaMakeCurrent(g->ctx, g->buf, GL_UNSIGNED_BYTE, c->w, c->h))
        cli_die(EXIT_RUNTIME, "OSMesa: cannot make a %dx%d context current", c->w, c->h);
}

/* The scene without its HUD: once, or --aa jittered passes averaged in the accumulation buffer
 * (the fixed-function way to anti-alias offscreen); the HUD goes on top once, crisp. */
static void draw_passes(stage *g, const config *c, const view *v)
{
    int k;
    for (k = 0; k < c->aa; k++) {
        scene_aa_offset(k, c->aa, &g->sc.jitter_x, &g->sc.jitter_y);
        scene_draw(&g->sc, &track, &g->st, v, c->w, c->h, NULL);
        if (c->aa > 1) glAccum(k == 0 ? GL_LOAD : GL_ACCUM, 1.0f / (float)c->aa);
    }
    if (c->aa > 1) glAccum(GL_RETURN, 1.0f);
    g->sc.jitter_x = g->sc.jitter_y = 0.0f;
}

static void draw(stage *g, const config *c)
{
    hud_info hud;
    coaster_valley valley;
    coaster_meter_report met;
    view v;
    memset(&hud, 0, sizeof hud);
    hud.camera = camera_name(c->camera);
    hud.bank = coaster_bank_name(coaster_track_bank(&track));
    hud.fps = -1;
    hud.time_scale = 1;
    hud.seeded = c->track.random;
    hud.limits = c->track.limits;
    hud.seed = (unsigned long long)c->track.seed;
    if (coaster_ride_valley(&ride, &valley)) hud.valley = &valley;
    hud.classic = coaster_ride_classic_rule(&ride);
    hud.layout = c->hud;
    hud.print = c->print_hud && !c->bench ? stdout : NULL;
    if (g->keep && coaster_meter_read(&g->meter, &met, NULL) == COASTER_OK) {
        hud.meter = &met;
        hud.stats = c->stats;
    }
    camera_view(&g->cam, &g->st, &v);
    draw_passes(g, c, &v);
    scene_draw_hud(&g->sc, &g->st, c->w, c->h, &hud);
    glFinish();
}

static void bench(stage *g, const config *c)
{
    struct timespec t0, t1;
    double secs;
    long f;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (f = 0; f < c->bench; f++) {
        coaster_ride_advance(&ride, &track, 1.0 / c->fps, NULL, NULL);
        coaster_ride_query(&ride, &track, 0, &g->st, NULL);
        camera_update(&g->cam, &g->st, (float)(1.0 / c->fps));
        draw(g, c);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    secs = (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_nsec - t0.tv_nsec) * 1e-9;
    printf("frames %ld seconds %.4f fps %.2f\n", c->bench, secs, (double)c->bench / secs);
}

/* One tick of the fast part of the ride, for the meter only. */
static void follow(stage *g)
{
    coaster_ride_state s;
    coaster_ride_query(&ride, &track, 0, &s, NULL);
    coaster_meter_add(&g->meter, &s, g->dt);
}

/* Ride to the frame's time: far from it without looking (the camera settles within a second
 * and the chart shows 12 s), then tick by tick with the camera and the chart. */
static void ride_to(stage *g, double when)
{
    if (when - g->st.time_s > 20.0) {
        double until = floor((when - 15.0) / g->dt) * g->dt;
        while (coaster_ride_time(&ride) < until) {
            coaster_ride_tick(&ride, &track, NULL);
            if (g->keep) follow(g);
        }
        coaster_ride_query(&ride, &track, 0, &g->st, NULL);
        g->cam.follow_valid = 0;
        camera_update(&g->cam, &g->st, 0);
    }
    while (g->st.time_s + 0.5 * g->dt <= when) {
        coaster_ride_tick(&ride, &track, NULL);
        coaster_ride_query(&ride, &track, 0, &g->st, NULL);
        camera_update(&g->cam, &g->st, (float)g->dt);
        scene_history(&g->sc, &g->st);
        if (g->keep) coaster_meter_add(&g->meter, &g->st, g->dt);
    }
}

/* --print-supports: each post's foot, top and ground, the loop distance it carries and its
 * arm's far end (the foot itself when it stands straight down); a summary on stderr. */
static void print_supports(void)
{
    static support sup[SUPPORTS_MAX];
    supports_stats st;
    int n = supports_place(&track, sup, SUPPORTS_MAX, &st), i;
    for (i = 0; i < n; i++) {
        const support *s = &sup[i];
        printf("%.4f %.4f %.4f %.4f %.4f %.4f %.4f\n", s->foot_x, s->foot_z, s->top_y, s->ground_y, s->distance,
               s->carried.x, s->carried.z);
    }
    if (fflush(stdout) != 0 || ferror(stdout)) cli_die(EXIT_RUNTIME, "stdout: %s", strerror(errno));
    fprintf(stderr, "%s: supports: %d placed (%d moved along, %d offset), %d dropped, of %d candidates\n", cli_prog,
            st.placed, st.moved, st.offset, st.dropped, st.candidates);
}

static void print_car(stage *g, long f)
{
    float x, y;
    const coaster_ride_state *st = &g->st;
    /* the teapot's body, above the rail point */
    coaster_vec3 body = vec_add(st->pos, vec_scale(st->up, 0.9f));
    int vis = scene_project(&g->sc, body, &x, &y);
    printf("frame %ld time %.4f car %.1f %.1f %s\n", f, st->time_s, x, y, vis ? "front" : "behind");
}

int main(int argc, char **argv)
{
    static stage g;
    config c;
    char err[4200];
    long f;
    int rc;
    cli_prog = "coaster-render";
    guard_signals_start(0); /* before OSMesa starts its threads */
    parse_args(&c, argc, argv);
    rc = trackload_load(&track, &c.track, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
    claim_stdout(&c);
    guard_input("the teapot", trackload_data_path("teapot.bpt"));
    guard_output_or_die("--save-track", c.track.save_track, &c.track);
    if (c.print_supports) {
        trackload_save_or_die(&track, &c.track);
        print_supports();
        return 0;
    }
    if (teapot_load(&pot, trackload_data_path("teapot.bpt"), err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    if (coaster_ride_init(&ride, &track, &c.track.desc, NULL) != COASTER_OK) cli_die(EXIT_USAGE, "cannot start the ride");
    g.dt = coaster_ride_tick_seconds(&ride);
    check_or_die(&c, g.dt);
    trackload_save_or_die(&track, &c.track);
    context_or_die(&g, &c);
    camera_init(&g.cam, c.camera, &track);
    scene_init(&g.sc, &pot);
    g.sc.train = !c.teapot;
    g.sc.no_scenery = c.no_scenery;
    if (g.sc.train) camera_seat(&g.cam, TRAIN_EYE_AHEAD, TRAIN_EYE_UP, TRAIN_LENGTH);
    g.sc.immediate = c.immediate;
    g.sc.show_hud = c.hud != HUD_OFF;
    g.sc.show_curve = c.show_curve;
    g.sc.show_controls = c.show_controls;
    coaster_ride_query(&ride, &track, 0, &g.st, NULL);
    camera_update(&g.cam, &g.st, 0);
    g.keep = c.time + (double)c.frames / c.fps <= STATS_MAX_SECONDS;
    if (coaster_meter_init(&g.meter, &track, NULL, NULL) != COASTER_OK) g.keep = 0;
    coaster_meter_add(&g.meter, &g.st, 0.0); /* the start, as coaster-ride counts it */
    if (c.bench) {
        bench(&g, &c);
        return 0;
    }
    if (c.video) video_start(&c, ffmpeg_path);
    progress_start(c.frames);
    for (f = 0; f < c.frames; f++) {
        ride_to(&g, c.time + (double)f / c.fps);
        draw(&g, &c);
        if (c.video) video_frame_or_die(&c, g.buf);
        else write_frame_or_die(&c, f, g.buf);
        if (c.print_car) print_car(&g, f);
        progress_frame(f + 1);
    }
    if (c.video) video_finish_or_die(&c);
    progress_end(1);
    scene_free(&g.sc);
    OSMesaDestroyContext(g.ctx);
    free(g.buf);
    return 0;
}
