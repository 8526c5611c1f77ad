"""coaster-view in a real X server (Xvfb): frames, screenshots, scripted keys and mouse drags."""
import os
import signal
import subprocess
import threading

from harness import main, one_line_error, prog, run, slow, tmpdir
from pngread import diff_count, read_png
from xvfb import Xvfb

VIEW = prog("coaster-view")
DT = ["--frame-dt", "0.0166667"]
SCENE_ROWS = (130, 325)  # at 640x360, below the HUD panel and above the message line
ENV = {}


def view(*args, timeout=120):
    env = dict(os.environ, **ENV)
    # Under check-sanitize: Mesa's DRI driver leaks and is dlclose'd by glfwTerminate, so its
    # frames cannot be symbolised or suppressed; leak checking is off for the window only.
    if "COASTER_VIEW_ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] = env["COASTER_VIEW_ASAN_OPTIONS"]
    return run([VIEW, *DT, *args], timeout=timeout, env=env)


def shot(d, name, *args):
    path = os.path.join(d, name)
    r = view("--size", "640x360", "--screenshot", path, *args)
    assert r.returncode == 0, r.stderr
    return read_png(path), r


def script(d, name, text):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def test_aa_asks_for_a_multisampled_window():
    """--aa 4 asks GLFW for 4 samples a pixel: the window opens (Xvfb's Mesa has them) and the
    frame has more tones than without; --aa out of range is a usage error."""
    d = tmpdir()
    a, _ = shot(d, "a1.png", "--camera", "free", "--frames", "20", "--aa", "1")
    b, _ = shot(d, "a4.png", "--camera", "free", "--frames", "20", "--aa", "4")
    ta, tb = len(set(a.pixels())), len(set(b.pixels()))
    assert tb > ta, (ta, tb)
    one_line_error(view("--aa", "0", "--frames", "1"), 2, "--aa")


def is_rail(p):
    return p[0] > 50 and p[0] > 2 * p[1] and p[0] > 2 * p[2]


def test_free_camera_reframes_after_r_and_on_g():
    """The free camera frames the whole track: after R (seed 1, a track the start view would cut)
    no rail reaches the picture's edge; after flying away, G frames it again."""
    d = tmpdir()
    off = "1 key U\n1 key U\n"  # compact, full, off: the HUD out of the way
    s = script(d, "r.txt", off + "1 key R\n")
    img, _ = shot(d, "r.png", "--camera", "free", "--frames", "160", "--script", s)
    edge = [(x, y) for y in range(img.h) for x in range(img.w)
            if (x < 2 or y < 2 or x >= img.w - 2 or y >= img.h - 2) and is_rail(img.px(x, y))]
    assert not edge and sum(1 for p in img.pixels() if is_rail(p)) > 300, edge[:5]
    s = script(d, "g.txt", off + "1 keydown w\n60 keyup w\n61 key G\n")
    a, _ = shot(d, "g.png", "--camera", "free", "--frames", "62", "--script", s)
    s = script(d, "n.txt", off)
    b, _ = shot(d, "n.png", "--camera", "free", "--frames", "62", "--script", s)
    assert diff_count(a, b) < 50, diff_count(a, b)  # flown away and back: the start's framing


def test_each_camera_renders():
    d = tmpdir()
    imgs = []
    for cam in ("free", "follow", "ride"):
        img, _ = shot(d, cam + ".png", "--camera", cam, "--frames", "30")
        assert (img.w, img.h) == (640, 360)
        assert len(set(img.px(x, y) for x in range(0, 640, 9) for y in range(0, 360, 9))) > 50
        imgs.append(img)
    assert diff_count(imgs[0], imgs[1]) > 20000 and diff_count(imgs[1], imgs[2]) > 20000


@slow
def test_key_r_changes_the_track():
    d = tmpdir()
    a, _ = shot(d, "a.png", "--camera", "free", "--frames", "320")
    # a random track morphs in over 2 s, then the next one (seed 1 alone is a low terrain
    # hugger whose thin rails cover few pixels of this view)
    s = script(d, "r.txt", "1 key R\n150 key R\n")
    b, _ = shot(d, "b.png", "--camera", "free", "--frames", "320", "--script", s)
    assert diff_count(a, b, tol=10, rows=SCENE_ROWS) > 3000


CIRCLE = ("# a flat circle, radius 20 m\n"
          "20 2 0\n20 2 11.05\n11.05 2 20\n0 2 20\n0 2 20\n-11.05 2 20\n-20 2 11.05\n-20 2 0\n"
          "-20 2 0\n-20 2 -11.05\n-11.05 2 -20\n0 2 -20\n0 2 -20\n11.05 2 -20\n20 2 -11.05\n20 2 0\n")


