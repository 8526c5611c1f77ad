"""tools/plot-ride (installed as coaster-plot) and the HUD's chart: the three loads on one chart over
the active limits' bands, checked in the pictures by their colours."""
import glob
import os
import shutil
import subprocess

from harness import ROOT, main, one_line_error, prog, run, slow, tmpdir
from pngread import diff_count, read_png

PLOT = os.path.join(ROOT, "tools", "plot-ride")
RIDE, RENDER = prog("coaster-ride"), prog("coaster-render")

# plot-ride's colours (tools/plot-ride): the curves, and comfort's vertical band (#1f77b4 at 0.14
# over white) where no other band lies
VERT, LAT, LONG = (31, 119, 180), (214, 39, 40), (44, 160, 44)
SPEED, HEIGHT = (148, 103, 189), (140, 86, 75)
BAND = (224, 236, 245)
# the HUD's (frontends/scene/hud.c): the curves, and comfort's vertical band (the curve's colour at
# 0.3 over the chart's opaque ground, 0.06 0.07 0.1)
HUD_VERT, HUD_LAT, HUD_LONG = (89, 199, 255), (255, 89, 204), (140, 230, 89)
HUD_BAND = (38, 72, 94)
CHART = (10, 40, 200, 110)  # at 960x540 (scale 1) the compact HUD's chart lies in here, under its three lines


def near(p, rgb, tol):
    return all(abs(c - w) <= tol for c, w in zip(p, rgb))


def count(img, rgb, box, tol=2, step=1):
    x0, y0, x1, y1 = box
    return sum(1 for y in range(y0, y1, step) for x in range(x0, x1, step) if near(img.px(x, y), rgb, tol))


def log(d, name, seconds, *args):
    path = os.path.join(d, name)
    r = run([RIDE, "--seconds", str(seconds), "--log", path, "--quiet", *args])
    assert r.returncode == 0, r.stderr
    return path


def plot(*args):
    r = run([PLOT, *args])
    assert r.returncode == 0, r.stderr
    assert r.stderr == "" and r.stdout.startswith("plot-ride: wrote "), (r.stdout, r.stderr)
    return read_png(args[-1])


