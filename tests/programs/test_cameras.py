"""The cameras as a rider and an onlooker see them: the ride camera keeps track ahead in view over
whole laps (the default ride and seeds 1-20), and the free camera frames the whole track."""
import json
import os
import time

from harness import main, prog, run, slow, tmpdir
from pngread import read_png

RENDER = prog("coaster-render")
W, H = 160, 90


def is_rail(p):
    """The rails' red, lit or shaded (the ties and the station's roof aside, nothing else is red)."""
    r, g, b = p[0], p[1], p[2]
    return r > 50 and r > 2 * g and r > 2 * b


def rail_fraction(img):
    return sum(1 for y in range(img.h) for x in range(img.w) if is_rail(img.px(x, y))) / (img.w * img.h)


def lap_frames(d, track, fps):
    """A ride-camera frame every 1/fps s over the first lap (coaster-ride's statistics time it)."""
    j = os.path.join(d, "ride.json")
    r = run([prog("coaster-ride"), *track, "--seconds", "300", "--quiet", "--json", j])
    assert r.returncode == 0, r.stderr
    lap = json.load(open(j))["stats"]["lap_time_s"]
    assert lap > 10, lap
    n = int(lap * fps)
    out = os.path.join(d, "f%04d.png")
    r = run([RENDER, *track, "--camera", "ride", "--no-hud", "--size", f"{W}x{H}", "--frames", str(n),
             "--fps", str(fps), "--time", "0", "--out", out], timeout=600)
    assert r.returncode == 0, r.stderr
    return [read_png(out % i) for i in range(n)]


def check_ride(track, fps):
    d = tmpdir()
    frames = lap_frames(d, track, fps)
    bad = [(i / fps, round(100 * f, 2)) for i, f in enumerate(map(rail_fraction, frames)) if f < 0.01]
    assert not bad, f"{track}: the track covers under 1% of the ride camera's picture at (s, %): {bad[:10]}"
    return len(frames)


@slow
def test_ride_camera_sees_the_track_ahead_on_the_default_ride():
    n = check_ride([], 8)
    assert n > 250, n


@slow
def test_ride_camera_sees_the_track_ahead_on_seeds_1_to_20():
    t0, n = time.monotonic(), 0
    for seed in range(1, 21):
        n += check_ride(["--random", str(seed)], 4)
    print(f"  {n} frames of 20 random tracks checked in {time.monotonic() - t0:.0f} s")


def test_free_camera_frames_every_track():
    """The rails reach no edge of the picture: the free camera fits the whole track with a margin."""
    d = tmpdir()
    for track in ([], ["--random", "1"], ["--random", "5"], ["--random", "9"], ["--random", "14"]):
        out = os.path.join(d, "free.png")
        r = run([RENDER, *track, "--camera", "free", "--no-hud", "--size", "320x180", "--out", out])
        assert r.returncode == 0, r.stderr
        img = read_png(out)
        edge = [(x, y) for y in range(img.h) for x in range(img.w)
                if (x < 2 or y < 2 or x >= img.w - 2 or y >= img.h - 2) and is_rail(img.px(x, y))]
        assert not edge, f"{track}: rails at the picture's edge: {edge[:5]}"
        assert rail_fraction(img) > 0.003, f"{track}: the track is too small to see ({rail_fraction(img):.4f})"


if __name__ == "__main__":
    main(globals())
