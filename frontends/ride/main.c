/* coaster-ride - the ride headless: a CSV log of the state, speed on an LED. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cli.h"
#include "gpio.h"
#include "led.h"
#include "guard.h"
#include "outfile.h"
#include "report.h"
#include "trackload.h"

typedef struct config {
    cli_track_opts track;
    double seconds;
    int forever; /* --seconds 0 with a log, an LED or --realtime: until stopped */
    const char *log;
    const char *json;   /* --json FILE: the summary as one JSON object */
    long log_every;
    int realtime;
    const char *chip;
    unsigned lines[GPIO_MAX_LINES];
    int nlines;
    const char *trace;
    led_mode led;
    int active_low;
    double max_speed, pwm_hz, blink_hz;
    int quiet, check;
    gpio_stub_faults faults;
} config;

static const char usage_text[] =
    "Usage: coaster-ride [OPTION]...\n"
    "Ride the coaster headless: log the car's state as CSV, show its speed on an LED.\n"
    "\n"
    "Track and ride:\n" CLI_TRACK_HELP
    "  --seconds S           simulated time (default 60); 0: no end, ride in real time until\n"
    "                        SIGTERM or SIGINT (Ctrl-C) stops it, the LED off and the log whole\n"
    "                        (exit 0); 0 with no --log, LED or --realtime rides nothing\n"
    "\n"
    "Log:\n"
    "  --log FILE            CSV log ('-' for stdout); written beside FILE, renamed at the end\n"
    "  --log-every N         log every Nth tick (default 1; a long ride: 120 is a row a second,\n"
    "                        an hour logged every tick is about 50 MB)\n"
    "  --realtime            pace ticks to the wall clock (implied by a real --gpio-chip)\n"
    "  --quiet               no summary or force report on stderr\n"
    "  --json FILE           the summary as one JSON object ('-' for stdout): the ride, statistics,\n"
    "                        ratings with their terms, the limits' verdict and worst events\n"
    "  --check               exit 3 if the ride goes past the active --limits (comfort's box, or any\n"
    "                        load held past its limit by duration with astm), or if the car rolls back\n"
    "                        or comes to rest (it could not crest a hill)\n"
    "\n"
    "LED (libgpiod):\n"
    "  --gpio-chip CHIP      gpiochip0, /dev/gpiochip0, ... or 'stub' (drives nothing, records)\n"
    "  --gpio-lines N[,N..]  line offsets (default 17)\n"
    "  --gpio-trace FILE     where the stub writes its trace (time_s,line,value)\n"
    "  --led pwm|blink|bar   duty ~ speed (default) | blink rate ~ speed | one more line per step\n"
    "  --max-speed MPS       speed shown as full (default 25)\n"
    "  --pwm-hz HZ           software PWM frequency (default 100)\n"
    "  --blink-hz HZ         blink rate at --max-speed (default 8)\n"
    "  --active-low          the LED lights when the line is low\n"
    "\n"
    "  --help, --version\n";
/* In two parts: C99 promises string literals of 4095 bytes at most. */
static const char usage_more[] =
    "\n"
    "Examples:\n"
    "  coaster-ride --seconds 120 --log ride.csv\n"
    "      two minutes of the default track, physics mode, every tick logged\n"
    "  coaster-ride --mode classic --seconds 300 --log-every 60 --log - | column -ts,\n"
    "      the report's slope bands, one row per simulated second, as a table\n"
    "  coaster-ride --gpio-chip gpiochip0 --gpio-lines 17 --seconds 600\n"
    "      an LED on GPIO17 (pin 11 of a Raspberry Pi) glowing with the speed, in real time\n"
    "  coaster-ride --gpio-chip gpiochip0 --gpio-lines 5,6,13,19 --led bar --seconds 0\n"
    "      a four-LED bar graph on header pins 29, 31, 33 and 35 until stopped, then all off\n"
    "\n"
    "After the ride a summary and the force report go to stderr: vertical and lateral load, airtime,\n"
    "the largest load step between ticks and the largest kink and curvature jump at a joint; with\n"
    "--limits astm each axis's worst event against its limit; the statistics (length, heights, drop,\n"
    "speed, lap, inversions, airtime, loads, direction changes) and the excitement, intensity and\n"
    "nausea ratings with their terms; where the car rolled back or came to rest (a valley); in\n"
    "classic mode, which rule it followed.\n"
    "\n"
    "Exit status: 0 done (also on SIGHUP/SIGINT/SIGTERM), 1 runtime failure (GPIO, writing), 2 bad usage or input,\n"
    "3 (--check) the ride went past the active --limits, or the car rolled back or came to rest; killed by SIGQUIT,\n"
    "SIGPIPE (sent), SIGUSR1 or SIGALRM, it removes its temporaries and dies by that signal.\n";

