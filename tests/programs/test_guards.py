"""Hostile round three through the programs: outputs checked before the work (script
screenshots, --save), inputs that are not regular files, the file-size limit, a reader that
leaves or stops reading, one output per stream, frame patterns, strict decimal flags, help to a
full stdout, long data paths. Special files are temporary nodes made here (mknod, mkfifo), never
the machine's own /dev."""
import fcntl
import glob
import os
import resource
import signal
import stat
import struct
import subprocess
import termios
import time

from harness import ROOT, main, one_line_error, prog, run, tmpdir, write, big_track
from xvfb import Xvfb

RIDE, RENDER, VIEW, PRE = prog("coaster-ride"), prog("coaster-render"), prog("coaster-view"), prog("coaster-prebuild")
DATA = os.path.join(ROOT, "data")
DEFAULT = [os.path.join(DATA, f"track-{i}.txt") for i in (1, 2, 3)]
TRACKS = ["--track", DEFAULT[0], "--track", DEFAULT[1], "--track", DEFAULT[2]]


def view_env(display, **extra):
    env = dict(os.environ, DISPLAY=display, **extra)
    if "COASTER_VIEW_ASAN_OPTIONS" in env:  # under check-sanitize: the window's leak check is off
        env["ASAN_OPTIONS"] = env["COASTER_VIEW_ASAN_OPTIONS"]
    return env


def leftovers(d):
    return glob.glob(os.path.join(d, ".coaster-*"))


def device(d, name, minor):
    path = os.path.join(d, name)
    os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
    return path


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


def copy_of(d, src, name):
    return write(os.path.join(d, name), read(src))


def limited(nbytes):
    def pre():
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        resource.setrlimit(resource.RLIMIT_FSIZE, (nbytes, nbytes))
    return pre


def in_fifo(fd):
    return struct.unpack("i", fcntl.ioctl(fd, termios.FIONREAD, b"\0" * 4))[0]


def stalled_reader(fifo):
    """Open the FIFO for reading and never read; the pipe shrunk to one page, full at once."""
    rd = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    fcntl.fcntl(rd, getattr(fcntl, "F_SETPIPE_SZ", 1031), 4096)
    return rd


