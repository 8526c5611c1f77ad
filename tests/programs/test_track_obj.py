"""coaster-track export --obj: the rails, ties and supports as a Wavefront OBJ, read back here as
Blender or a slicer would: counts as the program reports them, every face index in range, unit
normals, each face wound counter-clockwise seen from its normal's side, and bounds where the
geometry (frontends/common/trackmesh.h, whose constants are read from the header) puts them.

Exact bounds need a track whose frame at its extremes is known: a flat rounded rectangle at
a fixed roll of 0, whose extremes lie on its straights (up is +y, lateral horizontal there), so
the mesh reaches the track's bounds plus a tie's half-length across, a rail's top above, and the
footings' ground below. On any other track (the default, random seeds) the supports are exact
(from coaster-render --print-supports), the ground is y = 0, and the rails and ties keep within
their cross-section's reach of the centreline (coaster-ride's log, a sample every 8 cm)."""
import json
import math
import os
import re

from harness import ROOT, main, one_line_error, prog, run, tmpdir, write

TRACK = prog("coaster-track")
RENDER = prog("coaster-render")
RIDE = prog("coaster-ride")
TRACKS = [[], ["--random", "7"], ["--random", "42"]]
EPS = 1e-3  # metres: the file's 5 decimals, --print-supports' 4, the ride log's 4


def constants():
    """TRACKMESH_* from trackmesh.h (and the SUPPORTS_* of supports.h it names), evaluated (a
    define may use an earlier one)."""
    c = {}
    for header in ("supports.h", "trackmesh.h"):
        with open(os.path.join(ROOT, "frontends", "common", header)) as f:
            for m in re.finditer(r"^#define (?:TRACKMESH|SUPPORTS)_(\w+) +(.+?)(?: +/\*.*)?$", f.read(), re.M):
                expr = re.sub(r"(\d)f\b", r"\1", m.group(2))
                c[m.group(1)] = eval(re.sub(r"(?:TRACKMESH|SUPPORTS)_(\w+)", lambda x: repr(c[x.group(1)]), expr))  # noqa: S307
    return c


K = constants()
CORNER = K["RAIL_SIZE"] * math.sqrt(0.5)  # the tube's corners are at 45 degrees to up and lateral
RAIL_ACROSS, RAIL_UP = K["RAIL_HALF"] + CORNER, K["RAIL_RISE"] + CORNER
RAIL_REACH = math.hypot(RAIL_ACROSS, RAIL_UP)  # centreline to a rail's farthest edge
TIE_REACH = math.sqrt(K["TIE_HALF_LONG"] ** 2 + (K["TIE_RISE"] + K["TIE_HALF_THICK"]) ** 2 + K["TIE_HALF_WIDE"] ** 2)


def export(args, out):
    r = run([TRACK, "export", "--obj", *args, "-o", out])
    assert r.returncode == 0, f"{args}: exit {r.returncode}: {r.stderr}"
    m = re.search(r"wrote .*: (\d+) vertices, (\d+) normals, (\d+) faces", r.stderr)
    assert m, f"{args}: no counts in {r.stderr!r}"
    return tuple(int(v) for v in m.groups())


def read_obj(path):
    """Vertices, normals, faces ([(v, vn)...], 1-based) and each group's vertices and faces."""
    v, vn, faces, groups, order, group = [], [], [], {}, [], None
    with open(path) as f:
        first = f.readline()
        for line in f:
            t = line.split()
            if t[0] == "o":
                group = t[1]
                assert group not in groups, f"group {group} twice"
                groups[group] = {"v": [], "f": []}
                order.append(group)
            elif t[0] == "v":
                v.append(tuple(float(x) for x in t[1:]))
                groups[group]["v"].append(v[-1])
            elif t[0] == "vn":
                vn.append(tuple(float(x) for x in t[1:]))
            elif t[0] == "f":
                faces.append([tuple(int(x) for x in c.split("//")) for c in t[1:]])
                groups[group]["f"].append(faces[-1])
            else:
                raise AssertionError(f"unexpected line {line!r}")
    return first, v, vn, faces, groups, order


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def bounds(points):
    return [min(p[i] for p in points) for i in range(3)], [max(p[i] for p in points) for i in range(3)]