static void parse_lines(config *c, const char *arg)
{
    const char *p = arg;
    c->nlines = 0;
    while (*p) {
        char num[32];
        size_t n = strcspn(p, ",");
        long v;
        int i;
        if (n == 0 || n >= sizeof num) cli_die(EXIT_USAGE, "--gpio-lines: '%s' is not a list of line offsets", arg);
        memcpy(num, p, n);
        num[n] = '\0';
        v = cli_long("--gpio-lines", num, 0, 1023);
        if (c->nlines >= GPIO_MAX_LINES) cli_die(EXIT_USAGE, "--gpio-lines: at most %d lines", GPIO_MAX_LINES);
        for (i = 0; i < c->nlines; i++)
            if (c->lines[i] == (unsigned)v) cli_die(EXIT_USAGE, "--gpio-lines: line %ld given twice", v);
        c->lines[c->nlines++] = (unsigned)v;
        p += n;
        if (*p == ',') {
            p++;
            if (!*p) cli_die(EXIT_USAGE, "--gpio-lines: '%s' ends with a comma", arg);
        }
    }
    if (c->nlines == 0) cli_die(EXIT_USAGE, "--gpio-lines: no lines given");
}

enum { O_SECONDS = 2000, O_LOG, O_LOG_EVERY, O_JSON, O_REALTIME, O_CHIP, O_LINES, O_TRACE, O_LED, O_ACTIVE_LOW,
       O_MAX_SPEED, O_PWM_HZ, O_BLINK_HZ, O_QUIET, O_CHECK, O_HELP, O_VERSION, O_FAIL_WRITE, O_BUSY };
#define EXIT_ENVELOPE 3

static void config_defaults(config *c)
{
    memset(c, 0, sizeof *c);
    c->seconds = 60;
    c->log_every = 1;
    c->lines[0] = 17;
    c->nlines = 1;
    c->led = LED_PWM;
    c->max_speed = 25;
    c->pwm_hz = 100;
    c->blink_hz = 8;
    c->faults.busy_line = -1;
}

/* What the flags mean together. */
static void config_resolve(config *c)
{
    if (c->trace && !(c->chip && strcmp(c->chip, "stub") == 0)) cli_die(EXIT_USAGE, "--gpio-trace needs --gpio-chip stub");
    if (c->chip && strcmp(c->chip, "stub") != 0) c->realtime = 1;
    /* --seconds 0, no end: something is watched (a log, an LED, --realtime), so it is ridden
     * live until a signal stops it; with nothing to watch, no tick is ridden (--save-track FILE
     * --seconds 0 writes the track and exits) */
    c->forever = c->seconds == 0 && (c->log || c->chip || c->realtime);
    if (c->forever) c->realtime = 1;
}

/* --help (both parts of the text) or --version, then exit. */
#ifdef __GNUC__
__attribute__((noreturn))
#endif
static void print_exit(int opt)
{
    static char text[sizeof usage_text + sizeof usage_more];
    if (opt == O_VERSION)
        snprintf(text, sizeof text, "coaster-ride %s (libcoaster %s, GPIO: %s)\n", COASTER_VERSION, coaster_version(),
                 gpio_hw_backend());
    else
        snprintf(text, sizeof text, "%s%s", usage_text, usage_more);
    cli_print_exit(text);
}