def test_key_b_toggles_the_bank():
    d = tmpdir()
    track = script(d, "circle.txt", CIRCLE)
    ride = ("--track", track, "--mode", "constant", "--speed", "20", "--camera", "ride", "--frames", "30", *DT)
    banked, _ = shot(d, "auto.png", *ride)                    # 20 m/s on R 20 m: banked 64 degrees
    flat, _ = shot(d, "none.png", *ride, "--bank", "none")
    s = script(d, "b.txt", "1 key B\n")
    toggled, _ = shot(d, "toggled.png", *ride, "--script", s)
    assert diff_count(banked, flat, tol=10, rows=SCENE_ROWS) > 20000
    assert diff_count(toggled, flat, tol=10, rows=SCENE_ROWS) < 500


def test_key_c_changes_the_view():
    d = tmpdir()
    a, _ = shot(d, "a.png", "--frames", "20")
    s = script(d, "c.txt", "2 key c\n")
    b, _ = shot(d, "b.png", "--frames", "20", "--script", s)
    assert diff_count(a, b, tol=10, rows=SCENE_ROWS) > 20000


def controls(d):
    r = view("--size", "640x360", "--camera", "free", "--frames", "1", "--print-controls")
    assert r.returncode == 0, r.stderr
    pts = {}
    for line in r.stdout.splitlines():
        _, s, i, x, y = line.split()
        pts[(int(s), int(i))] = (float(x), float(y))
    return pts


def read_points(path):
    pts = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line and line.split()[0] not in ("lift", "bank", "brake", "station", "launch"):
                pts.append(tuple(float(v) for v in line.replace(",", " ").split()))
    return pts


def default_points():
    """The default track's 12 control points, from its three files."""
    pts = []
    for k in (1, 2, 3):
        pts += read_points(os.path.join(os.path.dirname(__file__), "..", "..", "data", f"track-{k}.txt"))
    return pts


def pick_handle(pts, dx=60, dy=-15, prefer=((1, 1),), only=None):
    """A handle (point 1 or 2 of a segment) that a press picks (no other point within 20 px) and a
    drag by (dx, dy) keeps in the 640x360 window; those in `prefer` first, and among `only` if given."""
    def fits(k):
        x, y = pts[k]
        near = min((x - u) ** 2 + (y - v) ** 2 for j, (u, v) in pts.items() if j != k)
        return k[1] in (1, 2) and 10 < x < 630 and 10 < y < 350 and 10 < x + dx < 630 and 10 < y + dy < 350 and near > 400
    for k in list(prefer) + sorted(pts):
        if k in pts and fits(k) and (only is None or k in only):
            return k
    raise AssertionError(f"no handle to drag in {pts}")


def opposite(k, n):
    """The handle across the joint from handle k of an n-segment track, as (segment, point)."""
    s, i = k
    return ((s - 1) % n, 2) if i == 1 else ((s + 1) % n, 1)


def flat(k):
    """(segment, point) as the index into the files' list of points, four a segment."""
    return 4 * k[0] + k[1]


def test_drag_moves_a_point_and_saves():
    """A dragged handle moves, its opposite mirrors it through the joint (C1), nothing else moves,
    and the file keeps the default track's comments."""
    d = tmpdir()
    pts = controls(d)
    h = pick_handle(pts)
    x, y = pts[h]
    saved = os.path.join(d, "saved.txt")
    s = script(d, "drag.txt", f"""1 key K
3 press {x:.0f} {y:.0f}
4 move {x + 20:.0f} {y:.0f}
5 move {x + 60:.0f} {y - 15:.0f}
6 release {x + 60:.0f} {y - 15:.0f}
8 key ctrl+s
""")
    r = view("--size", "640x360", "--camera", "free", "--frames", "10", "--script", s, "--save", saved)
    assert r.returncode == 0, r.stderr
    assert r.stdout == f"coaster-view: saved {saved}\n", r.stdout
    back = read_points(saved)
    base = default_points()
    assert len(back) == len(base) == 12
    moved = [i for i in range(12) if max(abs(a - b) for a, b in zip(back[i], base[i])) > 1e-4]
    o = opposite(h, 3)
    assert moved == sorted([flat(h), flat(o)]), (h, moved)  # the handle and its opposite only
    assert max(abs(a - b) for a, b in zip(back[flat(h)], base[flat(h)])) > 1.0
    joint = back[4 * h[0]] if h[1] == 1 else back[4 * h[0] + 3]
    assert max(abs(2 * j - a - b) for j, a, b in zip(joint, back[flat(h)], back[flat(o)])) < 1e-3  # mirrored
    with open(saved) as f:
        text = f.read()
    assert "# coaster default track, curve 1 of 3" in text and "# Brake run" in text, text
    # and the saved file is a track the other programs take
    r = run([prog("coaster-ride"), "--track", saved, "--seconds", "5", "--quiet"])
    assert r.returncode == 0, r.stderr