def check_mesh(args, path):
    counts = export(args, path)
    first, v, vn, faces, groups, order = read_obj(path)
    assert first.startswith("# coaster-track") and "y up, metres" in first, first
    assert order == ["rails", "ties", "supports"], order
    assert (len(v), len(vn), len(faces)) == counts, f"{args}: file {len(v), len(vn), len(faces)}, said {counts}"
    for n in vn:
        assert abs(math.sqrt(sum(x * x for x in n)) - 1) < 1e-5, f"{args}: normal {n} not unit"
    for face in faces:
        assert len(face) in (3, 4), face
        assert all(1 <= a <= len(v) and 1 <= b <= len(vn) for a, b in face), f"{args}: face {face} out of range"
        p = [v[a - 1] for a, _ in face]
        turn = cross(sub(p[2], p[0]), sub(p[-1], p[1]))  # a quad's diagonals (a triangle's edges)
        n = [sum(vn[b - 1][i] for _, b in face) for i in range(3)]
        area = math.sqrt(sum(x * x for x in turn))
        assert area < 1e-9 or sum(turn[i] * n[i] for i in range(3)) > 0.5 * area * len(face), \
            f"{args}: face {face} is wound against its normal"
    rails = groups["rails"]
    # the strips share their vertices: a pair per quad, the closing pair the first one
    assert len(rails["v"]) == 2 * len(rails["f"]), f"{args}: rails {len(rails['v'])} vertices, {len(rails['f'])} quads"
    return v, groups


def support_corners(post):
    """The corners of a post's boxes as trackmesh.c builds them from --print-supports' line."""
    x, z, top, ground, _, ax, az = post[:7]
    fh, fy, ch = K["FOOTING_HALF"], 2 * K["FOOTING_HALF_HIGH"], K["COLUMN_HALF"]
    pts = [(x + sx * fh, ground + sy * fy, z + sz * fh) for sx in (-1, 1) for sy in (0, 1) for sz in (-1, 1)]
    pts += [(x + sx * ch, y, z + sz * ch) for sx in (-1, 1) for y in (ground, top) for sz in (-1, 1)]
    run_ = math.hypot(ax - x, az - z)
    if run_ > 0:  # an arm, from the column's top to the carried point, into the column and past the centre
        dx, dz = (ax - x) / run_, (az - z) / run_
        half, w = 0.5 * run_ + ch, K["ARM_HALF_WIDE"]
        cx, cz = 0.5 * (x + ax), 0.5 * (z + az)
        pts += [(cx + s * half * dx - t * w * dz, y, cz + s * half * dz + t * w * dx)
                for s in (-1, 1) for t in (-1, 1) for y in (top - 2 * K["ARM_HALF_HIGH"], top)]
    return pts


def supports(args):
    r = run([RENDER, *args, "--print-supports"])
    assert r.returncode == 0, r.stderr
    return [tuple(float(x) for x in line.split()) for line in r.stdout.splitlines()]


def centreline(args, speed=5.0, seconds=200.0):
    """One lap of the centreline, a sample every 2 ticks (8 cm at 5 m/s)."""
    while True:
        r = run([RIDE, *args, "--mode", "constant", "--speed", str(speed), "--seconds", str(seconds),
                 "--log", "-", "--log-every", "2", "--quiet"])
        assert r.returncode == 0, r.stderr
        rows = [line.split(",") for line in r.stdout.splitlines()[1:]]
        if any(row[1] != "0" for row in rows):
            return [tuple(float(x) for x in row[5:8]) for row in rows if row[1] == "0"]
        seconds *= 4


def assert_near(got, want, what):
    assert all(abs(got[i] - want[i]) < EPS for i in range(3)), f"{what}: {got}, want {want}"


