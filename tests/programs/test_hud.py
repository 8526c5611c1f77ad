"""The HUD (frontends/scene/hud.c): its share of a 1280x720 frame in each layout (compact, the
default; full; off), measured as the pixels that differ from the same frame with --no-hud; the
force envelope's verdict in words (--print-hud); crisp type (a whole-number scale, no blended
glyph edge); coaster-view's U key cycling the layouts."""
import os
import re

from harness import main, prog, run, slow, tmpdir
from pngread import diff_count, read_png

RENDER = prog("coaster-render")
W, H = 1280, 720
LIMIT = 0.05  # issue 26: at most 5% of the frame's pixels at 1280x720 by default
TEXT = (255, 230, 128)  # the compact HUD's first line (1, 0.9, 0.5)


def frame(d, name, *args):
    out = os.path.join(d, name)
    r = run([RENDER, "--size", f"{W}x{H}", "--out", out, *args])
    assert r.returncode == 0, r.stderr
    return read_png(out)


def area(d, *args, hud=()):
    """The HUD's share of the frame: the pixels that differ from the frame with --no-hud."""
    a = frame(d, "hud.png", *args, *hud)
    b = frame(d, "bare.png", *args, "--no-hud")
    return diff_count(a, b) / (W * H)


def hud_text(*args):
    r = run([RENDER, "--size", "640x360", "--out", os.path.join(tmpdir(), "t.png"), "--print-hud", *args])
    assert r.returncode == 0, r.stderr
    return r.stdout.splitlines()


def compact_within(d, shots):
    for cam, t in shots:
        args = ("--camera", cam, "--time", str(t))
        compact = area(d, *args)
        assert 0.005 < compact <= LIMIT, f"{cam} at {t} s: the HUD covers {compact:.2%} of the frame"
        print(f"      compact HUD, {cam} camera at {t} s: {compact:.2%} of {W}x{H}")


def test_compact_is_at_most_5_percent_full_is_more_off_is_none():
    d = tmpdir()
    compact_within(d, [("follow", 10), ("free", 10), ("ride", 10)])
    compact = area(d, "--camera", "follow")
    assert area(d, "--camera", "follow", hud=("--hud", "compact")) == compact  # compact is the default
    full = area(d, "--camera", "follow", hud=("--hud", "full"))
    assert full > 2 * compact, (compact, full)
    assert area(d, "--camera", "follow", hud=("--hud", "off")) == 0
    print(f"      full HUD, follow camera at 10 s: {full:.2%}; off: 0")


@slow
def test_compact_is_at_most_5_percent_over_the_ride():
    d = tmpdir()
    compact_within(d, [("follow", t) for t in (5, 20, 30, 45)] + [("free", 30), ("ride", 30)])
    for cam in ("free", "ride"):
        compact, full = area(d, "--camera", cam), area(d, "--camera", cam, hud=("--hud", "full"))
        assert full > 2 * compact, (cam, compact, full)
        assert area(d, "--camera", cam, hud=("--hud", "off")) == 0
        print(f"      full HUD, {cam} camera at 10 s: {full:.2%}; off: 0")
    # a random track's seed adds a note: still within
    assert area(d, "--random", "3") <= LIMIT


def test_the_envelope_in_words():
    inside = hud_text("--time", "30")
    assert inside[2] == "ok - within comfort", inside
    assert inside[0].endswith(" km/h  height 2.5 m") and " m/s  " in inside[0], inside
    assert inside[1].startswith("g vert +") and "  lat " in inside[1] and "  long " in inside[1], inside
    assert inside[-1] == "" and len(inside) == 4, inside  # three lines, then the frame's end
    # unbanked, the default ride is thrown sideways past comfort's 0.5 g (test_ride: outside)
    outside = hud_text("--time", "30", "--bank", "none")
    m = re.fullmatch(r"lateral (\d+\.\d\d) g over 0\.5 g for (\d+\.\d\d) s at (\d+) m", outside[2])
    assert m, outside
    load, held, at = float(m.group(1)), float(m.group(2)), int(m.group(3))
    assert load > 0.5 and held >= 0.2 and 0 < at < 267, outside
    # the same figures as coaster-ride's over the same 30 s: the largest lateral, the longest outside
    r = run([prog("coaster-ride"), "--bank", "none", "--seconds", "30"])
    lat = float(re.search(r"lateral (\d+\.\d+) g max", r.stderr).group(1))
    longest = float(re.search(r"longest outside (\d+\.\d+) s", r.stderr).group(1))
    assert abs(load - lat) <= 0.01 and abs(held - longest) <= 0.02, (outside[2], r.stderr)
    # full: the readouts, the verdict and the loads so far; off: nothing
    full = hud_text("--time", "30", "--bank", "none", "--hud", "full")
    assert full[0] == "mode physics  bank none  camera follow" and outside[2] in full, full
    assert any(line.startswith("so far: vertical +") and "lateral up to %.2f g" % load in line for line in full), full
    assert hud_text("--hud", "off") == [] and hud_text("--no-hud") == []