@slow
def test_edits_survive_r_t_and_o():
    """R morphs a random track in, T brings the edited track back (not the start track), and O
    over unsaved edits only asks; the save then holds the edit."""
    d = tmpdir()
    pts = controls(d)
    h = pick_handle(pts)
    x, y = pts[h]
    saved = os.path.join(d, "saved.txt")
    s = script(d, "edits.txt", f"""1 key K
3 press {x:.0f} {y:.0f}
4 move {x + 30:.0f} {y:.0f}
5 move {x + 60:.0f} {y - 15:.0f}
6 release {x + 60:.0f} {y - 15:.0f}
8 key R
60 key T
112 key O
170 key ctrl+s
""")
    r = view("--size", "640x360", "--camera", "free", "--frames", "175", "--frame-dt", "0.05", "--script", s,
             "--save", saved)
    assert r.returncode == 0, r.stderr
    back = read_points(saved)
    base = default_points()
    moved = [i for i in range(12) if max(abs(a - b) for a, b in zip(back[i], base[i])) > 1e-3]
    # the random track is gone, the edit (the handle and its mirror) is back, O did not drop it
    assert moved == sorted([flat(h), flat(opposite(h, 3))]), (h, moved)


def test_joint_drag_moves_both_segments():
    d = tmpdir()
    pts = controls(d)
    x, y = pts[(1, 0)]  # the joint between segments 0 and 1
    saved = os.path.join(d, "saved.txt")
    s = script(d, "drag.txt", f"1 key K\n3 press {x:.0f} {y:.0f}\n4 move {x:.0f} {y - 30:.0f}\n"
                               f"5 release {x:.0f} {y - 30:.0f}\n6 key pageup\n7 key ctrl+s\n")
    r = view("--size", "640x360", "--camera", "free", "--frames", "8", "--script", s, "--save", saved)
    assert r.returncode == 0, r.stderr
    back, base = read_points(saved), default_points()
    assert back[3] == back[4] and back[3] != base[3], back[3:5]
    # dragged on the ground plane (its height kept), then PageUp raised it half a metre
    assert back[3][1] == base[3][1] + 0.5, back[3]
    # and its handles came along: the joint's shape (C1) is kept
    delta = [a - b for a, b in zip(back[3], base[3])]
    for i in (2, 5):
        assert max(abs(a - b - e) for a, b, e in zip(back[i], base[i], delta)) < 1e-4, (i, back[i], base[i], delta)
    assert [i for i in range(12) if back[i] != base[i]] == [2, 3, 4, 5]


