"""coaster-track's NoLimits 2 track spline CSV, as users exchange it with FVD++, KexEdit or NL2:
the export's format; analytic curves written here (not by the exporter) imported back within the
tolerance, bank within 1 degree; and every malformed file refused with one line file:line: what.
(tests/test_nl2.c does the round trips of the default and random tracks.)"""
import math
import os
import re

from harness import ROOT, main, one_line_error, prog, run, slow, tmpdir, write

TRACK = prog("coaster-track")
FILES = [os.path.join(ROOT, "data", f"track-{i}.txt") for i in (1, 2, 3)]
HEADER = "\t".join(f'"{n}"' for n in ["No.", "PosX", "PosY", "PosZ", "FrontX", "FrontY", "FrontZ",
                                       "LeftX", "LeftY", "LeftZ", "UpX", "UpY", "UpZ"])
TOL = 0.01


# ---- vectors and analytic curves (position, unit front, unit up at a parameter) ----------
def sub(a, b): return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def norm(a): return math.sqrt(dot(a, a))
def unit(a): n = norm(a); return [a[0] / n, a[1] / n, a[2] / n]
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def banked(front, deg):
    """The upright up (perpendicular to front, in its vertical plane) rolled deg towards the
    rider's right (front x up), as the library's bank lines roll."""
    up0 = unit(sub([0, 1, 0], [front[0] * front[1], front[1] * front[1], front[2] * front[1]]))
    right = cross(front, up0)
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return [c * up0[k] + s * right[k] for k in range(3)]


def helix(th):
    """A helix wound round a ring (4 turns of radius 6 round a 40 m circle), banked 15 degrees."""
    R, r, n = 40.0, 6.0, 4
    def p(t):
        return [(R + r * math.cos(n * t)) * math.cos(t), 15 + r * math.sin(n * t), (R + r * math.cos(n * t)) * math.sin(t)]
    h = 1e-6
    f = unit(sub(p(th + h), p(th - h)))
    return p(th), f, banked(f, 15.0)


def vertical_loop(th):
    """A vertical circle, radius 15, its frame's up towards the centre (the rider inverted at the top)."""
    R = 15.0
    return [R * math.sin(th), 1 + R - R * math.cos(th), 0.0], [math.cos(th), math.sin(th), 0.0], [-math.sin(th), math.cos(th), 0.0]


def banked_circle(th):
    """A level circle, radius 30, turning right and banked 30 degrees into the turn."""
    R = 30.0
    f = [-math.sin(th), 0.0, math.cos(th)]
    return [R * math.cos(th), 5.0, R * math.sin(th)], f, banked(f, 30.0)


def csv_text(curve, n, eol="\n"):
    lines = [HEADER]
    for i in range(n):
        p, f, u = curve(2 * math.pi * i / n)
        left = cross(u, f)
        lines.append("\t".join([str(i + 1)] + ["%.6f" % v for v in p + f + left + u]))
    return eol.join(lines) + eol


def read_rows(path):
    with open(path) as fh:
        lines = fh.read().splitlines()
    return lines[0], [[float(v) for v in line.split("\t")] for line in lines[1:]]


def nearest(curve, q, th0, span):
    """The curve parameter nearest q, searched around th0 (+-span), then refined."""
    best = min((th0 + span * k / 40.0 for k in range(-40, 41)), key=lambda t: norm(sub(curve(t)[0], q)))
    lo, hi = best - span / 40.0, best + span / 40.0
    for _ in range(40):
        a, b = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        if norm(sub(curve(a)[0], q)) < norm(sub(curve(b)[0], q)):
            hi = b
        else:
            lo = a
    return 0.5 * (lo + hi)


def import_csv(d, text, name="in.csv", extra=()):
    src, out = write(os.path.join(d, name), text), os.path.join(d, "out.txt")
    r = run([TRACK, "import", "--nl2", src, "-o", out] + list(extra))
    return r, out


