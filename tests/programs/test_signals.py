"""The signal matrix: SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE (sent), SIGUSR1, SIGALRM, and
SIGXFSZ through the file-size limit, against every output a program writes: coaster-ride's
--log and --gpio-trace, coaster-render's --out, coaster-view's --save and --screenshot (under
Xvfb), each as a regular file with an old file there and as a FIFO whose reader opens it and
never reads (the program is then blocked mid-write, deterministically). Whatever the signal and
wherever it lands: no temporary is left, every old file is either as it was or wholly new, and
the program ends as documented:
  - coaster-ride, SIGHUP/SIGINT/SIGTERM: exit 0 with the outputs finished (to a FIFO nobody
    reads: exit 1 after the grace, one line, the FIFO holding whole rows only);
  - every other signal, and every signal for coaster-render and coaster-view: death by it;
  - past ulimit -f: exit 1, "File too large", the old file kept.
Conditions are polled with generous timeouts; nothing assumes a program got somewhere after a
fixed sleep."""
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

from harness import ROOT, big_track, main, prog, slow, tmpdir, write
from xvfb import Xvfb

RIDE, RENDER, VIEW = prog("coaster-ride"), prog("coaster-render"), prog("coaster-view")
SIGNALS = [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGPIPE, signal.SIGUSR1, signal.SIGALRM]
RIDE_STOPS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
OLD = "old\n"
LOG_FIELDS, TRACE_FIELDS = 21, 3
results = []  # (case, signal name, outcome) for the table printed at the end


def no_core():
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def limited(nbytes):
    def pre():
        no_core()
        resource.setrlimit(resource.RLIMIT_FSIZE, (nbytes, nbytes))
    return pre


def temps(d):
    return glob.glob(os.path.join(d, ".coaster-*"))


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


def in_fifo(fd):
    return struct.unpack("i", fcntl.ioctl(fd, termios.FIONREAD, b"\0" * 4))[0]


def drain(fd):
    data = b""
    while True:
        try:
            chunk = os.read(fd, 65536)
        except BlockingIOError:
            return data
        if not chunk:
            return data
        data += chunk


def whole_csv(text, fields):
    lines = text.split("\n")
    return text.endswith("\n") and lines[0].startswith("time_s,") and all(len(x.split(",")) == fields for x in lines[:-1])


def whole_png(data):
    return data.startswith(b"\x89PNG\r\n\x1a\n") and data.endswith(b"IEND\xaeB`\x82")


def name(sig):
    return "SIGXFSZ" if sig == "XFSZ" else signal.Signals(sig).name


def signalled(args, sig, ready, env=None, timeout=120):
    """Start the program, wait until ready() (or it ends, or `timeout`), send `sig`; returns
    (was it running when signalled, exit status, stderr, seconds from the signal to the end)."""
    p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT,
                         preexec_fn=no_core)
    try:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and p.poll() is None and not ready():
            time.sleep(0.002)
        alive = p.poll() is None
        t0 = time.monotonic()
        if alive:
            p.send_signal(sig)
        err = p.communicate(timeout=120)[1]
        return alive, p.returncode, err, time.monotonic() - t0
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()


def record(case, sig, problems):
    results.append((case, name(sig), "ok" if not problems else "; ".join(problems)))
    return problems


def expect_end(case, sig, alive, rc, err, took, d, stops_with=None):
    """The common checks: it was running, it ended in time as documented, no temporary."""
    problems = []
    if not alive:
        problems.append(f"ended before the signal (exit {rc}): {err.strip()[-200:]}")
    want = stops_with if stops_with is not None and sig in RIDE_STOPS else -sig
    if rc != want:
        problems.append(f"exit {rc}, wanted {want}: {err.strip()[-300:]}")
    if took > 30:
        problems.append(f"took {took:.1f} s after the signal")
    if temps(d):
        problems.append(f"temporaries left: {temps(d)}")
    return problems


# ---- coaster-ride ----------------------------------------------------------------------------

def ride_regular(flag, fields):
    failures = []
    for sig in SIGNALS:
        d = tmpdir()
        out = write(os.path.join(d, "out.csv"), OLD)
        args = [RIDE, "--realtime", "--seconds", "1e6", "--quiet", flag, out]
        if flag == "--gpio-trace":
            args[1:1] = ["--gpio-chip", "stub"]
        alive, rc, err, took = signalled(args, sig, lambda: bool(temps(d)))
        problems = expect_end(f"ride {flag} file", sig, alive, rc, err, took, d, stops_with=0)
        text = read(out)
        if sig in RIDE_STOPS and not whole_csv(text, fields):
            problems.append(f"not a whole new file: {text[-120:]!r}")
        if sig not in RIDE_STOPS and text != OLD:
            problems.append("the old file was not kept")
        failures += record(f"coaster-ride {flag} FILE", sig, problems)
    d = tmpdir()
    out = write(os.path.join(d, "out.csv"), OLD)
    args = [RIDE, "--seconds", "3000" if flag == "--gpio-trace" else "120", "--quiet", flag, out]
    if flag == "--gpio-trace":
        args[1:1] = ["--gpio-chip", "stub"]
    r = subprocess.run(args, capture_output=True, text=True, preexec_fn=limited(65536), timeout=300, cwd=ROOT)
    failures += record(f"coaster-ride {flag} FILE", "XFSZ", file_too_large(r, out, d))
    return failures


