"""coaster-render --video: the frames piped to ffmpeg, the file put in place only when ffmpeg
succeeds; an existing video is never left half-written, a signal leaves no temporary and no
ffmpeg; the progress line on stderr. Skipped (with a line saying so) without ffmpeg and ffprobe."""
import json
import os
import pty
import re
import shutil
import signal
import subprocess
import threading
import time

from harness import main, one_line_error, prog, run, slow, tmpdir

RENDER = prog("coaster-render")
HAVE = shutil.which("ffmpeg") and shutil.which("ffprobe")
SMALL = ["--frames", "30", "--fps", "30", "--size", "320x180"]
CIRCLE = ("20 2 0\n20 2 11.05\n11.05 2 20\n0 2 20\n0 2 20\n-11.05 2 20\n-20 2 11.05\n-20 2 0\n"
          "-20 2 0\n-20 2 -11.05\n-11.05 2 -20\n0 2 -20\n0 2 -20\n11.05 2 -20\n20 2 -11.05\n20 2 0\n")
PROGRESS = re.compile(r"coaster-render: (frame \d+ of \d+, \d+\.\d s left|\d+ frames in \d+\.\d s)$")


def needs_ffmpeg(fn):
    def wrapped():
        if not HAVE:
            print(f"[SKIP] {fn.__name__}: ffmpeg or ffprobe is not installed (tools/deps installs them)")
            return
        fn()
    wrapped.__name__ = fn.__name__
    wrapped.slow = getattr(fn, "slow", False)
    return wrapped


def probe(path):
    r = run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=codec_name,width,height,r_frame_rate,nb_read_frames", "-of", "json", path])
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)["streams"][0]


def quiet_or_progress(err):
    bad = [line for line in err.splitlines() if not PROGRESS.match(line)]
    assert not bad, f"stderr: {err!r}"


def fake_ffmpeg(d, body):
    """A directory whose ffmpeg is a shell script, to put first on PATH."""
    fake = os.path.join(d, "fake")
    os.makedirs(fake, exist_ok=True)
    with open(os.path.join(fake, "ffmpeg"), "w") as f:
        f.write("#!/bin/sh\n" + body)
    os.chmod(os.path.join(fake, "ffmpeg"), 0o755)
    return dict(os.environ, PATH=fake + os.pathsep + os.environ.get("PATH", "/usr/bin:/bin"))


@needs_ffmpeg
def test_mp4():
    d = tmpdir()
    out = os.path.join(d, "out.mp4")
    r = run([RENDER, "--video", out, *SMALL])
    assert r.returncode == 0, r.stderr
    quiet_or_progress(r.stderr)
    s = probe(out)
    assert (s["codec_name"], s["width"], s["height"], s["r_frame_rate"], s["nb_read_frames"]) == \
        ("h264", 320, 180, "30/1", "30"), s
    assert os.listdir(d) == ["out.mp4"]  # no temporary beside it


@needs_ffmpeg
def test_webm():
    d = tmpdir()
    out = os.path.join(d, "out.webm")
    r = run([RENDER, "--video", out, *SMALL])
    assert r.returncode == 0, r.stderr
    quiet_or_progress(r.stderr)
    s = probe(out)
    assert (s["codec_name"], s["width"], s["height"], s["r_frame_rate"], s["nb_read_frames"]) == \
        ("vp9", 320, 180, "30/1", "30"), s
    assert os.listdir(d) == ["out.webm"]