def test_default_and_random_tracks():
    d = tmpdir()
    for args in TRACKS:
        v, groups = check_mesh(args, os.path.join(d, "x.obj"))
        posts = supports(args)
        assert posts, f"{args}: no supports"
        assert_near(bounds(groups["supports"]["v"])[0], bounds([p for s in posts for p in support_corners(s)])[0],
                    f"{args}: supports' min")
        assert_near(bounds(groups["supports"]["v"])[1], bounds([p for s in posts for p in support_corners(s)])[1],
                    f"{args}: supports' max")
        lo, hi = bounds(v)
        assert lo[1] == 0.0, f"{args}: the mesh's bottom {lo[1]}, want the ground (0)"
        clo, chi = bounds(centreline(args))
        for part, reach in (("rails", RAIL_REACH), ("ties", TIE_REACH)):
            plo, phi = bounds(groups[part]["v"])
            for i in range(3):
                assert abs(plo[i] - clo[i]) <= reach + EPS and abs(phi[i] - chi[i]) <= reach + EPS, \
                    f"{args}: {part} {plo}..{phi} beyond {reach:.4f} m of the centreline's {clo}..{chi}"


def rectangle(d, a=20.0, b=10.0, r=30.0, y=5.0):
    """A flat rounded rectangle at roll 0: straights of 2a (along x) and 2b (along z), quarter
    circles of radius r (cubic arcs: their handles stay inside the circle's box). A tie just
    into a curve turns its corner outwards, by up to TIE_HALF_WIDE^2 / 2(r + TIE_HALF_LONG):
    0.2 mm at r = 30 m."""
    k = 4 / 3 * (math.sqrt(2) - 1) * r
    segs, corners = [], [((a, -b), (0, -1), (1, 0)), ((a, b), (1, 0), (0, 1)),
                         ((-a, b), (0, 1), (-1, 0)), ((-a, -b), (-1, 0), (0, -1))]
    for i, ((cx, cz), (ux, uz), (wx, wz)) in enumerate(corners):
        p0, p3 = (cx + r * ux, cz + r * uz), (cx + r * wx, cz + r * wz)  # from the side u to the side w
        segs.append([p0, (p0[0] + k * wx, p0[1] + k * wz), (p3[0] + k * ux, p3[1] + k * uz), p3])  # along w, then -u
        nxt = corners[(i + 1) % 4]
        q3 = (nxt[0][0] + r * nxt[1][0], nxt[0][1] + r * nxt[1][1])
        segs.append([p3, tuple(p3[j] + (q3[j] - p3[j]) / 3 for j in range(2)),
                     tuple(p3[j] + 2 * (q3[j] - p3[j]) / 3 for j in range(2)), q3])
    text = "".join("bank 0\n" + "".join(f"{p[0]:.6f} {y:.6f} {p[1]:.6f}\n" for p in s) for s in segs)
    return write(os.path.join(d, "rectangle.txt"), text)


def test_bounds_are_the_tracks_plus_the_rails():
    d = tmpdir()
    path = rectangle(d)
    r = run([TRACK, "info", "--json", os.path.join(d, "info.json"), path])
    assert r.returncode == 0, r.stderr
    with open(os.path.join(d, "info.json")) as f:
        track = json.load(f)["track"]
    tlo, thi = track["bounds_min"], track["bounds_max"]
    v, groups = check_mesh([path], os.path.join(d, "x.obj"))
    across, top = K["TIE_HALF_LONG"], thi[1] + RAIL_UP  # the ties reach farthest across, a rail's top highest
    assert_near(bounds(v)[0], [tlo[0] - across, 0.0, tlo[2] - across], "the mesh's min")
    assert_near(bounds(v)[1], [thi[0] + across, top, thi[2] + across], "the mesh's max")
    rlo, rhi = bounds(groups["rails"]["v"])
    assert_near(rlo, [tlo[0] - RAIL_ACROSS, tlo[1] + K["RAIL_RISE"] - CORNER, tlo[2] - RAIL_ACROSS], "the rails' min")
    assert_near(rhi, [thi[0] + RAIL_ACROSS, top, thi[2] + RAIL_ACROSS], "the rails' max")


def test_same_track_same_bytes():
    d = tmpdir()
    a, b = os.path.join(d, "a.obj"), os.path.join(d, "b.obj")
    export(["--random", "7"], a)
    export(["--random", "7"], b)
    with open(a, "rb") as fa, open(b, "rb") as fb:
        assert fa.read() == fb.read()


def test_a_failed_write_is_an_error():
    one_line_error(run([TRACK, "export", "--obj", "-o", "/dev/full"]), 1, "/dev/full")


if __name__ == "__main__":
    main(globals())