def file_too_large(r, out, d):
    problems = []
    lines = r.stderr.strip().splitlines()
    if r.returncode != 1 or len(lines) != 1 or "File too large" not in lines[0] or out not in lines[0]:
        problems.append(f"exit {r.returncode}: {r.stderr.strip()[-300:]}")
    if read(out, "rb") != OLD.encode():
        problems.append("the old file was not kept")
    if temps(d):
        problems.append(f"temporaries left: {temps(d)}")
    return problems


def ride_fifo(flag, fields):
    failures = []
    for sig in SIGNALS:
        d = tmpdir()
        fifo = os.path.join(d, "out.fifo")
        os.mkfifo(fifo)
        rd = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
        try:
            fcntl.fcntl(rd, getattr(fcntl, "F_SETPIPE_SZ", 1031), 4096)  # one page: full at the first piece
            args = [RIDE, "--seconds", "1e5", "--quiet", flag, fifo]
            if flag == "--gpio-trace":
                args[1:1] = ["--gpio-chip", "stub"]
            alive, rc, err, took = signalled(args, sig, lambda: in_fifo(rd) > 0)
            data = drain(rd).decode()
        finally:
            os.close(rd)
        problems = expect_end(f"ride {flag} fifo", sig, alive, rc, err, took, d, stops_with=1)
        if sig in RIDE_STOPS and "did not take the rest" not in err:
            problems.append(f"no word of the reader: {err.strip()[-200:]}")
        if not whole_csv(data, fields):
            problems.append(f"the FIFO got part of a row: {data[-120:]!r}")
        if not stat.S_ISFIFO(os.stat(fifo).st_mode):
            problems.append("the FIFO is no longer a FIFO")
        failures += record(f"coaster-ride {flag} FIFO (not read)", sig, problems)
    return failures


def test_ride_log():
    failures = ride_regular("--log", LOG_FIELDS) + ride_fifo("--log", LOG_FIELDS)
    assert not failures, failures


def test_ride_gpio_trace():
    failures = ride_regular("--gpio-trace", TRACE_FIELDS) + ride_fifo("--gpio-trace", TRACE_FIELDS)
    assert not failures, failures


# ---- coaster-render --------------------------------------------------------------------------

@slow
def test_render_out():
    failures = []
    for sig in SIGNALS:
        d = tmpdir()
        olds = [write(os.path.join(d, f"f{i:06d}.png"), OLD) for i in range(4)]
        args = [RENDER, "--size", "320x180", "--frames", "100000", "--fps", "30", "--out", os.path.join(d, "f%06d.png")]
        # a frame's temporary exists only while it is written: signalled then if it is seen, else anyway
        alive, rc, err, took = signalled(args, sig, lambda: bool(temps(d)), timeout=60)
        problems = expect_end("render", sig, alive, rc, err, took, d)
        for f in sorted(glob.glob(os.path.join(d, "f*.png"))):
            data = read(f, "rb")
            if not (whole_png(data) or (f in olds and data == OLD.encode())):
                problems.append(f"{os.path.basename(f)} is neither the old file nor a whole picture")
        failures += record("coaster-render --out FILE", sig, problems)
    d = tmpdir()
    out = write(os.path.join(d, "x.png"), OLD)
    r = subprocess.run([RENDER, "--size", "640x360", "--out", out], capture_output=True, text=True,
                       preexec_fn=limited(8192), timeout=300, cwd=ROOT)
    failures += record("coaster-render --out FILE", "XFSZ", file_too_large(r, out, d))
    for sig in SIGNALS:
        d = tmpdir()
        fifo = os.path.join(d, "out.fifo")
        os.mkfifo(fifo)
        rd = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
        try:
            fcntl.fcntl(rd, getattr(fcntl, "F_SETPIPE_SZ", 1031), 4096)
            alive, rc, err, took = signalled([RENDER, "--size", "640x360", "--out", fifo], sig, lambda: in_fifo(rd) > 0)
        finally:
            os.close(rd)
        problems = expect_end("render fifo", sig, alive, rc, err, took, d)
        failures += record("coaster-render --out FIFO (not read)", sig, problems)
    assert not failures, failures


# ---- coaster-view ----------------------------------------------------------------------------