@needs_ffmpeg
def test_the_frames_are_the_pictures():
    """A one-frame video is the PNG of that frame, upright (GL reads rows bottom-up): its top
    is sky, its bottom grass."""
    d = tmpdir()
    out = os.path.join(d, "one.mp4")
    r = run([RENDER, "--video", out, "--size", "64x36", "--camera", "free", "--no-hud"])
    assert r.returncode == 0, r.stderr
    r = subprocess.run(["ffmpeg", "-v", "error", "-i", out, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                       capture_output=True, timeout=60)
    assert r.returncode == 0 and len(r.stdout) == 64 * 36 * 3, r.stderr
    top, bottom = r.stdout[3 * 32:3 * 33], r.stdout[3 * (64 * 35 + 32):3 * (64 * 35 + 33)]
    assert top[2] > top[1] > top[0] and bottom[1] > bottom[0] and bottom[1] > bottom[2], (top, bottom)


def without_progress(r):
    """r with coaster-render's progress lines taken out of its stderr: they appear once a sequence
    looks like more than a second's work, which on a busy machine (or under ASan) even a short one
    does; what is checked is the error line."""
    keep = [l for l in r.stderr.splitlines(True) if not re.match(r"coaster-render: (frame \d+ of \d+, [\d.]+ s left|\d+ frames in [\d.]+ s)$", l.strip())]
    return subprocess.CompletedProcess(r.args, r.returncode, r.stdout, "".join(keep))


def test_a_failing_ffmpeg_keeps_the_old_file():  # (a fake ffmpeg: no need of the real one)
    d = tmpdir()
    out = os.path.join(d, "out.mp4")
    with open(out, "wb") as f:
        f.write(b"the old video\x00\xff")
    # one that stops reading early, one that writes part of a file and fails at the end
    for body in ("head -c 100000 >/dev/null\nexit 1\n",
                 'for a; do last=$a; done\necho partial > "$last"\ncat >/dev/null\nexit 3\n'):
        r = without_progress(run([RENDER, "--video", out, *SMALL], env=fake_ffmpeg(d, body)))
        one_line_error(r, 1, "--video", "ffmpeg failed", "as it was")
        with open(out, "rb") as f:
            assert f.read() == b"the old video\x00\xff"
        assert sorted(os.listdir(d)) == ["fake", "out.mp4"]


@needs_ffmpeg
def test_ffmpeg_never_sees_the_name():
    """ffmpeg writes to the temporary through /dev/fd/3, with -y for it alone; a name that
    would be an option or a protocol to ffmpeg is just a file name."""
    d = tmpdir()
    for name in ("-y.mp4", "file:x.webm", "a b;$(touch pwned).mp4"):
        r = run([RENDER, "--video", name, "--frames", "2", "--size", "64x36"], cwd=d)
        assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(d)) == sorted(["-y.mp4", "file:x.webm", "a b;$(touch pwned).mp4"])
    log = os.path.join(d, "args")
    env = fake_ffmpeg(d, f'printf "%s\\n" "$@" > {log}\ncat >/dev/null\nexit 1\n')
    run([RENDER, "--video", os.path.join(d, "x.mp4"), "--frames", "2", "--size", "64x36"], env=env)
    with open(log) as f:
        args = f.read().split("\n")
    assert args[-3:] == ["-y", "/dev/fd/3", ""] and args.count("-y") == 1 and "-nostdin" not in args, args


def test_no_ffmpeg():
    d = tmpdir()
    out = os.path.join(d, "out.mp4")
    with open(out, "w") as f:
        f.write("keep")
    env = dict(os.environ, PATH=d)  # a directory without ffmpeg
    one_line_error(run([RENDER, "--video", out, *SMALL], env=env), 1, "ffmpeg is not installed")
    one_line_error(run([RENDER, "--video", os.path.join(d, "new.webm"), "--save-track", os.path.join(d, "t.txt")],
                       env=env), 1, "ffmpeg")
    with open(out) as f:
        assert f.read() == "keep"
    assert os.listdir(d) == ["out.mp4"]  # not even --save-track: the check comes first


def test_bad_video_names():
    d = tmpdir()
    for name in ("x.avi", "x.mkv", "x", "-", "x.mp4.png", ".mp4"):
        one_line_error(run([RENDER, "--video", os.path.join(d, name) if name != "-" else name]), 2, "--video", ".webm")
    one_line_error(run([RENDER, "--video", os.path.join(d, "x.mp4"), "--out", os.path.join(d, "x.png")]), 2, "--out")
    one_line_error(run([RENDER, "--out", os.path.join(d, "x.webm")]), 2, "--out", "--video")
    one_line_error(run([RENDER, "--video", os.path.join(d, "x.mp4"), "--size", "321x180"]), 2, "even")
    one_line_error(run([RENDER, "--video", os.path.join(d, "x.MP4"), "--size", "320x181"]), 2, "even")
    track = os.path.join(d, "track.webm")  # a track file by another name is still an input
    with open(track, "w") as f:
        f.write(CIRCLE)
    one_line_error(run([RENDER, "--track", track, "--video", track]), 2, "an input")
    one_line_error(run([RENDER, "--video", track, "--save-track", track]), 2, "same file")
    one_line_error(run([RENDER, "--video", os.path.join(d, "no", "x.mp4")]), 1, "x.mp4")
    assert os.listdir(d) == ["track.webm"]
    assert "--video FILE.mp4" in run([RENDER, "--help"]).stdout


