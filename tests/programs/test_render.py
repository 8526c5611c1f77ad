"""coaster-render: offscreen pictures of the scene, checked the way a person would look at them."""
import os
import shutil
import signal
import subprocess
import time

from harness import ROOT, main, one_line_error, prog, run, slow, tmpdir
from pngread import diff_count, read_png

RENDER = prog("coaster-render")
GOLDEN = os.path.join(ROOT, "tests", "golden", "follow-640x360.png")
SIZE = ["--size", "640x360"]


def render(out, *args):
    r = run([RENDER, *SIZE, "--out", out, "--print-car", *args])
    assert r.returncode == 0, r.stderr
    car = r.stdout.split()
    return read_png(out), (float(car[5]), float(car[6]), car[7])


def is_teapot(p):
    r, g, b = p
    return r > 110 and r > g + 50 and g > b  # lit orange, darker in shadow


def near_teapot(img, x, y, radius=3):
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            xx, yy = int(x) + dx, int(y) + dy
            if 0 <= xx < img.w and 0 <= yy < img.h and is_teapot(img.px(xx, yy)):
                return True
    return False


def is_sky(p):  # the gradient from the horizon's pale blue to the zenith's deep one (not the train's deeper blue)
    return p[2] > 190 and p[2] >= p[1] and p[2] - p[0] > 20 and p[0] > 0.3 * p[2]


def is_ground(p):  # grass, lit or fogged towards the horizon
    return p[1] > p[0] and p[1] > p[2]


def render_plain(out, *args):
    r = run([RENDER, "--out", out, *args])
    assert r.returncode == 0, r.stderr
    return read_png(out)


