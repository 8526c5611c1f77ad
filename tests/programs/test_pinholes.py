"""coaster-render: no pinholes of sky in the ground. The ground was fine tiles near the track and
coarse ones beyond, meeting in T-junctions along |x|, |z| = 200 m, where the rasterizer's rounding
left single pixels of sky that twinkled from frame to frame (issue 26).

An isolated sky pixel is one that looks like sky (test_render's is_sky: the gradient from the
horizon's pale blue to the zenith's deep one), below the horizon (below the topmost grass pixel of
its column), with at most 3 of its 8 neighbours sky-like: a hole, not the sky's edge. Pictures are
drawn without the HUD, at 960x540, as the README's are."""
import os

from harness import main, prog, run, slow, tmpdir
from pngread import read_png

RENDER = prog("coaster-render")
SIZE = ["--size", "960x540", "--no-hud", "--no-scenery"]  # the ground alone: a tree's crown over the horizon is no hole


def is_sky(p):  # not the train's deeper blue (its red under a third of its blue)
    return p[2] > 190 and p[2] >= p[1] and p[2] - p[0] > 20 and p[0] > 0.3 * p[2]


def is_grass(p):
    return p[1] > p[0] and p[1] > p[2]


def pinholes(img):
    sky = [[is_sky(img.px(x, y)) for x in range(img.w)] for y in range(img.h)]
    found = []
    for x in range(1, img.w - 1):
        top = next((y for y in range(img.h) if is_grass(img.px(x, y))), img.h)
        for y in range(max(top, 1), img.h - 1):
            if sky[y][x] and sum(sky[y + dy][x + dx] for dy in (-1, 0, 1) for dx in (-1, 0, 1)) - 1 <= 3:
                found.append((x, y))
    return found


def count(views):
    """{view: pinholes} of each view (track args, camera, time) that has any."""
    d, bad = tmpdir(), {}
    for track, camera, t in views:
        out = os.path.join(d, "p.png")
        r = run([RENDER, *SIZE, *track, "--camera", camera, "--time", str(t), "--out", out])
        assert r.returncode == 0, r.stderr
        holes = pinholes(read_png(out))
        if holes:
            bad[(" ".join(track) or "default", camera, t)] = holes
    return bad


def test_no_pinholes():
    """Views where the old ground showed holes (1 or 2 each), and the README's free view."""
    views = [([], "free", 20), ([], "follow", 68), ([], "ride", 64), (["--random", "1"], "follow", 25),
             (["--random", "7"], "follow", 55), (["--random", "7"], "ride", 40)]
    bad = count(views)
    assert not bad, f"{sum(len(v) for v in bad.values())} isolated sky pixels below the horizon: {bad}"


@slow
def test_no_pinholes_anywhere():
    """Every camera at five times, on the default track and two random ones (45 pictures)."""
    views = [(track, camera, t) for track in ([], ["--random", "1"], ["--random", "7"])
             for camera in ("free", "follow", "ride") for t in (10, 25, 40, 55, 70)]
    bad = count(views)
    assert not bad, f"{sum(len(v) for v in bad.values())} isolated sky pixels below the horizon: {bad}"


def test_a_hole_is_found():
    """The count itself: a sky pixel punched into grass is one, the sky's own edge is none."""
    class Img:
        w, h = 8, 8

        def px(self, x, y):
            return (204, 222, 240) if y < 2 or (x, y) == (4, 5) else (107, 148, 97)
    assert pinholes(Img()) == [(4, 5)]


if __name__ == "__main__":
    main(globals())