def ffmpeg_children(pid):
    kids = []
    for p in os.listdir("/proc"):
        try:
            with open(f"/proc/{p}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        name, rest = stat[stat.index("(") + 1:stat.rindex(")")], stat[stat.rindex(")") + 2:].split()
        if name == "ffmpeg" and int(rest[1]) == pid:
            kids.append(int(p))
    return kids


def gone(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] in ("Z", "X")  # dead, not yet reaped
    except OSError:
        return True


@slow
@needs_ffmpeg
def test_sigterm_leaves_no_temporary_and_no_ffmpeg():
    d = tmpdir()
    out = os.path.join(d, "out.mp4")
    with open(out, "w") as f:
        f.write("old")
    for sig in (signal.SIGTERM, signal.SIGINT):
        p = subprocess.Popen([RENDER, "--video", out, "--frames", "3000", "--size", "640x360"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        deadline, kids = time.monotonic() + 60, []
        while time.monotonic() < deadline and p.poll() is None and not (kids and len(os.listdir(d)) == 2):
            kids = ffmpeg_children(p.pid)
            time.sleep(0.05)
        assert kids and len(os.listdir(d)) == 2, (kids, os.listdir(d))  # ffmpeg runs, its temporary is there
        time.sleep(0.5)  # well into the frames
        p.send_signal(sig)
        p.communicate(timeout=60)
        assert p.returncode == -sig, p.returncode
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not all(gone(k) for k in kids):
            time.sleep(0.05)
        assert all(gone(k) for k in kids), f"ffmpeg {kids} outlived coaster-render"
        assert os.listdir(d) == ["out.mp4"], os.listdir(d)
        with open(out) as f:
            assert f.read() == "old"


@slow
@needs_ffmpeg
def test_progress():
    """Over a second of work: a line every tenth when stderr is not a terminal, a line rewritten
    with \\r on one; a single frame says nothing."""
    d = tmpdir()
    long_run = ["--frames", "240", "--size", "640x360"]
    r = run([RENDER, "--video", os.path.join(d, "a.mp4"), *long_run])
    assert r.returncode == 0, r.stderr
    lines = r.stderr.splitlines()
    quiet_or_progress(r.stderr)
    assert 3 <= len(lines) <= 11 and "of 240" in lines[0] and "240 frames in" in lines[-1], lines
    r = run([RENDER, "--out", os.path.join(d, "f%03d.png"), *long_run])
    assert r.returncode == 0 and "240 frames in" in r.stderr, r.stderr
    r = run([RENDER, "--out", os.path.join(d, "one.png"), "--size", "640x360"])
    assert r.returncode == 0 and r.stderr == "", r.stderr
    master, slave = pty.openpty()
    p = subprocess.Popen([RENDER, "--video", os.path.join(d, "b.mp4"), *long_run], stderr=slave,
                         stdout=subprocess.DEVNULL, stdin=subprocess.DEVNULL)
    os.close(slave)
    got = []
    reader = threading.Thread(target=lambda: got.append(read_all(master)))
    reader.start()
    assert p.wait(timeout=120) == 0
    reader.join(timeout=10)
    os.close(master)
    text = got[0].decode().replace("\r\n", "\n")  # (the terminal's own line ends)
    assert text.count("\r") >= 3 and text.endswith("\n") and text.count("\n") == 1, repr(text)
    assert "frame" in text and "240 frames in" in text.rsplit("\r", 1)[1], repr(text)


def read_all(fd):
    data = b""
    while True:
        try:
            chunk = os.read(fd, 4096)
        except OSError:  # EIO: the other end is closed
            return data
        if not chunk:
            return data
        data += chunk


if __name__ == "__main__":
    main(globals())