def panels(img):
    """The plot boxes, from their black frames: (x0, y0, x1, y1) inside each, top first."""
    black = lambda p: max(p) < 40  # noqa: E731
    rows = [y for y in range(img.h) if sum(1 for x in range(0, img.w, 2) if black(img.px(x, y))) > img.w // 4]
    assert len(rows) % 2 == 0, rows
    boxes = []
    for top, bottom in zip(rows[0::2], rows[1::2]):
        cols = [x for x in range(img.w) if all(black(img.px(x, y)) for y in range(top, bottom, 5))]
        boxes.append((cols[0] + 1, top + 1, cols[-1], bottom))
    return boxes


@slow
def test_the_loads_chart_and_the_ride_beneath():
    d = tmpdir()
    img = plot(log(d, "ride.csv", 30), os.path.join(d, "ride.png"))
    assert (img.w, img.h) == (1400, 900)
    boxes = panels(img)
    assert len(boxes) == 2, boxes
    (ax0, ay0, ax1, ay1), (bx0, by0, bx1, by1) = boxes
    assert (ax0, ax1) == (bx0, bx1), boxes  # the panels' x axes line up exactly
    assert ay1 - ay0 > 2 * (by1 - by0) > 200, boxes  # the loads' panel the larger
    loads, ride = boxes
    for rgb in (VERT, LAT, LONG):
        assert count(img, rgb, loads, 0) > 300, rgb
        assert count(img, rgb, ride, 0) == 0, rgb
    for rgb in (SPEED, HEIGHT):
        assert count(img, rgb, ride, 0) > 300, rgb
        assert count(img, rgb, loads, 0) == 0, rgb
    band = count(img, BAND, loads, 1)
    assert band > 0.4 * (ax1 - ax0) * (ay1 - ay0), band  # -1.0..+4.5 g of a range a little wider
    assert count(img, BAND, ride, 1) == 0
    # the legends sit above the panels, off the curves: the curves' colours in the bands above
    above = (ax0, ay0 - 60, ax1, ay0 - 5)
    assert all(count(img, rgb, above, 0) > 10 for rgb in (VERT, LAT, LONG))
    assert count(img, SPEED, (bx0, by0 - 60, bx1, by0 - 5), 0) > 10


@slow
def test_astm_draws_other_bands():
    d = tmpdir()
    ride = log(d, "ride.csv", 30)
    comfort = plot(ride, os.path.join(d, "comfort.png"))
    astm = plot("--limits", "astm", ride, os.path.join(d, "astm.png"))
    loads = panels(astm)[0]
    assert diff_count(comfort, astm) > 100000
    assert count(astm, BAND, loads, 1) == 0  # no band alone: every load there has its axes' bands
    # the 0.2 s bands of vertical and longitudinal (6 g) reach above comfort's box, pale
    assert all(count(astm, rgb, loads, 0) > 300 for rgb in (VERT, LAT, LONG))
    x0, y0, x1, y1 = loads
    top = astm.px((x0 + x1) // 2 + 1, y0 + 30)
    assert top != (255, 255, 255) and min(top) > 225, top


@slow
def test_limits_are_the_librarys():
    """The bands plot-ride draws are the library's: coaster_limits_default's box, and
    coaster_limit_astm per axis at 0.2 s and 12 s."""
    d = tmpdir()
    src = os.path.join(d, "limits.c")
    with open(src, "w") as f:
        f.write('#include <stdio.h>\n#include "coaster.h"\nint main(void) {\n'
                '    coaster_limits l = coaster_limits_default();\n'
                '    float s[2] = {0.2f, 12.0f}; int j;\n'
                '    printf("vert box %.1f %.1f\\nlat box %.1f %.1f\\n", l.vert_min, l.vert_max, -l.lat_max, l.lat_max);\n'
                '    for (j = 0; j < 2; j++) {\n'
                '        const char *d = j ? "12" : "0.2";\n'
                '        printf("vert %s %.1f %.1f\\n", d, -coaster_limit_astm(COASTER_AXIS_AIR, s[j]), coaster_limit_astm(COASTER_AXIS_UP, s[j]));\n'
                '        printf("lat %s %.1f %.1f\\n", d, -coaster_limit_astm(COASTER_AXIS_SIDE, s[j]), coaster_limit_astm(COASTER_AXIS_SIDE, s[j]));\n'
                '        printf("long %s %.1f %.1f\\n", d, -coaster_limit_astm(COASTER_AXIS_FRONT, s[j]), coaster_limit_astm(COASTER_AXIS_BACK, s[j]));\n'
                '    }\n    return 0;\n}\n')
    exe = os.path.join(d, "limits")
    cc = os.environ.get("CC", "cc")
    # from the library's sources, not the build's archive: a sanitizer build's objects need its runtime
    lib_src = sorted(glob.glob(os.path.join(ROOT, "lib", "*.c")))
    r = subprocess.run([cc, "-std=c99", "-O1", "-I", os.path.join(ROOT, "lib"), src, *lib_src, "-lm", "-o", exe],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lib = run([exe]).stdout.split("\n")
    comfort = run([PLOT, "--print-limits"])
    astm = run([PLOT, "--print-limits", "--limits", "astm"])
    assert comfort.returncode == 0 and astm.returncode == 0
    assert comfort.stdout.split("\n")[:-1] == lib[:2], (comfort.stdout, lib)
    assert sorted(astm.stdout.split("\n")[:-1]) == sorted(lib[2:-1]), (astm.stdout, lib)


def vlines(img, box):
    """The vertical lines across box: runs of columns darker than the columns 4 pixels either side in
    4 rows of 5, each as (its darkest column, that column's commonest colour)."""
    x0, y0, x1, y1 = box
    rows = range(y0 + 2, y1 - 2, 3)
    dark = [x for x in range(x0 + 4, x1 - 4)
            if sum(1 for y in rows if sum(img.px(x, y)) + 20 < min(sum(img.px(x - 4, y)), sum(img.px(x + 4, y))))
            >= 0.8 * len(rows)]
    lines, run = [], []
    for x in dark + [None]:
        if run and (x is None or x != run[-1] + 1):
            best = min(run, key=lambda c: sum(sum(img.px(c, y)) for y in rows))
            colours = [img.px(best, y) for y in rows]
            lines.append((best, max(set(colours), key=colours.count)))
            run = []
        if x is not None:
            run.append(x)
    return lines


@slow
def test_time_axis_laps_joints_and_two_logs():
    d = tmpdir()
    a = log(d, "physics.csv", 45, "--log-every", "4")  # a lap and a bit: three joints, the last the lap's
    b = log(d, "classic.csv", 45, "--mode", "classic", "--log-every", "4")
    dist = plot(a, b, os.path.join(d, "dist.png"))
    img = plot("--x", "time", a, b, os.path.join(d, "time.png"))
    assert diff_count(dist, img) > 10000
    with open(a) as f:
        rows = [line.split(",") for line in f][1:]
    t_lap = next(float(r[0]) for r in rows if r[1] == "1")
    for pic in (dist, img):
        for box in panels(pic):  # the lap dark, the two segment joints before it light, in both panels
            lines = vlines(pic, box)
            laps = [x for x, rgb in lines if rgb == (85, 85, 85)]
            assert len(lines) == 3 and laps == [lines[2][0]], (box, lines)
    x0, _, x1, _ = panels(img)[0]  # where the time says
    assert abs(laps[0] - (x0 + (x1 - x0) * (t_lap - float(rows[0][0])) / (float(rows[-1][0]) - float(rows[0][0])))) < 3


def test_help_and_bad_usage():
    r = run([PLOT, "--help"])
    assert r.returncode == 0 and r.stdout.startswith("usage: plot-ride ") and "gnuplot" in r.stdout
    assert "--limits comfort|astm" in r.stdout and "--x distance|time" in r.stdout and r.stderr == ""
    d = tmpdir()
    ride = log(d, "ride.csv", 2)
    out = os.path.join(d, "out.png")
    for args, needle in (([], "usage"), ([ride], "usage"), ([ride, ride, ride, out], "usage"),
                         (["--x", "sideways", ride, out], "--x sideways"), (["--limits", "nasa", ride, out], "--limits nasa"),
                         (["--limits"], "--limits needs a value"), (["--bogus", ride, out], "--bogus"),
                         ([os.path.join(d, "none.csv"), out], "no such log"), ([ride, ride], "OUT.png"),
                         (["--print-limits", ride], "no files")):
        one_line_error(run([PLOT, *args]), 2, needle)
    with open(os.path.join(d, "junk.csv"), "w") as f:
        f.write("a,b\n1,2\n")
    one_line_error(run([PLOT, os.path.join(d, "junk.csv"), out]), 2, "not a coaster-ride log")
    assert not os.path.exists(out)
    assert plot("--limits=astm", "--x=time", ride, out).w == 1400  # the = forms too


def test_without_gnuplot():
    """gnuplot is needed at run time: without it, one line saying so (exit 1)."""
    d = tmpdir()
    bin_ = os.path.join(d, "bin")
    os.mkdir(bin_)
    for tool in ("basename", "sh"):
        os.symlink(shutil.which(tool), os.path.join(bin_, tool))
    ride = log(d, "ride.csv", 2)
    r = subprocess.run([PLOT, ride, os.path.join(d, "out.png")], capture_output=True, text=True, env={"PATH": bin_})
    one_line_error(r, 1, "gnuplot is needed at run time")
    assert not os.path.exists(os.path.join(d, "out.png"))


def test_hud_chart_shows_the_three_loads_over_the_band():
    d = tmpdir()
    out = os.path.join(d, "hud.png")
    r = run([RENDER, "--size", "960x540", "--out", out])
    assert r.returncode == 0, r.stderr
    img = read_png(out)
    chart = CHART
    for rgb in (HUD_VERT, HUD_LAT, HUD_LONG):
        assert count(img, rgb, chart, 0) > 20, rgb
    assert count(img, HUD_BAND, chart, 3) > 2000  # of the compact chart's 120 x 32 box
    bare = os.path.join(d, "bare.png")
    assert run([RENDER, "--size", "960x540", "--out", bare, "--no-hud"]).returncode == 0
    bare = read_png(bare)
    for rgb in (HUD_VERT, HUD_LAT, HUD_LONG, HUD_BAND):  # none of them is the scene's
        assert count(bare, rgb, chart, 3) == 0, rgb
    small = os.path.join(d, "small.png")  # below 300 lines the chart is left out
    assert run([RENDER, "--size", "480x270", "--out", small]).returncode == 0
    small = read_png(small)
    assert count(small, HUD_BAND, (0, 0, 480, 270), 3) == 0 and count(small, HUD_VERT, (0, 0, 480, 270), 0) == 0


def test_hud_chart_astm():
    """--limits astm: the library's bands by duration, the same curves."""
    d = tmpdir()
    a, b = os.path.join(d, "comfort.png"), os.path.join(d, "astm.png")
    assert run([RENDER, "--size", "960x540", "--out", a]).returncode == 0
    r = run([RENDER, "--size", "960x540", "--limits", "astm", "--out", b])
    assert r.returncode == 0, r.stderr
    comfort, astm = read_png(a), read_png(b)
    chart = CHART
    assert count(astm, HUD_BAND, chart, 3) < 100 and diff_count(comfort, astm) > 3000
    for rgb in (HUD_VERT, HUD_LAT, HUD_LONG):
        assert count(astm, rgb, chart, 0) > 20, rgb


if __name__ == "__main__":
    main(globals())
