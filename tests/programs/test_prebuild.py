"""coaster-prebuild as an integrator runs it: track files in, a C file out that compiles and
holds exactly the track the library builds from those files."""
import fcntl
import os
import resource
import signal
import struct
import subprocess
import termios
import time

from harness import BUILD, ROOT, main, one_line_error, prog, run, slow, tmpdir

PRE = prog("coaster-prebuild")
FILES = [os.path.join(ROOT, "data", f"track-{i}.txt") for i in (1, 2, 3)]

CHECK = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coaster.h"
extern const coaster_track coaster_prebuilt_track;
static coaster_track t;
static char buf[65536];
/* The built track's contents against the prebuilt one's, bit for bit: every public field and table. */
static int same(const coaster_track *a, const coaster_track *b)
{
    int s, n = a->count, i;
    coaster_track_desc da = coaster_track_sizes(a), db = coaster_track_sizes(b);
    if (n != b->count || da.steps != db.steps || da.frame_keys != db.frame_keys) return 0;
    if (memcmp(a->cp, b->cp, sizeof a->cp[0] * n) || memcmp(a->lift, b->lift, n) || memcmp(a->bank_fixed, b->bank_fixed, n) ||
        memcmp(a->lift_speed, b->lift_speed, 4u * n) || memcmp(a->bank_deg, b->bank_deg, 4u * n) ||
        memcmp(a->src_line, b->src_line, sizeof(int) * n) || memcmp(a->section, b->section, sizeof a->section[0] * n))
        return 0;
    for (s = 0; s < n; s++) {
        coaster_table x, y;
        if (coaster_track_table(a, s, &x, 0) || coaster_track_table(b, s, &y, 0) || x.start != y.start) return 0;
        if (memcmp(x.x, y.x, 4u * x.count) || memcmp(x.y, y.y, 4u * x.count) || memcmp(x.z, y.z, 4u * x.count) ||
            memcmp(x.tx, y.tx, 4u * x.count) || memcmp(x.ty, y.ty, 4u * x.count) || memcmp(x.tz, y.tz, 4u * x.count) ||
            memcmp(x.arc, y.arc, 4u * x.count))
            return 0;
        for (i = 0; i <= 16; i++) {
            coaster_point p, q;
            if (coaster_track_point(a, s, (float)i / 16.0f, COASTER_POINT_ALL, &p, 0) ||
                coaster_track_point(b, s, (float)i / 16.0f, COASTER_POINT_ALL, &q, 0) || memcmp(&p, &q, sizeof p))
                return 0;
        }
    }
    return coaster_track_length(a) == coaster_track_length(b);
}
int main(int argc, char **argv)
{
    int i;
    coaster_ride r;
    coaster_track_desc d = {3, 0, 0};
    size_t bytes = coaster_track_bytes(&d);
    if (coaster_track_init(&t, malloc(bytes), bytes, &d, 0) != COASTER_OK) return 2;
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        if (coaster_track_parse(&t, argv[i], buf, n, 0) != COASTER_OK) return 3;
    }
    coaster_track_close(&t, NULL);
    if (coaster_track_build(&t, 0) != COASTER_OK) return 4;
    if (coaster_ride_init(&r, &coaster_prebuilt_track, 0, NULL) != COASTER_OK) return 5;
    return !same(&t, &coaster_prebuilt_track);
}
"""


@slow
def test_the_c_file_is_the_built_track():
    d = tmpdir()
    out, main_c, exe = os.path.join(d, "track.c"), os.path.join(d, "main.c"), os.path.join(d, "check")
    r = run([PRE, "-o", out] + FILES)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    with open(main_c, "w") as f:
        f.write(CHECK)
    cc = os.environ.get("CC", "cc")
    lib = os.path.join(BUILD, "libcoaster.a")
    syms = subprocess.run(["nm", lib], capture_output=True, text=True).stdout
    san = ["-fsanitize=address,undefined"] if "__asan_init" in syms else []  # make check-sanitize's build
    subprocess.run([cc, "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", *san, "-I" + os.path.join(ROOT, "lib"),
                    "-o", exe, main_c, out, lib, "-lm"], check=True)
    assert subprocess.run([exe] + FILES).returncode == 0
    # exactly the storage the track needs: its 3 segments' arrays, no more (0.3 emitted 32)
    obj = os.path.join(d, "track.o")
    subprocess.run([cc, "-std=c99", "-I" + os.path.join(ROOT, "lib"), "-c", out, "-o", obj], check=True)
    sizes = {}
    for line in subprocess.run(["nm", "-S", obj], capture_output=True, text=True, check=True).stdout.splitlines():
        f = line.split()
        if len(f) == 4:
            sizes[f[3]] = int(f[1], 16)
    assert sizes["coaster_prebuilt_track__pos_"] == 3 * 3 * 1000 * 4, sizes
    assert sizes["coaster_prebuilt_track__cp"] == 3 * 4 * 12, sizes
    assert sizes["coaster_prebuilt_track__up_key_"] == 3 * 64 * 12, sizes
    # a header of another release (its COASTER_VERSION_NUM) refuses to compile it, saying what to do
    inc = os.path.join(d, "other")
    os.mkdir(inc)
    with open(os.path.join(ROOT, "lib", "coaster.h")) as f:
        text = f.read()
    assert "#define COASTER_VERSION_NUM 400" in text
    with open(os.path.join(inc, "coaster.h"), "w") as f:
        f.write(text.replace("#define COASTER_VERSION_NUM 400", "#define COASTER_VERSION_NUM 500"))
    r = subprocess.run([cc, "-std=c99", "-I" + inc, "-c", out, "-o", os.path.join(d, "x.o")], capture_output=True, text=True)
    assert r.returncode != 0 and "run coaster-prebuild again" in r.stderr, r.stderr


def test_bad_input_keeps_the_old_output():
    d = tmpdir()
    out, bad = os.path.join(d, "track.c"), os.path.join(d, "bad.txt")
    with open(out, "w") as f:
        f.write("keep me\n")
    with open(bad, "w") as f:
        f.write("0 0 0\n1 1 x\n")
    one_line_error(run([PRE, "-o", out, bad]), 2, "bad.txt:2:")
    one_line_error(run([PRE, "-n", "9lives", "-o", out] + FILES), 2, "C identifier")
    one_line_error(run([PRE, "-o", d + "/"] + FILES), 1, "coaster-prebuild:")
    one_line_error(run([PRE]), 2, "no track files")
    with open(out) as f:
        assert f.read() == "keep me\n"


def temps(d):
    return [n for n in os.listdir(d) if n.startswith(".coaster-")]


def test_an_output_that_is_an_input_is_refused():
    d = tmpdir()
    track, keep = os.path.join(d, "t.txt"), open(FILES[0]).read()
    with open(track, "w") as f:
        f.write(keep)
    os.symlink("t.txt", os.path.join(d, "sym.txt"))
    os.link(track, os.path.join(d, "hard.txt"))
    # the same name, another spelling of it, a symlink to it, a hard link to it; and among others
    for out, ins in [("t.txt", ["t.txt"]), ("./t.txt", ["t.txt"]), (track, ["t.txt"]), ("sym.txt", ["t.txt"]),
                     ("hard.txt", ["t.txt"]), ("t.txt", ["sym.txt"]), ("t.txt", [FILES[1], "t.txt", FILES[2]])]:
        one_line_error(run([PRE, "-o", out] + ins, cwd=d), 2, "-o " + out, "an input")
        with open(track) as f:
            assert f.read() == keep, (out, ins)
        assert os.path.islink(os.path.join(d, "sym.txt")) and temps(d) == []
    r = run([PRE, "-o", "other.c", "t.txt"], cwd=d)  # not an input: written
    assert r.returncode == 0 and r.stderr == "", r.stderr


KEYWORDS = ("auto break case char const continue default do double else enum extern float for goto if inline int "
            "long register restrict return short signed sizeof static struct switch typedef union unsigned void "
            "volatile while _Bool _Complex _Imaginary").split()
HEADER_NAMES = ("NULL offsetof size_t ptrdiff_t wchar_t int8_t uint64_t int_least16_t uint_fast32_t intptr_t "
                "uintptr_t intmax_t uintmax_t my_t INT8_MAX INT64_MIN UINT32_MAX INT_LEAST8_MIN UINT_FAST64_MAX "
                "INTPTR_MIN UINTMAX_MAX INT32_C UINTMAX_C SIZE_MAX PTRDIFF_MIN PTRDIFF_MAX SIG_ATOMIC_MAX WCHAR_MIN "
                "WINT_MAX").split()
LIBRARY_NAMES = "coaster_track coaster_version coaster_ride_init coaster_x COASTER_STEPS COASTER_H COASTER_X".split()


def test_names_that_would_not_compile_are_refused():
    assert len(KEYWORDS) == 37
    d = tmpdir()
    out = os.path.join(d, "t.c")
    bad = KEYWORDS + HEADER_NAMES + LIBRARY_NAMES + ["main", "_X", "__x", "_x", "_"]
    for name in bad:
        one_line_error(run([PRE, "-n", name, "-o", out] + FILES), 2, "-n " + name + ": ")
    for name in ["", "9lives", "a-b", "a b", "a\nb", "caf\u00e9"]:
        one_line_error(run([PRE, "-n", name, "-o", out] + FILES), 2, "-n: ", "C identifier")
    assert not os.path.exists(out) and temps(d) == []
    cc = os.environ.get("CC", "cc")
    for name in ["my_track", "track2", "Coaster_ride_x", "coaster", "COASTER", "Int8_t0", "x", "coaster_prebuilt_track"]:
        r = run([PRE, "-n", name, "-o", out] + FILES)
        assert r.returncode == 0 and r.stderr == "", (name, r.stderr)
        r = subprocess.run([cc, "-std=c99", "-pedantic", "-Wall", "-Werror", "-fsyntax-only",
                            "-I" + os.path.join(ROOT, "lib"), out], capture_output=True, text=True)
        assert r.returncode == 0, (name, r.stderr)
        with open(out) as f:
            assert "const coaster_track " + name + " = {" in f.read()


def track_of_size(path, size):
    """track-1.txt padded with comment lines in front to exactly `size` bytes."""
    body = open(FILES[0]).read()
    pad = size - len(body)
    line = "#" + "x" * 98 + "\n"
    text = line * (pad // len(line))
    text += "#" * (pad - len(text) - 1) + "\n" if pad > len(text) else ""
    with open(path, "w") as f:
        f.write(text + body)
    assert os.path.getsize(path) == size


def test_track_files_up_to_a_mebibyte_as_the_other_programs():
    d = tmpdir()
    big, over = os.path.join(d, "big.txt"), os.path.join(d, "over.txt")
    track_of_size(big, 1 << 20)
    track_of_size(over, (1 << 20) + 1)
    r = run([PRE, "-o", os.path.join(d, "big.c"), big, FILES[1], FILES[2]])
    assert r.returncode == 0 and r.stderr == "", r.stderr
    one_line_error(run([PRE, "-o", os.path.join(d, "over.c"), over, FILES[1], FILES[2]]), 2,
                   "over.txt: larger than 1048576 bytes")
    r = run([prog("coaster-ride"), "--track", over, "--track", FILES[1], "--track", FILES[2], "--seconds", "1"])
    one_line_error(r, 2, "over.txt: larger than 1048576 bytes")  # the same limit, the same words


def test_help_and_version_to_a_full_stdout():
    for flag in ["--help", "-h", "--version"]:
        r = run([PRE, flag])
        assert r.returncode == 0 and r.stdout and r.stderr == "", (flag, r.stderr)
        with open("/dev/full", "w") as full:
            r = subprocess.run([PRE, flag], stdout=full, stderr=subprocess.PIPE, text=True, timeout=60)
        one_line_error(r, 1, "coaster-prebuild: stdout: cannot write: No space left on device")


def test_write_errors_name_the_file_and_say_why():
    d = tmpdir()
    one_line_error(run([PRE, "-o", "/dev/full"] + FILES, cwd=d), 1, "coaster-prebuild: /dev/full: ",
                   "No space left on device")
    r = subprocess.run(["sh", "-c", 'exec "$0" -o - "$@" >&-', PRE] + FILES, capture_output=True, text=True,
                       cwd=d, timeout=60)
    one_line_error(r, 1, "coaster-prebuild: stdout: ", "Bad file descriptor")
    assert os.listdir(d) == []


def test_track_errors_say_file_and_line():
    d = tmpdir()
    empty, flat = os.path.join(d, "empty.txt"), os.path.join(d, "flat.txt")
    open(empty, "w").close()
    with open(flat, "w") as f:
        f.write("1 2 3\n" * 4)  # four coinciding points: a track of no length
    one_line_error(run([PRE, empty]), 2, "empty.txt:1: ")
    one_line_error(run([PRE, FILES[0], empty]), 2, "empty.txt:1: ")
    one_line_error(run([PRE, flat]), 2, "flat.txt:1: ", "zero length")


def test_bad_usage_is_one_line():
    for args, needle in [(["--frobnicate"], "unknown option '--frobnicate'"), (["-x"], "unknown option '-x'"),
                         (["-n"], "-n needs a value"), (["--bank"], "--bank needs a value"),
                         (["--bank", "up"], "--bank: 'up' is not auto or none")]:
        r = run([PRE] + FILES + args)
        one_line_error(r, 2, "coaster-prebuild: " + needle)
        assert r.stdout == ""


def no_core():
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def test_a_file_size_limit_is_an_error_not_a_death():
    d = tmpdir()
    out = os.path.join(d, "x.c")
    with open(out, "w") as f:
        f.write("old\n")

    def limit():
        no_core()
        resource.setrlimit(resource.RLIMIT_FSIZE, (65536, 65536))
    r = subprocess.run([PRE, "-o", out] + FILES, capture_output=True, text=True, preexec_fn=limit, timeout=60)
    one_line_error(r, 1, "coaster-prebuild: " + out + ": ", "File too large")
    with open(out) as f:
        assert f.read() == "old\n"
    assert temps(d) == []


SIGNALS = [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGPIPE, signal.SIGUSR1, signal.SIGALRM]


def test_a_signal_while_writing_a_file_keeps_the_old_one():
    """The signal goes as soon as the temporary is seen. However late it lands, the run either
    died by it with the old file whole, or finished first; no temporary is ever left."""
    d = tmpdir()
    out = os.path.join(d, "x.c")
    for sig in SIGNALS * 3:
        with open(out, "w") as f:
            f.write("old\n")
        p = subprocess.Popen([PRE, "-o", out] + FILES, stderr=subprocess.PIPE, preexec_fn=no_core)
        while p.poll() is None:
            if temps(d):
                p.send_signal(sig)
                break
        rc = p.wait(timeout=60)
        stderr = p.stderr.read()
        p.stderr.close()
        with open(out) as f:
            text = f.read()
        assert temps(d) == [], (sig, rc)
        assert rc in (0, -sig) and stderr == b"", (sig, rc, stderr)
        whole_new = text.startswith("/* A built coaster track") and text.rstrip().endswith("};")
        # died by the signal: the old file, or the new one whole if the signal came as it was put in place
        assert whole_new or (rc == -sig and text == "old\n"), (sig, rc, text[:80])


def wait_for_bytes(rd, p, n):
    """Until the FIFO read end `rd` holds `n` bytes from `p` (or p ends, or two minutes pass)."""
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None:
        if struct.unpack("i", fcntl.ioctl(rd, termios.FIONREAD, b"\0" * 4))[0] >= n:
            return
        time.sleep(0.01)


def test_a_signal_ends_a_write_blocked_on_a_fifo():
    """The reader opens the FIFO and never reads: once the pipe is full the program is stuck in
    a write, and each signal must still end it, by that signal."""
    d = tmpdir()
    fifo = os.path.join(d, "fifo")
    os.mkfifo(fifo)
    for sig in SIGNALS:
        rd, p = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK), None
        try:
            # the smallest pipe, so any output fills it whatever the capacities it was built with
            fcntl.fcntl(rd, getattr(fcntl, "F_SETPIPE_SZ", 1031), 4096)
            cap = fcntl.fcntl(rd, getattr(fcntl, "F_GETPIPE_SZ", 1032))
            p = subprocess.Popen([PRE, "-o", fifo] + FILES, stderr=subprocess.PIPE, preexec_fn=no_core)
            wait_for_bytes(rd, p, cap)
            assert p.poll() is None, (sig, p.returncode, p.stderr.read())
            p.send_signal(sig)
            rc = p.wait(timeout=60)
            assert rc == -sig and p.stderr.read() == b"", (sig, rc)
            p.stderr.close()
        finally:
            if p and p.poll() is None:
                p.kill()
                p.wait()
            os.close(rd)
    assert sorted(os.listdir(d)) == ["fifo"]


def test_a_signal_ignored_from_the_start_stays_ignored():
    """As under nohup: SIGHUP ignored by the parent does not end the run; SIGTERM still does."""
    d = tmpdir()
    fifo = os.path.join(d, "fifo")
    os.mkfifo(fifo)
    rd, p = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK), None

    def ignore_hup():
        no_core()
        signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:
        p = subprocess.Popen([PRE, "-o", fifo] + FILES, stderr=subprocess.PIPE, preexec_fn=ignore_hup)
        wait_for_bytes(rd, p, 1)  # past the start, where the signals are set up
        p.send_signal(signal.SIGHUP)
        time.sleep(1)  # a program that took it would be gone by now (nothing here can fail from slowness)
        assert p.poll() is None, p.returncode
        p.send_signal(signal.SIGTERM)
        assert p.wait(timeout=60) == -signal.SIGTERM
        p.stderr.close()
    finally:
        if p and p.poll() is None:
            p.kill()
            p.wait()
        os.close(rd)


if __name__ == "__main__":
    main(globals())