def test_failed_reload_keeps_the_running_track():
    d = tmpdir()
    track = os.path.join(d, "mine.txt")
    base = os.path.join(os.path.dirname(__file__), "..", "..", "data")
    with open(track, "w") as f:
        for k in (1, 2, 3):
            with open(os.path.join(base, f"track-{k}.txt")) as g:
                f.write(g.read())
    saved = os.path.join(d, "saved.txt")
    s = script(d, "reload.txt", "300 key O\n310 key ctrl+s\n")
    env = dict(os.environ, **ENV)
    if "COASTER_VIEW_ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] = env["COASTER_VIEW_ASAN_OPTIONS"]
    p = subprocess.Popen([VIEW, *DT, "--size", "320x180", "--track", track, "--frames", "320", "--script", s,
                          "--save", saved, "--print-controls"], env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    p.stdout.readline()  # the first frame is up: the track was read; now spoil the file
    with open(track, "w") as f:
        f.write("0 0 0\n1 1 oops\n")
    out, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    assert "reload:" in err and "mine.txt:2:" in err, err
    assert read_points(saved) == sum((read_points(os.path.join(base, f"track-{k}.txt")) for k in (1, 2, 3)), [])


HILL = ("20 2 0\n20 2 11.05\n11.05 12 20\n0 12 20\n0 12 20\n-11.05 12 20\n-20 12 11.05\n-20 12 0\n"
        "-20 12 0\n-20 12 -11.05\n-11.05 2 -20\n0 2 -20\n0 2 -20\n11.05 2 -20\n20 2 -11.05\n20 2 0\n")
HUD_BOX = (0, 0, 320, 180)  # at 640x360 the HUD panel lies inside it


def colour_count(img, rgb, tol=2, box=HUD_BOX):
    x0, y0, x1, y1 = box
    return sum(1 for y in range(y0, y1) for x in range(x0, x1)
               if all(abs(c - w) <= tol for c, w in zip(img.px(x, y), rgb)))


def test_key_r_prints_the_seed():
    d = tmpdir()
    s = script(d, "r.txt", "1 key R\n3 key R\n")
    r = view("--size", "320x180", "--frames", "5", "--script", s)
    assert r.returncode == 0, r.stderr
    assert r.stdout == "coaster-view: random track seed 1\ncoaster-view: random track seed 2\n", r.stdout
    r = view("--size", "320x180", "--frames", "5", "--script", s, "--random", "41")
    assert r.stdout == "coaster-view: random track seed 42\ncoaster-view: random track seed 43\n", r.stdout
    # and the seed rides again: R's seed 42 is --random 42's track
    saved = os.path.join(d, "saved.txt")
    s = script(d, "rs.txt", "1 key R\n80 key ctrl+s\n")
    r = view("--size", "320x180", "--frames", "82", "--script", s, "--random", "41", "--save", saved, "--frame-dt", "0.05")
    assert r.returncode == 0, r.stderr
    ride = run([prog("coaster-ride"), "--random", "42", "--save-track", "-", "--seconds", "0", "--quiet"])
    with open(saved) as f:
        assert f.read() == ride.stdout


def test_hud_shows_the_seed_and_save_track_is_the_same_ride():
    d = tmpdir()
    t = os.path.join(d, "t.txt")
    seeded, _ = shot(d, "seeded.png", "--random", "5", "--frames", "60", "--save-track", t)
    ride = run([prog("coaster-ride"), "--random", "5", "--save-track", "-", "--seconds", "0", "--quiet"])
    with open(t) as f:
        assert f.read() == ride.stdout
    loaded, _ = shot(d, "loaded.png", "--track", t, "--frames", "60")
    # the same ride and scene: only the HUD's "random track, seed 5" line (and what it moves) differs
    x0, y0, x1, y1 = HUD_BOX
    assert diff_count(seeded, loaded) > 50
    assert all(seeded.px(x, y) == loaded.px(x, y) for y in range(0, 360, 2) for x in range(0, 640, 2)
               if not (x0 <= x < x1 and y0 <= y < y1))
    one_line_error(view("--track", t, "--save-track", t, "--frames", "1"), 2, "--save-track", "an input")


@slow
def test_hud_shows_the_valley_and_classic_rule():
    d = tmpdir()
    hill = script(d, "hill.txt", HILL)
    red, orange, blue = (255, 115, 89), (255, 166, 77), (153, 217, 255)
    ride = ("--track", hill, "--start-speed", "8", "--camera", "free", "--frame-dt", "0.25")
    swinging, _ = shot(d, "swinging.png", *ride, "--frames", "80")  # 20 s: rolled back at 12 m
    rest, _ = shot(d, "rest.png", *ride, "--frames", "280")  # 70 s: at rest since 60 s
    assert colour_count(swinging, orange) > 40 and colour_count(swinging, red) == 0
    assert colour_count(rest, red) > 40 and colour_count(rest, orange) == 0
    m = script(d, "m.txt", "1 key M\n")  # physics -> classic: off the default track, constant velocity
    classic, _ = shot(d, "classic.png", "--track", hill, "--frames", "10", "--script", m)
    physics, _ = shot(d, "physics.png", "--track", hill, "--frames", "10")
    assert colour_count(classic, blue) > 100 and colour_count(physics, blue) == 0


def test_links_glfw_and_libgl_not_osmesa():
    def needed(path):
        out = subprocess.run(["readelf", "-d", path], capture_output=True, text=True).stdout
        return [line.split("[")[1].split("]")[0] for line in out.splitlines() if "(NEEDED)" in line]
    v = needed(VIEW)
    assert any(n.startswith("libglfw") for n in v) and any(n.startswith("libGL.") for n in v), v
    assert not any("OSMesa" in n for n in v), v
    r = needed(prog("coaster-render"))
    assert any("OSMesa" in n for n in r) and not any(n.startswith("libGL.") for n in r), r


def test_flags_and_help():
    r = view("--help")
    assert r.returncode == 0
    for key in ("Ctrl+S", "PageUp", "Tab", "Esc", "Space", "[ ]"):
        assert key in r.stdout, key
    one_line_error(view("--camera", "drone"), 2, "--camera")
    one_line_error(view("--screenshot", "x.png"), 2, "--frames")
    d = tmpdir()
    one_line_error(view("--frames", "2", "--script", script(d, "bad.txt", "1 key R\n2 jump 3\n")), 2, "bad.txt:2:")


def test_an_interactive_window_prints_its_keys():
    """A window for a person (no --frames, no --script: `make run`) names the main keys on stdout
    as it opens, H for help among them; ended by SIGTERM once that line is there (no timing).
    Batch and scripted runs print nothing of it."""
    d = tmpdir()
    env = dict(os.environ, **ENV)
    if "COASTER_VIEW_ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] = env["COASTER_VIEW_ASAN_OPTIONS"]
    p = subprocess.Popen([VIEW, "--size", "320x180"], env=env, cwd=d, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    watchdog = threading.Timer(60, p.kill)  # no line at all: fail, not hang
    watchdog.start()
    try:
        line = p.stdout.readline()  # printed once the window is open
    finally:
        p.send_signal(signal.SIGTERM)
        out, err = p.communicate(timeout=60)
        watchdog.cancel()
    assert p.returncode == -signal.SIGTERM, (p.returncode, err)
    assert err == "" and out == "", (out, err)
    assert line.startswith("coaster-view: ") and line.endswith("\n") and "H for help" in line, line
    keys = view("--help").stdout.split("Keys:")[1]
    for k in ("C camera", "W A S D fly", "R new", "K ", "Space pause", "H for help", "Esc quit"):
        assert k in line, (k, line)
    for k in ("C cycle camera", "W A S D  fly", "R new random track", "K show control points", "Space pause",
              "H this help", "Esc quit"):
        assert k in keys, (k, keys)  # the keys it names do what --help says
    s = script(d, "quit.txt", "3 quit\n")
    r = view("--size", "320x180", "--script", s)  # no --frames: the script's quit ends it
    assert r.returncode == 0 and r.stdout == "", (r.returncode, r.stdout, r.stderr)
    r = view("--size", "320x180", "--frames", "2")
    assert r.returncode == 0 and r.stdout == "", (r.returncode, r.stdout, r.stderr)


def test_no_display_is_a_clear_error():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = run([VIEW, "--frames", "1"], env=env)
    assert r.returncode == 1, (r.returncode, r.stderr)
    one_line_error(r, 1, "display")


@slow
def test_key_i_shows_the_statistics_and_astm_the_margins():
    """I toggles the statistics and ratings panel (bottom left, above the message line); with
    --limits astm the full HUD (U) has a line of margins, one per axis, under the loads so far, in
    green while the ride keeps half its limits to spare."""
    d = tmpdir()
    base, _ = shot(d, "base.png", "--frames", "240")
    s = script(d, "i.txt", "1 key I\n")
    panel, _ = shot(d, "i.png", "--frames", "240", "--script", s)
    assert diff_count(base, panel, rows=(250, 330)) > 2000, "no statistics panel"
    assert diff_count(base, panel, rows=(0, 50)) == 0, "I changed the readouts"  # (the fps line below varies)
    s2 = script(d, "ii.txt", "1 key I\n2 key I\n")
    off, _ = shot(d, "ii.png", "--frames", "240", "--script", s2)
    assert diff_count(base, off, rows=(250, 330)) == 0, "a second I does not hide it"
    u = script(d, "u.txt", "1 key U\n")  # the full HUD: the margins are its last line
    full, _ = shot(d, "full.png", "--frames", "240", "--script", u)
    astm, _ = shot(d, "astm.png", "--frames", "240", "--limits", "astm", "--script", u)
    rows = (169, 180)  # under the verdict and the loads so far: the margins, or nothing with comfort limits
    assert diff_count(full, astm, rows=rows) > 100, "no margins line"
    greens = sum(1 for y in range(*rows) for x in range(0, 320)
                 if astm.px(x, y)[1] > 200 and astm.px(x, y)[0] < 180 and astm.px(x, y)[2] < 120)
    assert greens > 20, f"the margins are not green ({greens})"


if __name__ == "__main__":
    with Xvfb() as x:
        ENV["DISPLAY"] = x.display
        main(globals())