def recovers(curve, rows):
    """Import the curve's CSV, export the result at a fine step: every exported row within the
    tolerance of the curve, its up within 1 degree of the curve's."""
    d = tmpdir()
    r, out = import_csv(d, csv_text(curve, rows))
    assert r.returncode == 0, r.stderr
    fine = os.path.join(d, "fine.csv")
    r = run([TRACK, "export", "--nl2", "--step", "0.05", out, "-o", fine])
    assert r.returncode == 0, r.stderr
    _, got = read_rows(fine)
    th, worst, roll = 0.0, 0.0, 0.0
    th = nearest(curve, got[0][1:4], 0.0, math.pi)
    for i, row in enumerate(got):
        th = nearest(curve, row[1:4], th, 0.02 if i else 0.05)
        p, f, u = curve(th)
        worst = max(worst, norm(sub(p, row[1:4])))
        roll = max(roll, math.degrees(math.acos(max(-1.0, min(1.0, dot(u, unit(row[10:13])))))))
    assert worst <= TOL + 2e-6, f"{worst:.5f} m from the curve"
    assert roll <= 1.0, f"up {roll:.3f} degrees off"
    return worst, roll


# ---- the export ----------------------------------------------------------------------------
def test_export_is_nl2_csv():
    d = tmpdir()
    out = os.path.join(d, "t.csv")
    r = run([TRACK, "export", "--nl2"] + FILES + ["-o", out])
    assert r.returncode == 0, r.stderr
    header, rows = read_rows(out)
    assert header == HEADER
    with open(out) as fh:
        first = fh.read().splitlines()[1].split("\t")
    assert first[0] == "1" and all(len(v.split(".")[1]) == 6 for v in first[1:]), first
    assert [int(row[0]) for row in rows] == list(range(1, len(rows) + 1))
    gaps = [norm(sub(rows[(i + 1) % len(rows)][1:4], rows[i][1:4])) for i in range(len(rows))]
    assert max(gaps) < 0.101 and min(gaps) > 0.099, (min(gaps), max(gaps))  # 0.1 m, and the first row not repeated
    for row in rows:
        f, left, u = row[4:7], row[7:10], row[10:13]
        assert abs(norm(f) - 1) < 1e-5 and abs(norm(u) - 1) < 1e-5 and abs(dot(f, u)) < 1e-5
        assert norm(sub(left, cross(u, f))) < 1e-5  # Left = Up x Front, the rider's left


def test_export_step():
    d = tmpdir()
    out = os.path.join(d, "t.csv")
    r = run([TRACK, "export", "--nl2", "--step", "2"] + FILES + ["-o", out])
    assert r.returncode == 0, r.stderr
    _, rows = read_rows(out)
    assert 125 <= len(rows) <= 140, len(rows)  # 266.6 m of the default track, divided evenly


# ---- analytic curves --------------------------------------------------------------------------
def test_helix_is_recovered():
    recovers(helix, 1200)


def test_vertical_loop_is_recovered():
    recovers(vertical_loop, 400)


def test_banked_circle_is_recovered():
    recovers(banked_circle, 800)


def test_crlf_bom_and_a_repeated_first_row_are_accepted():
    d = tmpdir()
    plain = csv_text(banked_circle, 400)
    r, out = import_csv(d, plain)
    assert r.returncode == 0, r.stderr
    want = open(out).read()
    for variant in ("\ufeff" + plain, plain.replace("\n", "\r\n")):
        r, out = import_csv(d, variant)
        assert r.returncode == 0, r.stderr
        assert open(out).read() == want
    lines = plain.splitlines()
    again = lines[1].split("\t")
    again[0] = str(len(lines))
    r, out = import_csv(d, plain + "\t".join(again) + "\n")  # the loop closed by repeating row 1
    assert r.returncode == 0, r.stderr
    assert open(out).read() == want


# ---- refusals ------------------------------------------------------------------------------
def test_a_long_field_is_refused_not_cut():
    d = tmpdir()
    lines = csv_text(banked_circle, 100).splitlines()
    f = lines[3].split("\t")
    f[1] = f[1] + "0" * 70 + "1"  # still a number, but longer than a field may be
    one_line_error(import_csv(d, "\n".join(lines[:3] + ["\t".join(f)] + lines[4:]) + "\n")[0], 2, "in.csv:4:", "longer than 63")
    one_line_error(import_csv(d, "\n".join(lines[:5]) + "\n\0\n")[0], 2, "in.csv:6:", "NUL")


