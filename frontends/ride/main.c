/* coaster-ride - the ride headless: a CSV log of the state, speed on an LED. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cli.h"
#include "gpio.h"
#include "led.h"
#include "outfile.h"
#include "trackload.h"

typedef struct config {
    cli_track_opts track;
    double seconds;
    const char *log;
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

static volatile sig_atomic_t stop_signal;
static void on_signal(int sig) { stop_signal = sig; }

static const char usage_text[] =
    "Usage: coaster-ride [OPTION]...\n"
    "Ride the coaster headless: log the car's state as CSV, show its speed on an LED.\n"
    "\n"
    "Track and ride:\n" CLI_TRACK_HELP
    "  --seconds S           simulated time (default 60)\n"
    "\n"
    "Log:\n"
    "  --log FILE            CSV log ('-' for stdout); written beside FILE, renamed at the end\n"
    "  --log-every N         log every Nth tick (default 1)\n"
    "  --realtime            pace ticks to the wall clock (implied by a real --gpio-chip)\n"
    "  --quiet               no summary or force report on stderr\n"
    "  --check               exit 3 if the ride leaves the comfort envelope (vertical -1.0..+4.5 g,\n"
    "                        |lateral| <= 0.5 g, an excursion counting when held 0.2 s)\n"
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
    "  --help, --version\n"
    "\n"
    "Examples:\n"
    "  coaster-ride --seconds 120 --log ride.csv\n"
    "      two minutes of the default track, physics mode, every tick logged\n"
    "  coaster-ride --mode classic --seconds 300 --log-every 60 --log - | column -ts,\n"
    "      the report's slope bands, one row per simulated second, as a table\n"
    "  coaster-ride --gpio-chip gpiochip0 --gpio-lines 17 --seconds 600\n"
    "      an LED on GPIO17 (pin 11 of a Raspberry Pi) glowing with the speed, in real time\n"
    "\n"
    "After the ride a summary and the force report go to stderr: vertical and lateral load, airtime,\n"
    "the largest load step between ticks and the largest kink and curvature jump at a joint.\n"
    "\n"
    "Exit status: 0 done (also on SIGINT/SIGTERM), 1 runtime failure (GPIO, writing), 2 bad usage or input,\n"
    "3 (--check) the ride left the force envelope.\n";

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

enum { O_SECONDS = 2000, O_LOG, O_LOG_EVERY, O_REALTIME, O_CHIP, O_LINES, O_TRACE, O_LED, O_ACTIVE_LOW,
       O_MAX_SPEED, O_PWM_HZ, O_BLINK_HZ, O_QUIET, O_CHECK, O_HELP, O_VERSION, O_FAIL_WRITE, O_BUSY };
#define EXIT_ENVELOPE 3

static void parse_args(config *c, int argc, char **argv)
{
    static const struct option opts[] = {
        CLI_TRACK_LONGOPTS,
        {"seconds", required_argument, 0, O_SECONDS},
        {"log", required_argument, 0, O_LOG},
        {"log-every", required_argument, 0, O_LOG_EVERY},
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
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":", opts, NULL)) != -1) {
        if (cli_track_option(&c->track, opt, optarg)) continue;
        switch (opt) {
        case O_SECONDS: c->seconds = cli_double("--seconds", optarg, 0, 1e7); break;
        case O_LOG: c->log = optarg; break;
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
        case O_HELP: fputs(usage_text, stdout); exit(0);
        case O_VERSION: printf("coaster-ride %s (libcoaster %s, GPIO: %s)\n", COASTER_VERSION, coaster_version(), gpio_hw_backend()); exit(0);
        default: cli_bad_option(opt, argv);
        }
    }
    cli_check_rest(&c->track, argc, argv);
    if (c->trace && !(c->chip && strcmp(c->chip, "stub") == 0)) cli_die(EXIT_USAGE, "--gpio-trace needs --gpio-chip stub");
    if (c->chip && strcmp(c->chip, "stub") != 0) c->realtime = 1;
}

static void log_header(FILE *f)
{
    fputs("time_s,lap,segment,t,distance_m,x,y,z,speed_mps,height_m,slope_k,pitch_rad,g_vert,g_lat,kinetic_j,potential_j,lift\n", f);
}

static void log_row(FILE *f, const coaster_ride_state *s)
{
    fprintf(f, "%.6f,%llu,%d,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f,%.2f,%.2f,%d\n", s->time_s,
            (unsigned long long)s->lap, s->segment, s->t, s->distance, s->pos.x, s->pos.y, s->pos.z, s->speed,
            s->height, s->slope_k, s->pitch, s->g_vert, s->g_lat, s->kinetic, s->potential, s->lift);
}

static double now_mono(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Sleep until an absolute monotonic time (no drift: deadlines, not intervals). */
static void sleep_until(double when)
{
    struct timespec ts;
    ts.tv_sec = (time_t)floor(when);
    ts.tv_nsec = (long)((when - floor(when)) * 1e9);
    if (ts.tv_nsec >= 1000000000L) { ts.tv_sec++; ts.tv_nsec -= 1000000000L; }
    while (!stop_signal && clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

static coaster_track track;
static coaster_ride ride;

/* The largest kink and curvature jump over the track's joints. */
static void worst_joint(const coaster_track *tr, coaster_joint *w)
{
    int j;
    memset(w, 0, sizeof *w);
    for (j = 0; j < tr->count; j++) {
        coaster_joint jt;
        if (coaster_track_joint(tr, j, &jt) != COASTER_OK) continue;
        if (jt.kink_deg > w->kink_deg) w->kink_deg = jt.kink_deg;
        if (jt.curvature_jump > w->curvature_jump) w->curvature_jump = jt.curvature_jump;
    }
}

/* The force report a designer reads after a ride (stderr). */
static void report_forces(const coaster_envelope *e, const coaster_track *tr)
{
    coaster_joint w;
    const coaster_limits *l = &e->limits;
    worst_joint(tr, &w);
    fprintf(stderr, "coaster-ride: forces: vertical %+.2f..%+.2f g, lateral %.2f g max, airtime %.2f s, "
            "load step %.3f g between ticks (at %.1f m)\n", e->vert_min, e->vert_max, e->lat_max, e->airtime,
            e->step_max, e->step_at);
    fprintf(stderr, "coaster-ride: joints: largest kink %.2f deg, curvature jump %.4f 1/m\n", w.kink_deg, w.curvature_jump);
    fprintf(stderr, "coaster-ride: %s the envelope (vertical %+.1f..%+.1f g, |lateral| <= %.1f g, held %.1f s); "
            "longest outside %.2f s\n", e->outside ? "OUTSIDE" : "inside", l->vert_min, l->vert_max, l->lat_max,
            l->hold_s, e->held_max);
}

int main(int argc, char **argv)
{
    config c;
    char err[512];
    outfile log;
    gpio_dev gpio;
    led led;
    int have_log = 0, have_gpio = 0, rc, failed = 0;
    uint64_t total, tick = 0;
    double dt, t_now = 0.0, wall0 = 0.0, top = 0.0;
    coaster_ride_state s;
    coaster_envelope env;
    struct sigaction sa;

    cli_prog = "coaster-ride";
    parse_args(&c, argc, argv);
    rc = trackload_load(&track, &c.track, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
    if (coaster_ride_init(&ride, &track, &c.track.desc) != COASTER_OK) cli_die(EXIT_USAGE, "cannot start the ride");
    dt = coaster_ride_tick_seconds(&ride);
    total = (uint64_t)floor(c.seconds / dt + 0.5);

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    if (c.log) {
        if (outfile_open(&log, c.log, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
        have_log = 1;
        log_header(log.f);
    }
    if (c.chip) {
        int r = strcmp(c.chip, "stub") == 0
                    ? gpio_open_stub(&gpio, c.trace, c.lines, c.nlines, c.active_low, &c.faults, err, sizeof err)
                    : gpio_open_hw(&gpio, c.chip, c.lines, c.nlines, c.active_low, err, sizeof err);
        if (r != 0) {
            if (have_log) outfile_abort(&log);
            cli_die(EXIT_RUNTIME, "%s", err);
        }
        have_gpio = 1;
        led_init(&led, c.led, c.nlines, c.max_speed, c.pwm_hz, c.blink_hz);
    }

    coaster_envelope_init(&env, NULL);
    coaster_ride_query(&ride, &track, 0.0f, &s);
    if (have_log) log_row(log.f, &s);
    if (have_gpio) led_set_speed(&led, s.speed, 0.0);
    if (c.realtime) wall0 = now_mono();

    /* Events in time order: simulation ticks and LED edges between them. */
    while (!stop_signal && !failed) {
        double t_tick = (double)(tick + 1) * dt, t_next = t_tick;
        int is_tick;
        if (tick >= total) break;
        if (have_gpio) {
            double e = led_next_change(&led, t_now);
            if (e < t_next) t_next = e;
        }
        is_tick = t_next >= t_tick;
        if (is_tick) t_next = t_tick;
        if (c.realtime) sleep_until(wall0 + t_next);
        if (stop_signal) break;
        t_now = t_next;
        if (is_tick) {
            coaster_ride_tick(&ride, &track);
            tick++;
            coaster_ride_query(&ride, &track, 0.0f, &s);
            coaster_envelope_add(&env, &s, dt);
            if (have_log && tick % (uint64_t)c.log_every == 0) {
                log_row(log.f, &s);
                if (log.is_stdout && c.realtime) fflush(stdout);
            }
            if (ride.speed > top) top = ride.speed;
            if (have_gpio) led_set_speed(&led, ride.speed, t_now);
        }
        if (have_gpio) {
            int v[GPIO_MAX_LINES], i;
            led_values(&led, t_now, v);
            for (i = 0; i < c.nlines && !failed; i++)
                if (v[i] != gpio.value[i] && gpio.ops->set(&gpio, i, v[i], t_now, err, sizeof err) != 0) failed = 1;
        }
        if (have_log && ferror(log.f)) {
            snprintf(err, sizeof err, "%s: write error", c.log);
            failed = 2;
        }
    }
    if (have_gpio) gpio.ops->close(&gpio, t_now); /* every line off, released */
    if (have_log) {
        char e2[512];
        if (failed == 2) outfile_abort(&log);
        else if (outfile_commit(&log, e2, sizeof e2) != 0) cli_die(EXIT_RUNTIME, "%s", e2);
    }
    if (failed) cli_die(EXIT_RUNTIME, "%s", err);
    if (!c.quiet) {
        fprintf(stderr, "coaster-ride: %.1f s simulated (%s, bank %s), %llu laps, top speed %.1f m/s%s%s%s\n",
                (double)tick * dt, coaster_mode_name(ride.desc.mode), coaster_bank_name(track.bank_mode),
                (unsigned long long)ride.laps, top, have_log ? ", log " : "", have_log ? c.log : "",
                stop_signal ? " (stopped by signal)" : "");
        report_forces(&env, &track);
    }
    if (c.check && env.outside) {
        if (c.quiet) fprintf(stderr, "coaster-ride: the ride left the force envelope (held %.2f s)\n", env.held_max);
        return EXIT_ENVELOPE;
    }
    return 0;
}