def view_env(display):
    env = dict(os.environ, DISPLAY=display)
    if "COASTER_VIEW_ASAN_OPTIONS" in env:  # under check-sanitize: the window's leak check is off
        env["ASAN_OPTIONS"] = env["COASTER_VIEW_ASAN_OPTIONS"]
    return env


def view_files(env):
    """--save and script screenshots into regular files, one each frame: signalled once a
    temporary is seen (or both were written once)."""
    failures = []
    # what Ctrl+S writes of the default track, unedited: its three files' text, one after another
    saved = "".join(read(os.path.join(ROOT, "data", f"track-{k}.txt")) for k in (1, 2, 3))
    for sig in SIGNALS:
        d = tmpdir()
        save, shot = write(os.path.join(d, "s.txt"), OLD), write(os.path.join(d, "p.png"), OLD)
        script = write(os.path.join(d, "script.txt"),
                       "".join(f"{n} key ctrl+s\n{n} screenshot {shot}\n" for n in range(1, 2000)))
        args = [VIEW, "--size", "320x180", "--frames", "100000", "--frame-dt", "0.0166667", "--script", script, "--save", save]
        both = [False]

        def ready():
            both[0] = both[0] or (read(save) != OLD and read(shot, "rb") != OLD.encode())
            return bool(temps(d)) or both[0]
        alive, rc, err, took = signalled(args, sig, ready, env=env)
        problems = expect_end("view", sig, alive, rc, err, took, d)
        if read(save) not in (OLD, saved):
            problems.append("--save is neither the old file nor the whole track")
        data = read(shot, "rb")
        if not (data == OLD.encode() or whole_png(data)):
            problems.append("the screenshot is neither the old file nor a whole picture")
        failures += record("coaster-view --save, screenshot FILE", sig, problems)
    d = tmpdir()
    save, shot = write(os.path.join(d, "s.txt"), OLD), write(os.path.join(d, "p.png"), OLD)
    script = write(os.path.join(d, "script.txt"), "1 key ctrl+s\n")
    r = subprocess.run([VIEW, "--size", "320x180", "--frames", "3", "--script", script, "--save", save, "--screenshot", shot],
                       capture_output=True, text=True, preexec_fn=limited(200), env=env, timeout=300, cwd=ROOT)
    lines = r.stderr.strip().splitlines()
    problems = [] if r.returncode == 1 and len(lines) == 2 and all("File too large" in x for x in lines) else [
        f"exit {r.returncode}: {r.stderr.strip()[-300:]}"]
    problems += [f"{f} was not kept" for f in (save, shot) if read(f) != OLD] + ([f"temporaries: {temps(d)}"] if temps(d) else [])
    failures += record("coaster-view --save, screenshot FILE", "XFSZ", problems)
    return failures


def view_fifo(env, which):
    failures = []
    for sig in SIGNALS:
        d = tmpdir()
        fifo = os.path.join(d, "out.fifo")
        os.mkfifo(fifo)
        if which == "--save":
            args = [VIEW, "--track", big_track(d), "--frames", "100000", "--script", write(os.path.join(d, "s.txt"), "1 key ctrl+s\n"),
                    "--save", fifo]
        else:
            args = [VIEW, "--size", "640x360", "--frames", "2", "--screenshot", fifo]
        rd = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
        try:
            fcntl.fcntl(rd, getattr(fcntl, "F_SETPIPE_SZ", 1031), 4096)
            alive, rc, err, took = signalled(args, sig, lambda: in_fifo(rd) > 0, env=env)
            data = drain(rd)
        finally:
            os.close(rd)
        problems = expect_end("view fifo", sig, alive, rc, err, took, d)
        if which == "--save" and not data.endswith(b"\n"):
            problems.append(f"the FIFO got part of a line: {data[-80:]!r}")
        failures += record(f"coaster-view {which} FIFO (not read)", sig, problems)
    return failures


@slow
def test_view_save_and_screenshot():
    with Xvfb() as x:
        env = view_env(x.display)
        failures = view_files(env) + view_fifo(env, "--save") + view_fifo(env, "--screenshot")
    assert not failures, failures


def test_zz_the_matrix():
    """Prints the table of every case run above (the tests before this one fill it)."""
    cases = []
    for case, _, _ in results:
        if case not in cases:
            cases.append(case)
    sigs = [name(s) for s in SIGNALS] + ["SIGXFSZ"]
    print("  %-44s %s" % ("", " ".join("%-7s" % s[3:] for s in sigs)))
    for case in cases:
        row = {s: o for c, s, o in results if c == case}
        print("  %-44s %s" % (case, " ".join("%-7s" % ("ok" if row.get(s) == "ok" else "-" if s not in row else "FAIL")
                                              for s in sigs)))
    bad = [r for r in results if r[2] != "ok"]
    assert not bad, bad


if __name__ == "__main__":
    main(globals())