@slow
def test_hud_stays_inside_the_image():
    d = tmpdir()
    for size in ("320x180", "1920x1080", "3840x2160"):
        w, h = (int(v) for v in size.split("x"))
        a = render_plain(os.path.join(d, "hud.png"), "--size", size, "--camera", "free")
        b = render_plain(os.path.join(d, "bare.png"), "--size", size, "--camera", "free", "--no-hud")
        step = 1 if w < 1000 else 3
        xs = [x for x in range(0, w, step) for y in range(0, h // 2, step) if a.px(x, y) != b.px(x, y)]
        ys = [y for x in range(0, w // 2, step) for y in range(0, h, step) if a.px(x, y) != b.px(x, y)]
        assert xs and ys, f"{size}: no HUD drawn"
        x1, y1 = max(xs), max(ys)
        assert min(xs) >= 2 and min(ys) >= 2 and x1 < w - 3 and y1 < h - 3, f"{size}: HUD reaches the edge ({x1}, {y1})"
        # the font's own size is the least readable one, so a 320-wide frame is spanned, but only
        # to 45% of its height (no chart); from 1920 up the HUD keeps to a third of the width
        assert y1 < 0.45 * h if w < 640 else x1 < 0.34 * w and y1 < 0.3 * h, f"{size}: HUD covers too much ({x1}, {y1})"
        if w >= 1920:
            assert x1 > 0.2 * w, f"{size}: HUD tiny ({x1} of {w})"


def test_ground_reaches_the_horizon():
    d = tmpdir()
    img = render_plain(os.path.join(d, "free.png"), "--size", "640x360", "--camera", "free", "--no-hud")
    for x in range(0, 640, 4):  # down each column: sky, then only the scene, never sky again
        seen_ground = False
        for y in range(0, 360, 2):
            p = img.px(x, y)
            seen_ground = seen_ground or is_ground(p)
            assert not (seen_ground and is_sky(p)), f"sky below the ground at ({x}, {y}): {p}"
    for x, y in ((0, 359), (639, 359), (0, 250), (639, 250)):
        assert is_ground(img.px(x, y)), f"no ground at ({x}, {y}): {img.px(x, y)}"


def test_help_and_version():
    r = run([RENDER, "--help"])
    assert r.returncode == 0 and "--camera" in r.stdout and "Examples:" in r.stdout
    assert run([RENDER, "--version"]).stdout.startswith("coaster-render ")


def test_each_camera():
    d = tmpdir()
    imgs = {}
    for cam in ("follow", "free", "ride"):
        # at 16 s the car is in the banked drop, with more of the scene in view than on the long straight lift
        img, (x, y, side) = render(os.path.join(d, cam + ".png"), "--camera", cam, "--time", "16", "--car", "teapot")
        assert (img.w, img.h) == (640, 360)
        colours = set(img.px(x_, y_) for x_ in range(0, 640, 7) for y_ in range(0, 360, 7))
        assert len(colours) > 50, f"{cam}: nearly blank"
        assert is_sky(img.px(636, 3)), f"{cam}: top-right should be sky, is {img.px(636, 3)}"
        if cam != "ride":  # the ride camera sits in the car
            assert side == "front" and near_teapot(img, x, y), f"{cam}: no teapot at ({x}, {y}): {img.px(int(x), int(y))}"
            assert not is_teapot(img.px(636, 3))
        imgs[cam] = img
    assert diff_count(imgs["follow"], imgs["free"]) > 20000
    assert diff_count(imgs["follow"], imgs["ride"]) > 20000
    assert diff_count(imgs["free"], imgs["ride"]) > 20000


def test_car_moves_and_renders_are_deterministic():
    d = tmpdir()
    a, pa = render(os.path.join(d, "a.png"), "--camera", "free", "--time", "20", "--car", "teapot")
    b, pb = render(os.path.join(d, "b.png"), "--camera", "free", "--time", "24", "--car", "teapot")
    assert abs(pa[0] - pb[0]) + abs(pa[1] - pb[1]) > 10, (pa, pb)
    assert near_teapot(a, pa[0], pa[1]) and near_teapot(b, pb[0], pb[1])
    c, pc = render(os.path.join(d, "c.png"), "--camera", "free", "--time", "20", "--car", "teapot")
    assert pc == pa and diff_count(a, c) == 0


def is_train(p):  # the cars' deep blue tubs, lit or shaded (the sky is paler: more red and green)
    return p[2] > 60 and p[0] < 0.35 * p[2] and p[1] < 0.55 * p[2]


def test_the_train_rides_where_the_car_is():
    """By default four cars ride the track, the lead car at the ride's point: the follow camera
    sees blue tubs around the car's pixel and a train's length of them, the teapot none."""
    d = tmpdir()
    t, (x, y, _) = render(os.path.join(d, "t.png"), "--camera", "follow", "--time", "16", "--no-hud")
    p, _ = render(os.path.join(d, "p.png"), "--camera", "follow", "--time", "16", "--car", "teapot", "--no-hud")
    near = [(xx, yy) for xx in range(int(x) - 12, int(x) + 13) for yy in range(int(y) - 12, int(y) + 13)
            if 0 <= xx < t.w and 0 <= yy < t.h and is_train(t.px(xx, yy))]
    assert len(near) > 20, f"no train at the car's pixel ({x}, {y})"
    blue_t = sum(1 for q in t.pixels() if is_train(q))
    blue_p = sum(1 for q in p.pixels() if is_train(q))
    assert blue_t > 1500 and blue_p < 50, (blue_t, blue_p)
    one_line_error(run([RENDER, "--car", "bus"]), 2, "--car: 'bus' is not train or teapot")


def test_aa_adds_edge_tones_and_is_off_by_default():
    """--aa 8 averages jittered passes: the same frame has many more tones along its edges (rails,
    ties, posts against grass and sky); the default is off, the same picture as --aa 1."""
    d = tmpdir()
    args = ["--camera", "free", "--time", "20", "--size", "320x180", "--no-hud"]
    r = [run([RENDER, *args, *aa, "--out", os.path.join(d, f"{n}.png")]) for n, aa in
         (("off", ["--aa", "1"]), ("on", ["--aa", "8"]), ("default", []))]
    assert all(x.returncode == 0 for x in r), [x.stderr for x in r]
    off, on = read_png(os.path.join(d, "off.png")), read_png(os.path.join(d, "on.png"))
    tones = [len(set(img.pixels())) for img in (off, on)]
    assert tones[1] > 2 * tones[0], tones
    assert open(os.path.join(d, "off.png"), "rb").read() == open(os.path.join(d, "default.png"), "rb").read()
    one_line_error(run([RENDER, "--aa", "17"]), 2, "--aa")


def is_tree(p):  # the trees' dark green, lit or shaded (the grass is lighter and yellower)
    return p[1] > 40 and p[1] > 1.8 * p[0] and p[1] > 1.8 * p[2]


def test_trees_stand_around_the_layout_unless_no_scenery():
    d = tmpdir()
    args = ["--camera", "free", "--time", "20", "--size", "320x180", "--no-hud"]
    assert run([RENDER, *args, "--out", os.path.join(d, "t.png")]).returncode == 0
    assert run([RENDER, *args, "--no-scenery", "--out", os.path.join(d, "n.png")]).returncode == 0
    t, n = (sum(1 for p in read_png(os.path.join(d, f)).pixels() if is_tree(p)) for f in ("t.png", "n.png"))
    assert t > 300 and n < t / 10, (t, n)


def test_golden_image():
    d = tmpdir()
    img, _ = render(os.path.join(d, "g.png"), "--camera", "follow", "--time", "12")
    gold = read_png(GOLDEN)
    bad = diff_count(img, gold, tol=24)
    assert bad <= img.w * img.h // 500, f"{bad} pixels differ from {GOLDEN} (make golden refreshes it on purpose)"


HILL = ("20 2 0\n20 2 11.05\n11.05 12 20\n0 12 20\n0 12 20\n-11.05 12 20\n-20 12 11.05\n-20 12 0\n"
        "-20 12 0\n-20 12 -11.05\n-11.05 2 -20\n0 2 -20\n0 2 -20\n11.05 2 -20\n20 2 -11.05\n20 2 0\n")
CIRCLE = ("20 2 0\n20 2 11.05\n11.05 2 20\n0 2 20\n0 2 20\n-11.05 2 20\n-20 2 11.05\n-20 2 0\n"
          "-20 2 0\n-20 2 -11.05\n-11.05 2 -20\n0 2 -20\n0 2 -20\n11.05 2 -20\n20 2 -11.05\n20 2 0\n")
HUD_BOX = (0, 0, 320, 180)  # at 640x360 the HUD panel lies inside it


def write(d, name, text):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def hud_bottom(d, *args):
    """The HUD's lowest row in the top left quarter (the picture with and without it: the compact
    HUD has no panel, its chart's seconds are its last line), and the picture."""
    a = render_plain(os.path.join(d, "hud.png"), *SIZE, *args)
    b = render_plain(os.path.join(d, "bare.png"), *SIZE, *args, "--no-hud")
    return max(y for y in range(a.h // 2) for x in range(a.w // 2) if a.px(x, y) != b.px(x, y)), a


def colour_count(img, rgb, tol=2, box=HUD_BOX):
    x0, y0, x1, y1 = box
    return sum(1 for y in range(y0, y1) for x in range(x0, x1)
               if all(abs(c - w) <= tol for c, w in zip(img.px(x, y), rgb)))


ORANGE, RED, BLUE = (255, 166, 77), (255, 115, 89), (153, 217, 255)  # rolled back, VALLEY, classic's rule


def test_hud_says_where_the_car_rolled_back_and_rests():
    d = tmpdir()
    hill = write(d, "hill.txt", HILL)
    ride = ["--track", hill, "--start-speed", "8", "--camera", "free"]
    plain, img = hud_bottom(d, *ride, "--time", "2")  # still climbing
    assert colour_count(img, ORANGE) == 0 and colour_count(img, RED) == 0
    back, img = hud_bottom(d, *ride, "--time", "30")  # rolled back at 12 m, swinging in the valley
    assert back == plain + 11 and colour_count(img, ORANGE) > 40 and colour_count(img, RED) == 0, (plain, back)
    rest, img = hud_bottom(d, *ride, "--time", "70")  # at rest since 60 s: VALLEY at 129 m
    assert rest == plain + 11 and colour_count(img, RED) > 40 and colour_count(img, ORANGE) == 0, (plain, rest)


@slow
def test_hud_says_the_seed_and_classic_rule():
    d = tmpdir()
    plain, _ = hud_bottom(d, "--camera", "free")
    seeded, _ = hud_bottom(d, "--random", "3", "--camera", "free")
    assert seeded == plain + 11, (plain, seeded)  # "random track, seed 3"
    circle = write(d, "circle.txt", CIRCLE)
    classic, img = hud_bottom(d, "--track", circle, "--mode", "classic", "--camera", "free")
    assert classic == plain + 22 and colour_count(img, BLUE) > 100, (plain, classic)  # the rule, on two lines
    bands, img = hud_bottom(d, "--mode", "classic", "--camera", "free")  # the default track: the bands
    assert bands == plain and colour_count(img, BLUE) == 0, (plain, bands)


def test_save_track_draws_the_same_ride():
    d = tmpdir()
    t, a, b = os.path.join(d, "t.txt"), os.path.join(d, "a.png"), os.path.join(d, "b.png")
    r = run([RENDER, *SIZE, "--random", "3", "--time", "20", "--save-track", t, "--out", a, "--no-hud"])
    assert r.returncode == 0, r.stderr
    r = run([RENDER, *SIZE, "--track", t, "--time", "20", "--out", b, "--no-hud"])
    assert r.returncode == 0, r.stderr
    assert diff_count(read_png(a), read_png(b)) == 0  # the file's track rides and draws as the seed's
    ride = run([prog("coaster-ride"), "--random", "3", "--save-track", "-", "--seconds", "0", "--quiet"])
    with open(t) as f:
        assert f.read() == ride.stdout  # the same writer as coaster-ride's
    one_line_error(run([RENDER, *SIZE, "--track", t, "--save-track", t, "--out", a]), 2, "--save-track", "an input")
    one_line_error(run([RENDER, *SIZE, "--save-track", a, "--out", a]), 2, "same file")
    r = run([RENDER, "--random", "3", "--print-supports", "--save-track", os.path.join(d, "s.txt")])
    assert r.returncode == 0 and os.path.exists(os.path.join(d, "s.txt")), r.stderr
    assert "--save-track FILE" in run([RENDER, "--help"]).stdout and "--min-speed" in run([RENDER, "--help"]).stdout


def test_sequence():
    d = tmpdir()
    r = run([RENDER, "--size", "160x90", "--frames", "3", "--fps", "2", "--time", "16", "--out",
             os.path.join(d, "f%03d.png"), "--print-car"])
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(d)) == ["f000.png", "f001.png", "f002.png"]
    times = [float(line.split()[3]) for line in r.stdout.splitlines()]
    assert [round(t, 3) for t in times] == [16.0, 16.5, 17.0], times
    a, b = read_png(os.path.join(d, "f000.png")), read_png(os.path.join(d, "f002.png"))
    assert diff_count(a, b) > 100


def test_a_car_behind_the_eye_prints_no_position():
    """The ride camera sits in the car: every frame says "behind" with 0 0, whatever the output's
    name (before, the position was whatever the stack held)."""
    d = tmpdir()
    outs = []
    for name in ("f%03d.png", "a-much-longer-frame-name-%03d.png"):
        r = run([RENDER, "--size", "64x36", "--camera", "ride", "--frames", "4", "--out", os.path.join(d, name),
                 "--print-car"])
        assert r.returncode == 0, r.stderr
        outs.append([line.split(" car ")[1] for line in r.stdout.splitlines()])
    assert outs[0] == outs[1] == ["0.0 0.0 behind"] * 4, outs


def test_sequence_makes_its_directory():
    """--frames N --out frames/%04d.png makes frames/ when it is missing (the last level, 0777 less
    the umask); a missing parent or a file in its place is refused in one line (exit 1), and a
    run refused after making it takes it away again: nothing is left behind."""
    d = tmpdir()
    seq = ["--size", "64x36", "--frames", "3"]
    old = os.umask(0o027)
    try:
        r = run([RENDER, *seq, "--out", "frames/%04d.png"], cwd=d)  # as --help and the man page show it
    finally:
        os.umask(old)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert sorted(os.listdir(os.path.join(d, "frames"))) == ["0000.png", "0001.png", "0002.png"]
    assert os.stat(os.path.join(d, "frames")).st_mode & 0o777 == 0o750
    r = run([RENDER, *seq, "--out", "frames/%04d.png"], cwd=d)  # there already: written into
    assert r.returncode == 0, r.stderr
    with open(os.path.join(d, "in-the-way"), "w") as f:
        f.write("keep")
    one_line_error(run([RENDER, *seq, "--out", "in-the-way/%04d.png"], cwd=d), 1, "--out in-the-way:", "not a directory")
    with open(os.path.join(d, "in-the-way")) as f:
        assert f.read() == "keep"
    one_line_error(run([RENDER, *seq, "--out", "no/frames/%04d.png"], cwd=d), 1, "--out no/frames:",
                   "cannot create the directory", "No such file")
    # made, then refused by the frames' own check (a name over NAME_MAX): the empty directory goes
    one_line_error(run([RENDER, *seq, "--out", "late/" + "x" * 300 + "%d.png"], cwd=d), 1, "too long")
    # a single picture's directory is not made (only a numbered output's)
    one_line_error(run([RENDER, "--size", "64x36", "--out", "single/x.png"], cwd=d), 1, "single/x.png", "cannot create")
    assert sorted(os.listdir(d)) == ["frames", "in-the-way"]
    assert sorted(os.listdir(os.path.join(d, "frames"))) == ["0000.png", "0001.png", "0002.png"]
    # made, then the run is killed before its first frame (a long ride to --time): it goes too
    p = subprocess.Popen([RENDER, *seq, "--time", "1000000", "--out", "killed/%04d.png"], cwd=d,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    while p.poll() is None and not os.path.isdir(os.path.join(d, "killed")):
        time.sleep(0.01)  # (waits for the directory to be made, it does not time the run)
    p.send_signal(signal.SIGTERM)
    err = p.communicate(timeout=60)[1]
    assert p.returncode == -signal.SIGTERM and err == "", (p.returncode, err)
    assert sorted(os.listdir(d)) == ["frames", "in-the-way"]


def test_bad_input():
    d = tmpdir()
    out = os.path.join(d, "keep.png")
    with open(out, "w") as f:
        f.write("precious")
    for size in ("0x10", "1x999999", "abc", "10x", "-5x5"):
        one_line_error(run([RENDER, "--size", size, "--out", out]), 2, "--size")
    bad = os.path.join(d, "bad.txt")
    with open(bad, "w") as f:
        f.write("0 0 0\n1 1 1\n2 2 two\n3 3 3\n")
    one_line_error(run([RENDER, "--track", bad, "--out", out]), 2, "bad.txt:3:")
    one_line_error(run([RENDER, "--camera", "drone", "--out", out]), 2, "--camera")
    one_line_error(run([RENDER, "--frames", "3", "--out", out]), 2, "%d")
    one_line_error(run([RENDER, "--out", os.path.join(d, "%s.png")]), 2, "--out")
    one_line_error(run([RENDER, "--size", "64x36", "--out", os.path.join(d, "nodir", "x.png")]), 1, "x.png")
    with open(out) as f:
        assert f.read() == "precious"
    assert sorted(os.listdir(d)) == ["bad.txt", "keep.png"]


def refresh_golden():
    d = tmpdir()
    render(os.path.join(d, "g.png"), "--camera", "follow", "--time", "12")
    os.makedirs(os.path.dirname(GOLDEN), exist_ok=True)
    shutil.copy(os.path.join(d, "g.png"), GOLDEN)
    print(f"refreshed {GOLDEN}")


def test_stats_panel():
    """--stats draws the statistics and ratings of the ride so far in a panel at the bottom left;
    without it the picture is the HUD alone."""
    d = tmpdir()
    plain = render_plain(os.path.join(d, "a.png"), "--size", "960x540", "--time", "30")
    stats = render_plain(os.path.join(d, "b.png"), "--size", "960x540", "--time", "30", "--stats")
    assert diff_count(plain, stats, rows=(420, 520)) > 3000
    assert diff_count(plain, stats, rows=(0, 400)) == 0
    assert "--stats" in run([RENDER, "--help"]).stdout
    # no room for it on a narrow picture: left out rather than cut off
    narrow = [render_plain(os.path.join(d, n), "--size", "320x300", "--time", "30", *a)
              for n, a in (("c.png", []), ("e.png", ["--stats"]))]
    assert diff_count(*narrow) == 0


if __name__ == "__main__":
    import sys
    if sys.argv[1:] == ["--refresh-golden"]:
        refresh_golden()
    else:
        main(globals())