static void parse_args(config *c, int argc, char **argv)
{
    static const struct option opts[] = {
        CLI_TRACK_LONGOPTS,
        {"seconds", required_argument, 0, O_SECONDS},
        {"log", required_argument, 0, O_LOG},
        {"log-every", required_argument, 0, O_LOG_EVERY},
        {"json", required_argument, 0, O_JSON},
        {"realtime", no_argument, 0, O_REALTIME},
        {"gpio-chip", required_argument, 0, O_CHIP},
        {"gpio-lines", required_argument, 0, O_LINES},
        {"gpio-trace", required_argument, 0, O_TRACE},
        {"led", required_argument, 0, O_LED},
        {"active-low", no_argument, 0, O_ACTIVE_LOW},
        {"max-speed", required_argument, 0, O_MAX_SPEED},
        {"pwm-hz", required_argument, 0, O_PWM_HZ},
        {"blink-hz", required_argument, 0, O_BLINK_HZ},
        {"quiet", no_argument, 0, O_QUIET},
        {"check", no_argument, 0, O_CHECK},
        {"help", no_argument, 0, O_HELP},
        {"version", no_argument, 0, O_VERSION},
        /* test doubles' fault injection (documented in the man page) */
        {"stub-fail-write", required_argument, 0, O_FAIL_WRITE},
        {"stub-busy-line", required_argument, 0, O_BUSY},
        {0, 0, 0, 0},
    };
    int opt;
    config_defaults(c);
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
        if (cli_track_option(&c->track, opt, optarg)) continue;
        switch (opt) {
        case O_SECONDS: c->seconds = cli_double("--seconds", optarg, 0, 1e7); break;
        case O_LOG: c->log = optarg; break;
        case O_JSON: c->json = optarg; break;
        case O_LOG_EVERY: c->log_every = cli_long("--log-every", optarg, 1, 1000000000L); break;
        case O_REALTIME: c->realtime = 1; break;
        case O_CHIP:
            if (!*optarg) cli_die(EXIT_USAGE, "--gpio-chip: empty chip name");
            c->chip = optarg;
            break;
        case O_LINES: parse_lines(c, optarg); break;
        case O_TRACE: c->trace = optarg; break;
        case O_LED:
            if (strcmp(optarg, "pwm") == 0) c->led = LED_PWM;
            else if (strcmp(optarg, "blink") == 0) c->led = LED_BLINK;
            else if (strcmp(optarg, "bar") == 0) c->led = LED_BAR;
            else cli_die(EXIT_USAGE, "--led: '%s' is not pwm, blink or bar", optarg);
            break;
        case O_ACTIVE_LOW: c->active_low = 1; break;
        case O_MAX_SPEED: c->max_speed = cli_double("--max-speed", optarg, 0.1, 1000); break;
        case O_PWM_HZ: c->pwm_hz = cli_double("--pwm-hz", optarg, 1, 10000); break;
        case O_BLINK_HZ: c->blink_hz = cli_double("--blink-hz", optarg, 0.1, 1000); break;
        case O_QUIET: c->quiet = 1; break;
        case O_CHECK: c->check = 1; break;
        case O_FAIL_WRITE: c->faults.fail_write = cli_long("--stub-fail-write", optarg, 1, 2000000000L); break;
        case O_BUSY: c->faults.busy_line = cli_long("--stub-busy-line", optarg, 0, 1023); break;
        case 'h':
        case O_HELP:
        case O_VERSION: print_exit(opt);
        default: cli_bad_option(opt, argv, opts);
        }
    }
    cli_check_rest(&c->track, argc, argv);
    config_resolve(c);
}

static void log_header(outfile *f)
{
    outfile_printf(f, "time_s,lap,segment,t,distance_m,x,y,z,speed_mps,height_m,slope_k,pitch_rad,g_vert,g_lat,kinetic_j,"
                   "potential_j,lift,g_long,up_x,up_y,up_z\n");
}

static void log_row(outfile *f, const coaster_ride_state *s)
{
    /* t < 1 in the state; printed with six decimals it must not round up to 1.000000 */
    double t = s->t > 0.999999f ? 0.999999 : s->t;
    outfile_printf(f, "%.6f,%llu,%d,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f,%.2f,%.2f,%d,%.4f,%.5f,%.5f,%.5f\n",
            s->time_s, (unsigned long long)s->lap, s->segment, t, s->distance, s->pos.x, s->pos.y, s->pos.z, s->speed,
            s->height, s->slope_k, s->pitch, s->g_vert, s->g_lat, s->kinetic, s->potential, s->lift, s->g_long,
            s->up.x, s->up.y, s->up.z);
}