def wait_for(cond, p, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and p.poll() is None and not cond():
        time.sleep(0.01)
    return cond()


# ---- 2, 3: the viewer's outputs are checked before the window ----------------------------

def test_script_screenshots_are_outputs_like_the_others():
    d = tmpdir()
    mine = copy_of(d, DEFAULT[0], "t.txt")
    tracks = ["--track", mine, "--track", DEFAULT[1], "--track", DEFAULT[2]]
    script = os.path.join(d, "s.txt")
    cases = [
        (tracks, mine, 2, "an input"),
        ([], DEFAULT[1], 2, "the default track's track-2.txt"),
        ([], script, 2, "the script"),
        ([], os.path.join(d, "x.jpg"), 2, "only PNG"),
        (["--save", os.path.join(d, "sv.txt")], os.path.join(d, "sv.txt"), 2, "--save name the same file"),
        (["--save-track", os.path.join(d, "st.png")], os.path.join(d, "st.png"), 2, "--save-track name the same file"),
        (["--screenshot", os.path.join(d, "last.png")], os.path.join(d, "last.png"), 2, "--screenshot name the same file"),
        ([], os.path.join(d, "nodir", "y.png"), 1, "cannot create"),
    ]
    with Xvfb() as x:
        env = view_env(x.display)
        for args, shot, code, needle in cases:
            write(script, f"1 key K\n2 screenshot {shot}\n")
            r = run([VIEW, "--frames", "3", "--script", script, *args], env=env)
            one_line_error(r, code, f"{script}:2: screenshot", needle)
        assert read(mine) == read(DEFAULT[0]) and read(script).startswith("1 key K")
        for name in ("x.jpg", "sv.txt", "st.png", "last.png"):
            assert not os.path.exists(os.path.join(d, name)), name
        write(script, "2 screenshot -\n")  # stdout is an output too
        one_line_error(run([VIEW, "--frames", "3", "--script", script, "--save-track", "-"], env=env), 2,
                       "would both write to stdout")


def test_view_outputs_fail_at_the_start():
    d = tmpdir()
    script = write(os.path.join(d, "s.txt"), "1 key ctrl+s\n")
    mine = copy_of(d, DEFAULT[0], "t.txt")
    with Xvfb() as x:
        env = view_env(x.display)
        one_line_error(run([VIEW, "--frames", "2", "--script", script, "--screenshot", script], env=env), 2,
                       "--screenshot", "the script")
        one_line_error(run([VIEW, "--frames", "2", "--script", script, "--save", script], env=env), 2, "--save", "the script")
        one_line_error(run([VIEW, "--frames", "2", "--script", script, "--save-track", script], env=env), 2, "the script")
        assert read(script) == "1 key ctrl+s\n"
        same = os.path.join(d, "same.png")
        one_line_error(run([VIEW, "--frames", "2", "--save", same, "--screenshot", same], env=env), 2, "same file")
        one_line_error(run([VIEW, "--frames", "2", "--save", same, "--save-track", same], env=env), 2, "same file")
        assert not os.path.exists(same)
        t0 = time.monotonic()
        one_line_error(run([VIEW, "--frames", "100000", "--save", "/nonexistent/x.txt"], env=env), 1, "cannot create")
        one_line_error(run([VIEW, "--frames", "100000", "--save", d], env=env), 1, "is a directory")
        assert time.monotonic() - t0 < 60  # refused at the start, not after 100000 frames
        # the default --save is no output asked for: --save-track may take its name; not the script
        r = run([VIEW, "--frames", "2", "--save-track", "coaster-track.txt"], env=env, cwd=d)
        assert r.returncode == 0 and read(os.path.join(d, "coaster-track.txt")).startswith("# coaster track"), r.stderr
        write(os.path.join(d, "coaster-track.txt"), "1 key K\n")
        one_line_error(run([VIEW, "--frames", "2", "--script", "coaster-track.txt"], env=env, cwd=d), 2, "--save", "the script")
        # --save may name a track file: that is how an edited track is kept (here the three files'
        # text, one after another: nothing was edited)
        whole = read(mine) + read(DEFAULT[1]) + read(DEFAULT[2])
        r = run([VIEW, "--frames", "2", "--track", mine, "--track", DEFAULT[1], "--track", DEFAULT[2],
                 "--script", script, "--save", mine], env=env)
        assert r.returncode == 0 and read(mine) == whole, r.stderr


# ---- 4: inputs that are not regular files ----------------------------------------------------

def data_dir(d, name):
    dd = os.path.join(d, name)
    os.mkdir(dd)
    for i in (1, 2, 3):
        copy_of(dd, DEFAULT[i - 1], f"track-{i}.txt")
    return dd


def test_a_teapot_that_is_not_a_regular_file_is_refused_at_once():
    d = tmpdir()
    fifo_dir, zero_dir, big_dir = data_dir(d, "fifo"), data_dir(d, "zero"), data_dir(d, "big")
    os.mkfifo(os.path.join(fifo_dir, "teapot.bpt"))
    os.symlink(device(d, "zero.dev", 5), os.path.join(zero_dir, "teapot.bpt"))
    with open(os.path.join(big_dir, "teapot.bpt"), "w") as f:
        f.write("1\n" * (1 << 20))
    with Xvfb() as x:
        for dd, needle in ((fifo_dir, "not a regular file"), (zero_dir, "not a regular file"), (big_dir, "larger than")):
            t0 = time.monotonic()
            one_line_error(run([RENDER, "--size", "64x36", "--out", os.path.join(d, "x.png")], timeout=60,
                               env=dict(os.environ, COASTER_DATA=dd)), 1, "teapot.bpt", needle)
            one_line_error(run([VIEW, "--frames", "2"], timeout=60, env=view_env(x.display, COASTER_DATA=dd)), 1,
                           "teapot.bpt", needle)
            assert time.monotonic() - t0 < 60
    assert not os.path.exists(os.path.join(d, "x.png"))


def test_outputs_may_not_name_the_teapot():
    d = tmpdir()
    dd = data_dir(d, "data")
    pot = copy_of(dd, os.path.join(DATA, "teapot.bpt"), "teapot.bpt")
    env = dict(os.environ, COASTER_DATA=dd)
    one_line_error(run([RENDER, "--size", "64x36", "--out", pot], env=env), 2, "the teapot")
    one_line_error(run([RENDER, "--size", "64x36", "--save-track", pot], env=env), 2, "the teapot")
    assert read(pot) == read(os.path.join(DATA, "teapot.bpt"))


# ---- 5: a stop while a FIFO's reader does not read ------------------------------------------

def test_a_stop_ends_writes_blocked_on_a_fifo():
    d = tmpdir()
    fifo = os.path.join(d, "out.fifo")
    os.mkfifo(fifo)
    cases = [
        ([RIDE, "--seconds", "1e5", "--quiet", "--log", fifo], 1),
        ([RIDE, "--seconds", "1e5", "--quiet", "--gpio-chip", "stub", "--gpio-trace", fifo], 1),
        ([RIDE, "--track", big_track(d), "--seconds", "1", "--quiet", "--save-track", fifo, "--log", os.path.join(d, "l.csv")], 1),
        ([RENDER, "--size", "3840x2160", "--out", fifo], -signal.SIGTERM),
    ]
    for args, code in cases:
        rd, p = stalled_reader(fifo), None
        try:
            p = subprocess.Popen(args, stderr=subprocess.PIPE, text=True, cwd=ROOT)
            assert wait_for(lambda: in_fifo(rd) > 0, p), (args, p.returncode)
            assert p.poll() is None, (args, p.returncode, p.stderr.read())
            p.send_signal(signal.SIGTERM)
            t0 = time.monotonic()
            err = p.communicate(timeout=60)[1]
            took = time.monotonic() - t0
        finally:
            if p and p.poll() is None:  # (a program that did not stop fails the test, and goes)
                p.kill()
                p.wait()
            os.close(rd)
        assert p.returncode == code, (args, p.returncode, err)
        assert took < 10, (args, took)  # within a second by design; generous for a busy machine
        if code == 1:
            assert err.count("\n") == 1 and "did not take the rest" in err, err
    assert not leftovers(d) and not os.path.exists(os.path.join(d, "l.csv")), os.listdir(d)


# ---- 6: the file-size limit ----------------------------------------------------------------

def test_a_file_size_limit_is_a_write_error():
    d = tmpdir()
    log, trace, png, frame1, save, shot = (os.path.join(d, n) for n in ("x.csv", "t.csv", "x.png", "f0001.png", "s.txt",
                                                                      "v.png"))
    for f in (log, trace, png, frame1, save, shot):
        write(f, "old\n")
    script = write(os.path.join(d, "ctrl-s.txt"), "1 key ctrl+s\n")
    cases = [
        ([RIDE, "--seconds", "120", "--quiet", "--log", log], 65536, log),
        ([RIDE, "--seconds", "3000", "--quiet", "--gpio-chip", "stub", "--gpio-trace", trace], 65536, trace),
        ([RENDER, "--size", "640x360", "--out", png], 8192, png),
        ([RENDER, "--size", "640x360", "--frames", "3", "--out", os.path.join(d, "f%04d.png")], 8192, "f000"),
    ]
    for args, limit, name in cases:
        r = subprocess.run(args, capture_output=True, text=True, preexec_fn=limited(limit), timeout=300, cwd=ROOT)
        one_line_error(r, 1, name, "File too large")
    with Xvfb() as x:
        env = view_env(x.display)
        r = subprocess.run([VIEW, "--frames", "3", "--size", "320x180", "--screenshot", shot, "--script", script, "--save",
                            save], capture_output=True, text=True, preexec_fn=limited(200), env=env, timeout=120)
        assert r.returncode == 1, r.stderr
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 2 and all("File too large" in x for x in lines), r.stderr
        assert save in lines[0] and shot in lines[1], r.stderr
    for f in (log, trace, png, frame1, save, shot):
        assert read(f) == "old\n", f
    assert not leftovers(d), leftovers(d)


# ---- 7: a reader that leaves ----------------------------------------------------------------

def test_a_reader_leaving_is_a_write_error():
    d = tmpdir()
    trace = write(os.path.join(d, "t.csv"), "old\n")
    p = subprocess.Popen([RIDE, "--seconds", "60", "--log", "-", "--gpio-chip", "stub", "--gpio-trace", trace],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    p.stdout.read(10)  # as `| head -c 10` does
    p.stdout.close()
    err = p.communicate(timeout=120)[1]
    one_line_error(subprocess.CompletedProcess(p.args, p.returncode, "", err), 1, "stdout: cannot write", "Broken pipe")
    assert read(trace) == "old\n" and not leftovers(d)
    # the same through a FIFO: its reader reads a little, then leaves
    fifo = os.path.join(d, "log.fifo")
    os.mkfifo(fifo)
    p = subprocess.Popen([RIDE, "--seconds", "60", "--log", fifo, "--quiet"], stderr=subprocess.PIPE, text=True, cwd=ROOT)
    with open(fifo, "rb") as f:
        f.read(10)
    err = p.communicate(timeout=120)[1]
    one_line_error(subprocess.CompletedProcess(p.args, p.returncode, "", err), 1, fifo, "Broken pipe")


# ---- 9: one output per stream ---------------------------------------------------------------

def test_two_outputs_on_stdout_are_refused():
    stub = ["--gpio-chip", "stub"]
    for args in (["--log", "-", *stub, "--gpio-trace", "-"], ["--log", "-", "--save-track", "-"],
                 [*stub, "--gpio-trace", "-", "--save-track", "-"]):
        r = run([RIDE, "--seconds", "1", *args])
        one_line_error(r, 2, "would both write to stdout")
        assert r.stdout == ""
    for args in (["--out", "-", "--save-track", "-"], ["--save-track", "-", "--print-car"],
                 ["--save-track", "-", "--print-supports"], ["--out", "-", "--print-car"]):
        r = run([RENDER, "--size", "64x36", *args])
        one_line_error(r, 2, "would both write to stdout")
        assert r.stdout == ""
    with Xvfb() as x:
        env = view_env(x.display)
        one_line_error(run([VIEW, "--frames", "2", "--screenshot", "-", "--save-track", "-"], env=env), 2,
                       "would both write to stdout")
        one_line_error(run([VIEW, "--frames", "2", "--save", "-", "--save-track", "-"], env=env), 2,
                       "would both write to stdout")


# ---- 10: frame patterns ---------------------------------------------------------------------

def test_every_frame_gets_its_own_name():
    d = tmpdir()
    for pattern, code, needle in (("f%99999999999d.png", 2, "wider than 255"), ("f%256d.png", 2, "wider than 255"),
                                  ("f%255d.png", 1, "File name too long"), ("f%d%d.png", 2, "one %d field"),
                                  ("f%s.png", 2, "other than %d"), ("f%%d.png", 2, "one %d field"),
                                  ("f%ld.png", 2, "other than %d"), ("f%.png", 2, "other than %d")):
        r = run([RENDER, "--size", "64x36", "--frames", "2", "--out", os.path.join(d, pattern)])
        one_line_error(r, code, needle)
    assert os.listdir(d) == []
    r = run([RENDER, "--size", "64x36", "--frames", "2", "--out", os.path.join(d, "f%03d.png")])
    assert r.returncode == 0 and sorted(os.listdir(d)) == ["f000.png", "f001.png"], r.stderr


# ---- 13: decimal numbers only; help and version to a full stdout ------------------------------

def test_number_flags_are_decimal_only():
    for args, needle in ((["--pwm-hz", "0x10"], "--pwm-hz"), (["--gpio-chip", "stub", "--gpio-lines", " 1"], "--gpio-lines"),
                         (["--gpio-chip", "stub", "--gpio-lines", "1, 2"], "--gpio-lines"),
                         (["--gpio-chip", "stub", "--gpio-lines", "0x11"], "--gpio-lines"),
                         (["--seconds", " 1"], "--seconds"), (["--seconds", "1 "], "--seconds"),
                         (["--seconds", "inf"], "--seconds"), (["--seconds", "nan"], "--seconds"),
                         (["--seconds", "0x1p3"], "--seconds"), (["--log-every", " 5"], "--log-every"),
                         (["--log-every", "0x5"], "--log-every"), (["--speed", "1e"], "--speed"),
                         (["--max-speed", "1."], None), (["--rate", ".5e1"], None)):
        r = run([RIDE, "--seconds", "0.5", "--quiet", *args] if args[0] != "--seconds" else [RIDE, "--quiet", *args])
        if needle is None:
            assert r.returncode == 0, (args, r.stderr)
        else:
            one_line_error(r, 2, needle, "decimal")
    for args in (["--time", " 1"], ["--fps", "0x1e"], ["--frames", "+0x2"], ["--size", " 64x36"], ["--size", "64x 36"],
                 ["--size", "0x40x36"], ["--size", "64x36 "]):
        one_line_error(run([RENDER, *args]), 2, args[0])
    with Xvfb() as x:
        one_line_error(run([VIEW, "--frames", " 2"], env=view_env(x.display)), 2, "--frames", "decimal")


def test_help_and_version_to_a_full_stdout():
    d = tmpdir()
    full = device(d, "full", 7)
    with Xvfb() as x:
        env = view_env(x.display)
        for p in (RIDE, RENDER, VIEW, PRE):
            for flag in ("--help", "--version"):
                with open(full, "w") as out:
                    r = subprocess.run([p, flag], stdout=out, stderr=subprocess.PIPE, text=True, env=env, timeout=60)
                one_line_error(r, 1, "stdout: cannot write", "No space left on device")
                assert run([p, flag], env=env).returncode == 0


# ---- 16: a long data path keeps the reason ---------------------------------------------------

def test_a_long_data_path_keeps_the_reason():
    d = tmpdir()
    deep = d
    while len(deep) < 3800:
        deep = os.path.join(deep, "d" * 200)
    os.makedirs(deep)
    one_line_error(run([RENDER, "--size", "64x36", "--out", os.path.join(d, "x.png")], env=dict(os.environ, COASTER_DATA=deep)),
                   2, "track-1.txt: No such file or directory")
    for i in (1, 2, 3):
        copy_of(deep, DEFAULT[i - 1], f"track-{i}.txt")
    r = run([RENDER, "--size", "64x36", "--out", os.path.join(d, "x.png")], env=dict(os.environ, COASTER_DATA=deep))
    one_line_error(r, 1, "teapot.bpt: No such file or directory", "...")
    assert len(r.stderr) < 600, r.stderr
    one_line_error(run([RIDE, "--seconds", "1", "--log", os.path.join(deep, "no", "x.csv")]), 1, "x.csv: cannot create")


if __name__ == "__main__":
    main(globals())