def bad_rows(edit):
    """A good circle's CSV with row 3 (line 4) changed by edit(fields) -> fields or a line."""
    lines = csv_text(banked_circle, 64).splitlines()
    f = lines[3].split("\t")
    got = edit(f)
    lines[3] = got if isinstance(got, str) else "\t".join(got)
    return "\n".join(lines) + "\n"


def repeated_row():
    lines = csv_text(banked_circle, 64).splitlines()
    f = lines[2].split("\t")
    lines[3] = "\t".join(["3"] + f[1:])
    return "\n".join(lines) + "\n"


def scaled(f, lo, hi, s):
    return f[:lo] + ["%.6f" % (float(v) * s) for v in f[lo:hi]] + f[hi:]


BAD = [
    ("header", lambda: "No.\tX\tY\n" + csv_text(banked_circle, 64).split("\n", 1)[1], 1, "header"),
    ("12 numbers", lambda: bad_rows(lambda f: f[:-1]), 4, "13"),
    ("not a number", lambda: bad_rows(lambda f: f[:5] + ["x1"] + f[6:]), 4, "not a number"),
    ("NaN", lambda: bad_rows(lambda f: f[:2] + ["nan"] + f[3:]), 4, "NaN"),
    ("infinity", lambda: bad_rows(lambda f: f[:2] + ["-inf"] + f[3:]), 4, "NaN or infinite"),
    ("long Front", lambda: bad_rows(lambda f: scaled(f, 4, 7, 1.01)), 4, "Front is not a unit vector"),
    ("short Up", lambda: bad_rows(lambda f: scaled(f, 10, 13, 0.99)), 4, "Up is not a unit vector"),
    ("skew", lambda: bad_rows(lambda f: f[:10] + ["%.6f" % (float(f[10]) + 0.02 * float(f[4])),
                                                  "%.6f" % (float(f[11]) + 0.02 * float(f[5])),
                                                  "%.6f" % (float(f[12]) + 0.02 * float(f[6]))]), 4, "orthogonal"),
    ("mirrored", lambda: bad_rows(lambda f: scaled(f, 7, 10, -1.0)), 4, "Up x Front"),
    ("No. back", lambda: bad_rows(lambda f: ["2"] + f[1:]), 4, "increasing"),
    ("repeat", repeated_row, 4, "repeats"),
    ("3 rows", lambda: "\n".join(csv_text(banked_circle, 64).splitlines()[:4]) + "\n", 4, "at least 4"),
    ("empty", lambda: "", 1, "empty"),
]


def test_bad_files_are_refused_with_one_line():
    d = tmpdir()
    for what, make, line, needle in BAD:
        r, out = import_csv(d, make(), name="bad.csv")
        one_line_error(r, 2, f"bad.csv:{line}:", needle)
        assert not os.path.exists(out), what


def test_crlf_errors_name_the_line():
    d = tmpdir()
    text = bad_rows(lambda f: f[:-1]).replace("\n", "\r\n")
    r, _ = import_csv(d, "\ufeff" + text, name="bad.csv")
    one_line_error(r, 2, "bad.csv:4:", "13")


def test_a_fit_of_more_than_32_segments_is_written_with_no_rebuild():
    """0.3 refused this import (it needed more than its compiled 32 segments, and a rebuild); since
    0.4 the import sizes its track to the fit: it is written, and reads back as that many."""
    d = tmpdir()
    csv, out = os.path.join(d, "s.csv"), os.path.join(d, "s.txt")
    r = run([TRACK, "export", "--nl2", "--random", "2", "-o", csv])
    assert r.returncode == 0, r.stderr
    r = run([TRACK, "import", "--nl2", csv, "-o", out])
    assert r.returncode == 0, r.stderr
    m = re.search(r"wrote .*: (\d+) segments", r.stderr)
    assert m and int(m.group(1)) > 32, r.stderr
    info = run([TRACK, "info", "--track", out])
    assert info.returncode == 0 and f"{m.group(1)} segments" in info.stdout, info.stdout + info.stderr


if __name__ == "__main__":
    main(globals())