def test_the_limits_by_duration_in_words():
    d = tmpdir()
    assert hud_text("--time", "30", "--limits", "astm")[2] == "ok - within the astm limits"
    # test_limits' valley too tight: its dip pulls past the 6 g "up" limit
    b, v = (-14.14, -20, -14.14), (3.535, 0, -3.535)
    segs = [((20, 2, 0), (20, 2, 11.05), (11.05, 2, 20), (0, 2, 20)),
            ((0, 2, 20), (-11.05, 2, 20), (-20, 2, 11.05), (-20, 2, 0)),
            ((-20, 2, 0), (-20, 2, -5), (b[0] - v[0], -20, b[2] - v[2]), b),
            (b, (b[0] + v[0], -20, b[2] + v[2]), (-5, 2, -20), (0, 2, -20)),
            ((0, 2, -20), (11.05, 2, -20), (20, 2, -11.05), (20, 2, 0))]
    path = os.path.join(d, "dip.txt")
    with open(path, "w") as f:
        f.write("lift 7\n" + "".join("%g %g %g\n" % p for s in segs for p in s))
    lines = hud_text("--track", path, "--time", "60", "--limits", "astm")
    assert re.fullmatch(r"up \d+\.\d\d g over its 6 g limit for \d+\.\d\d s at \d+ m", lines[2]), lines
    full = hud_text("--track", path, "--time", "60", "--limits", "astm", "--hud", "full")
    assert any(line.startswith("margin g") for line in full), full  # each axis's margin, in full


def runs(cells):
    """Lengths and starts of the runs of True in a sequence."""
    out, start = [], None
    for i, c in enumerate(list(cells) + [False]):
        if c and start is None:
            start = i
        elif not c and start is not None:
            out.append((start, i - start))
            start = None
    return out


def test_the_type_is_crisp():
    """At 720p the font is drawn at 2x from a whole pixel: every stroke of the first line is the
    text's colour exactly, in runs of whole glyph units (2 pixels) from the line's origin, with
    no pixel half way to it."""
    d = tmpdir()
    img = frame(d, "crisp.png", "--camera", "free")
    x0, y0, x1, y1 = 10, 10, 500, 10 + 22  # the first line at scale 2 (11 units a line)
    exact = [[img.px(x, y) == TEXT for x in range(x0, x1)] for y in range(y0, y1)]
    assert sum(map(sum, exact)) > 500
    for y, row in enumerate(exact):
        for start, n in runs(row):
            assert start % 2 == 0 and n % 2 == 0, f"row {y0 + y}: a run of {n} from x {x0 + start}"
    for x in range(x1 - x0):
        for start, n in runs(row[x] for row in exact):
            assert start % 2 == 0 and n % 2 == 0, f"column {x0 + x}: a run of {n} from y {y0 + start}"
    near = sum(1 for y in range(y0, y1) for x in range(x0, x1) if img.px(x, y) != TEXT
               and all(abs(c - t) <= 60 for c, t in zip(img.px(x, y), TEXT)))
    assert near == 0, f"{near} pixels blended towards the text's colour"


def test_help_and_flags():
    h = run([RENDER, "--help"]).stdout
    assert "--hud MODE" in h and "compact (default), full or off (--no-hud)" in h and "--print-hud" in h
    r = run([RENDER, "--hud", "big", "--out", os.path.join(tmpdir(), "x.png")])
    assert r.returncode == 2 and "--hud: 'big' is not full, compact or off" in r.stderr, r.stderr


def test_view_key_u_cycles_the_layouts():
    """coaster-view: U goes compact -> full -> off -> compact; H's help says so."""
    from xvfb import Xvfb
    view = prog("coaster-view")
    d = tmpdir()
    with Xvfb() as x:
        env = dict(os.environ, DISPLAY=x.display)
        if "COASTER_VIEW_ASAN_OPTIONS" in env:
            env["ASAN_OPTIONS"] = env["COASTER_VIEW_ASAN_OPTIONS"]
        imgs = []
        for n in range(4):
            s = os.path.join(d, f"u{n}.txt")
            with open(s, "w") as f:
                f.write("".join(f"{k + 1} key U\n" for k in range(n)))
            shot = os.path.join(d, f"u{n}.png")
            r = run([view, "--frame-dt", "0.0166667", "--size", "640x360", "--camera", "free", "--frames", "30",
                     "--script", s, "--screenshot", shot], env=env)
            assert r.returncode == 0, r.stderr
            imgs.append(read_png(shot))
        r = run([view, "--help"], env=env)
    compact, full, off, again = imgs
    assert diff_count(compact, again) == 0  # a full turn
    yellow = lambda img: sum(1 for y in range(0, 180) for x in range(320) if img.px(x, y) == TEXT)
    assert yellow(compact) > 100 and yellow(off) == 0, (yellow(compact), yellow(off))
    assert diff_count(full, off) > 2 * diff_count(compact, off)
    assert "U HUD: compact / full / off" in r.stdout


if __name__ == "__main__":
    main(globals())