static double now_mono(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Sleep until an absolute monotonic time (no drift: deadlines, not intervals), in slices of
 * at most 50 ms so that a stop is seen at once (the signals go to guard.c's thread). */
static void sleep_until(double when)
{
    while (!guard_stop_signal) {
        struct timespec ts;
        double now = now_mono(), until = when - now > 0.05 ? now + 0.05 : when;
        if (now >= when) return;
        ts.tv_sec = (time_t)floor(until);
        ts.tv_nsec = (long)((until - floor(until)) * 1e9);
        if (ts.tv_nsec >= 1000000000L) { ts.tv_sec++; ts.tv_nsec -= 1000000000L; }
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
    }
}

static coaster_track track;
static coaster_ride ride;

/* One ride: what main sets up, runs and finishes. */
typedef struct session {
    config c;
    outfile log;
    gpio_dev gpio;
    gpio_state gpio_state; /* the backend's, behind gpio.impl */
    led led;
    int have_log, have_gpio, failed; /* failed: 1 GPIO, 2 log write */
    char err[4200];
    uint64_t total, tick;
    double dt, t_now, wall0, top;
    coaster_ride_state s;
    ride_report rep;
} session;

static void start_or_die(session *r)
{
    config *c = &r->c;
    coaster_result res;
    int rc = trackload_load(&track, &c->track, r->err, sizeof r->err);
    if (rc) cli_die(rc, "%s", r->err);
    if ((res = coaster_ride_init(&ride, &track, &c->track.desc, NULL)) != COASTER_OK)
        cli_die(EXIT_USAGE, "cannot start the ride: %s", coaster_result_name(res));
    r->dt = coaster_ride_tick_seconds(&ride);
    if (c->forever) {
        r->total = UINT64_MAX; /* until SIGHUP, SIGINT or SIGTERM */
    } else {
        guard_ticks_or_die("--seconds", c->seconds, r->dt);
        r->total = (uint64_t)floor(c->seconds / r->dt + 0.5);
    }
    guard_output_or_die("--log", c->log, &c->track);
    guard_output_or_die("--gpio-trace", c->trace, &c->track);
    guard_output_or_die("--save-track", c->track.save_track, &c->track);
    guard_output_or_die("--json", c->json, &c->track);
    guard_distinct_or_die("--log", c->log, "--gpio-trace", c->trace);
    guard_distinct_or_die("--json", c->json, "--log", c->log);
    guard_distinct_or_die("--json", c->json, "--gpio-trace", c->trace);
    guard_distinct_or_die("--json", c->json, "--save-track", c->track.save_track);
    guard_distinct_or_die("--log", c->log, "--save-track", c->track.save_track);
    guard_distinct_or_die("--gpio-trace", c->trace, "--save-track", c->track.save_track);
    trackload_save_or_die(&track, &c->track); /* the track first: a long ride's file is there at once */
}

static void open_outputs_or_die(session *r)
{
    config *c = &r->c;
    if (c->log) {
        if (outfile_open(&r->log, c->log, r->err, sizeof r->err) != 0) cli_die(EXIT_RUNTIME, "%s", r->err);
        r->have_log = 1;
        log_header(&r->log);
    }
    if (c->chip) {
        int rc = strcmp(c->chip, "stub") == 0
                     ? gpio_open_stub(&r->gpio, &r->gpio_state, c->trace, c->lines, c->nlines, c->active_low, &c->faults,
                                      r->err, sizeof r->err)
                     : gpio_open_hw(&r->gpio, &r->gpio_state, c->chip, c->lines, c->nlines, c->active_low, r->err,
                                    sizeof r->err);
        if (rc != 0) {
            if (r->have_log) outfile_abort(&r->log);
            cli_die(EXIT_RUNTIME, "%s", r->err);
        }
        r->have_gpio = 1;
        led_init(&r->led, c->led, c->nlines, c->max_speed, c->pwm_hz, c->blink_hz);
    }
}

static void do_tick(session *r)
{
    coaster_ride_tick(&ride, &track, NULL);
    r->tick++;
    coaster_ride_query(&ride, &track, 0.0f, &r->s, NULL);
    coaster_meter_add(&r->rep.meter, &r->s, r->dt);
    if (r->have_log && r->tick % (uint64_t)r->c.log_every == 0) {
        log_row(&r->log, &r->s);
        if (r->log.polled && r->c.realtime) outfile_flush(&r->log); /* a pipe gets each row as it comes */
    }
    if (coaster_ride_speed(&ride) > r->top) r->top = coaster_ride_speed(&ride);
    if (r->have_gpio) led_set_speed(&r->led, coaster_ride_speed(&ride), r->t_now);
}

/* Events in time order: simulation ticks and LED edges between them. 0 when done. */
static int step(session *r)
{
    double t_tick = (double)(r->tick + 1) * r->dt, t_next = t_tick;
    int is_tick, i, v[GPIO_MAX_LINES];
    if (guard_stop_signal || r->failed || r->tick >= r->total) return 0;
    if (r->have_gpio) {
        double e = led_next_change(&r->led, r->t_now);
        if (e < t_next) t_next = e;
    }
    is_tick = t_next >= t_tick;
    if (is_tick) t_next = t_tick;
    if (r->c.realtime) sleep_until(r->wall0 + t_next);
    if (guard_stop_signal) return 0;
    r->t_now = t_next;
    if (is_tick) do_tick(r);
    if (r->have_gpio) {
        led_values(&r->led, r->t_now, v);
        for (i = 0; i < r->c.nlines && !r->failed; i++)
            if (v[i] != r->gpio.value[i] && r->gpio.ops->set(&r->gpio, i, v[i], r->t_now, r->err, sizeof r->err) != 0)
                r->failed = 1;
    }
    if (r->have_log && r->log.err) {
        outfile_error(&r->log, r->log.is_stdout ? "stdout" : r->c.log, r->err, sizeof r->err);
        r->failed = 2;
    }
    return 1;
}

/* Lines off and released, outputs into place; exit 1 if any of it failed (a log that could not
 * be written takes the trace with it: the old files stay). */
static void finish_or_die(session *r)
{
    char e2[4200];
    int bad_trace;
    if (r->have_log && !r->failed && outfile_flush(&r->log) != 0) {
        outfile_error(&r->log, r->log.is_stdout ? "stdout" : r->c.log, r->err, sizeof r->err);
        r->failed = 2;
    }
    if (r->failed == 2 && r->have_gpio) gpio_stub_discard_trace(&r->gpio);
    bad_trace = r->have_gpio && r->gpio.ops->close(&r->gpio, r->t_now, e2, sizeof e2) != 0;
    if (bad_trace) {
        if (r->have_log) outfile_abort(&r->log);
        cli_die(EXIT_RUNTIME, "%s", e2);
    }
    if (r->have_log) {
        if (r->failed == 2) outfile_abort(&r->log);
        else if (outfile_commit(&r->log, e2, sizeof e2) != 0) cli_die(EXIT_RUNTIME, "%s", e2);
    }
    if (r->failed) cli_die(EXIT_RUNTIME, "%s", r->err);
}

/* "1 lap", "2 laps"; the log's size, so a long ride logged every tick is noticed. */
static void report_summary(const session *r)
{
    unsigned long long laps = (unsigned long long)coaster_ride_laps(&ride);
    char size[48] = "";
    struct stat sb;
    if (r->have_log && strcmp(r->c.log, "-") != 0 && stat(r->c.log, &sb) == 0 && S_ISREG(sb.st_mode))
        snprintf(size, sizeof size, " (%.1f MB)", (double)sb.st_size / 1e6);
    fprintf(stderr, "coaster-ride: %.1f s simulated (%s, bank %s), %llu lap%s, top speed %.1f m/s%s%s%s%s\n",
            (double)r->tick * r->dt, coaster_mode_name(coaster_ride_mode(&ride)), coaster_bank_name(coaster_track_bank(&track)),
            laps, laps == 1 ? "" : "s", r->top, r->have_log ? ", log " : "", r->have_log ? r->c.log : "", size,
            guard_stop_signal ? " (stopped by signal)" : "");
}

/* The summary's notes: the valley, and which rule a classic ride followed. */
static void report_notes(const session *r)
{
    char line[256];
    report_valley_text(&ride, line, sizeof line, 0);
    if (line[0]) fprintf(stderr, "coaster-ride: %s\n", line);
    if (coaster_ride_mode(&ride) != COASTER_MODE_CLASSIC) return;
    if (coaster_ride_classic_rule(&ride) == COASTER_CLASSIC_CONSTANT)
        fprintf(stderr, "coaster-ride: " CLI_CLASSIC_CONSTANT_TEXT " at %.1f m/s (--speed)\n",
                coaster_ride_desc_resolve(&r->c.track.desc).speed);
    else
        fprintf(stderr, "coaster-ride: " CLI_CLASSIC_BANDS_TEXT "\n");
}

/* --check: 3 if the ride left the envelope or the car could not crest; with --quiet, one line why. */
static int check_status(const session *r)
{
    char why[512], valley[256];
    coaster_meter_report m;
    int n = 0;
    report_valley_text(&ride, valley, sizeof valley, 1);
    if (!r->c.check || (!report_outside(&r->rep) && !valley[0])) return 0;
    if (!r->c.quiet) return EXIT_ENVELOPE;
    why[0] = '\0';
    if (report_outside(&r->rep) && r->c.track.limits == CLI_LIMITS_ASTM)
        n = snprintf(why, sizeof why, "the ride went past the limits by duration (after ASTM F2291)");
    else if (report_outside(&r->rep)) {
        report_read(&r->rep, &m);
        n = snprintf(why, sizeof why, "the ride left the force envelope (held %.2f s)", m.envelope.held_max);
    }
    if (valley[0]) snprintf(why + n, sizeof why - (size_t)n, "%s%s", n ? "; " : "", valley);
    fprintf(stderr, "coaster-ride: %s\n", why);
    return EXIT_ENVELOPE;
}

/* --json FILE: the summary as one JSON object, put into place whole (exit 1 if it cannot be). */
static void write_json_or_die(session *r)
{
    static outfile o;
    char valley[256];
    ride_facts f;
    report_valley_text(&ride, valley, sizeof valley, 0);
    f.mode = coaster_mode_name(coaster_ride_mode(&ride));
    f.bank = coaster_bank_name(coaster_track_bank(&track));
    f.limits = r->c.track.limits == CLI_LIMITS_ASTM ? "astm" : "comfort";
    f.seconds = (double)r->tick * r->dt;
    f.laps = (unsigned long long)coaster_ride_laps(&ride);
    f.top_speed = (float)r->top;
    f.valley = valley;
    f.stopped = guard_stop_signal != 0;
    f.head = NULL;
    if (outfile_open(&o, r->c.json, r->err, sizeof r->err) != 0) cli_die(EXIT_RUNTIME, "%s", r->err);
    report_json(&r->rep, &f, &o);
    if (outfile_commit(&o, r->err, sizeof r->err) != 0) cli_die(EXIT_RUNTIME, "%s", r->err);
}

int main(int argc, char **argv)
{
    static session r;
    cli_prog = "coaster-ride";
    guard_signals_start(1); /* SIGHUP, SIGINT, SIGTERM: stop and finish the log */
    parse_args(&r.c, argc, argv);
    start_or_die(&r);
    open_outputs_or_die(&r);
    coaster_ride_query(&ride, &track, 0.0f, &r.s, NULL);
    /* the start is the log's first row: the figures include it */
    if (report_init(&r.rep, &track, &r.s, r.c.track.limits, r.err, sizeof r.err) != 0) cli_die(EXIT_RUNTIME, "%s", r.err);
    r.top = r.s.speed;
    if (r.have_log) log_row(&r.log, &r.s);
    if (r.have_gpio) led_set_speed(&r.led, r.s.speed, 0.0);
    if (r.c.realtime) r.wall0 = now_mono();
    while (step(&r)) {
    }
    finish_or_die(&r);
    if (!r.c.quiet) {
        report_summary(&r);
        report_notes(&r);
        report_print(&r.rep, &track, stderr, "coaster-ride: ");
    }
    if (r.c.json) write_json_or_die(&r);
    return check_status(&r);
}
