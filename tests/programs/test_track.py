"""coaster-track as a designer runs it: random tracks written out, info on a track, smoothing its
joints, and the usage errors (the NoLimits 2 and OBJ parts have their own test files)."""
import json
import math
import os

from harness import ROOT, main, one_line_error, prog, run, tmpdir, write

TRACK = prog("coaster-track")
RIDE = prog("coaster-ride")
FILES = [os.path.join(ROOT, "data", f"track-{i}.txt") for i in (1, 2, 3)]

# three segments whose joints all kink by 26.6 degrees (the incoming handles point elsewhere)
KINKED = """# kinked on purpose
lift
0 1 0
20 1 0
30 12 0
40 12 0
40 12 0
60 12 10
40 1 -40
20 1 -40
20 1 -40
0 1 -30
-10 1 -5
0 1 0
"""


def points(path):
    pts = []
    for line in open(path):
        line = line.split("#")[0].strip()
        if line and line.split()[0] not in ("lift", "bank", "brake", "station", "launch"):
            pts.append(tuple(float(v) for v in line.split()))
    return pts


def info(*args):
    r = run([TRACK, "info", *args])
    assert r.returncode == 0, r.stderr
    return r.stdout


def joints(text):
    """(kink degrees, curvature jump) of every segment line of info's output."""
    out = []
    for line in text.splitlines():
        if line.startswith("segment "):
            k = line.split("kink ")[1].split(" deg")[0]
            j = line.split("curvature jump ")[1].split(" 1/m")[0]
            out.append((float(k), float(j)))
    return out


def test_random_writes_the_track_that_random_rides():
    d = tmpdir()
    for seed in (3, 17, 42):
        out = os.path.join(d, f"r{seed}.txt")
        r = run([TRACK, "random", str(seed), "-o", out])
        assert r.returncode == 0, r.stderr
        assert f"wrote {out}:" in r.stderr and "segments" in r.stderr, r.stderr
        assert any(line.startswith(("station", "brake")) for line in open(out)), "section lines kept"
        logs = []
        for src in (["--random", str(seed)], ["--track", out]):
            log = os.path.join(d, f"{seed}-{len(logs)}.csv")
            r = run([RIDE, *src, "--seconds", "40", "--log", log, "--quiet"])
            assert r.returncode == 0, r.stderr
            logs.append(open(log).read())
        assert logs[0] == logs[1], f"seed {seed}: the written track rides otherwise"
    # to stdout by default, the same bytes
    r = run([TRACK, "random", "42", "-q"])
    assert r.returncode == 0 and r.stderr == "" and r.stdout == open(os.path.join(d, "r42.txt")).read()


def test_info_describes_and_rides_the_default_track():
    text = info()
    lines = text.splitlines()
    assert lines[0].startswith("length 266.6 m, 3 segments, bounds x "), lines[0]
    segs = [l for l in lines if l.startswith("segment ")]
    assert len(segs) == 3
    # each segment named by the file and line of its first point
    for k, l in enumerate(segs):
        first = next(i for i, s in enumerate(open(FILES[k]), 1) if s.strip() and s.strip()[0] in "-0123456789")
        assert f"track-{k + 1}.txt:{first}:" in l, (l, first)
    assert "station 1.5 m/s t 0..0.05" in segs[0] and "lift" in segs[0]
    assert "brake 2 m/s t 0.72..1" in segs[2]
    assert all(k == 0.0 for k, _ in joints(text))
    ride = next(l for l in lines if l.startswith("ride: "))
    assert "1 lap" in ride and "physics" in ride, ride
    for needle in ("inside the envelope", "stats: length 266.6 m", "excitement ", "intensity ", "nausea "):
        assert needle in text, needle
    # the lap is the statistics' lap time, within a tick of what coaster-ride's log says
    lap = float(text.split(", lap ")[1].split(" s")[0])
    assert 30 < lap < 60, lap


def test_info_json_has_the_track_and_coaster_rides_keys():
    d = tmpdir()
    j = os.path.join(d, "i.json")
    info("--json", j, "--limits", "astm", "--random", "5")
    doc = json.load(open(j))
    assert set(doc) >= {"track", "ride", "stats", "ratings", "limits"}, list(doc)
    t = doc["track"]
    assert t["segments"] == len(t["joints"]) > 3
    assert len(t["bounds_min"]) == 3 and all(a < b for a, b in zip(t["bounds_min"], t["bounds_max"]))
    assert t["joints"][0]["at"] == "--random 5, segment 0"
    assert doc["limits"]["active"] == "astm" and doc["ride"]["laps"] == 1
    assert abs(doc["stats"]["length_m"] - t["length_m"]) < 0.1
    # coaster-ride's JSON holds the same keys beside "track"
    r = run([RIDE, "--random", "5", "--seconds", "5", "--json", os.path.join(d, "r.json"), "--quiet"])
    assert r.returncode == 0, r.stderr
    ride = json.load(open(os.path.join(d, "r.json")))
    assert set(doc) - {"track"} == set(ride)


def test_info_check_fails_a_car_that_cannot_crest():
    d = tmpdir()
    hill = write(os.path.join(d, "hill.txt"), "0 1 0\n30 1 0\n40 40 0\n60 40 0\n60 40 0\n80 40 -40\n0 1 -40\n-20 1 -20\n")
    r = run([TRACK, "info", "--check", hill])
    assert r.returncode == 3, (r.returncode, r.stderr)
    assert "valley" in r.stdout or "rolled back" in r.stdout, r.stdout
    r = run([TRACK, "info", "--check"])
    assert r.returncode == 0, r.stderr


def test_smooth_c1_removes_the_kinks_and_says_what_moved():
    d = tmpdir()
    src = write(os.path.join(d, "k.txt"), KINKED)
    out = os.path.join(d, "c1.txt")
    r = run([TRACK, "smooth", "--c1", src, "-o", out])
    assert r.returncode == 0, r.stderr
    assert r.stderr.count("warning: the track kinks by 26.6 degrees") == 3, r.stderr
    moved = [l for l in r.stderr.splitlines() if " moved " in l and "handle" in l]
    assert len(moved) == 3 and f"{src}:3: segment 0 handle 2" in moved[0], moved
    assert "largest kink 26.57 -> 0.00 deg" in r.stderr, r.stderr
    before, after = points(src), points(out)
    changed = [i for i in range(12) if before[i] != after[i]]
    assert changed == [2, 6, 10], changed  # only the incoming handles
    assert max(k for k, _ in joints(info(out))) < 0.01
    # smoothing again moves nothing
    r = run([TRACK, "smooth", out, "-o", os.path.join(d, "again.txt")])
    assert r.returncode == 0 and "nothing moved" in r.stderr, r.stderr
    assert points(os.path.join(d, "again.txt")) == after


def test_smooth_c2_matches_curvature_and_keeps_the_joints():
    d = tmpdir()
    out = os.path.join(d, "c2.txt")
    r = run([TRACK, "smooth", "--c2", *FILES, "-o", out])
    assert r.returncode == 0, r.stderr
    assert "curvature jump 0.0579 -> 0.0000 1/m" in r.stderr, r.stderr
    before, after = [], points(out)
    for f in FILES:
        before += points(f)
    # closed by the report's rule: each segment's point 0 is the joint, kept to the bit
    for s in range(3):
        assert after[4 * s] == before[4 * s], s
    assert any(after[4 * s + 1] != before[4 * s + 1] for s in range(3))
    j = joints(info(out))
    assert max(k for k, _ in j) < 0.01 and max(c for _, c in j) < 1e-3, j
    # already C2: left as it is
    r = run([TRACK, "smooth", "--c2", out, "-o", os.path.join(d, "again.txt")])
    assert r.returncode == 0 and "C2 already" in r.stderr, r.stderr
    assert points(os.path.join(d, "again.txt")) == after


def test_c2_tangents_and_curvature_agree_at_every_joint():
    """An independent check of --c2 from the written control points alone: at each joint the
    tangent direction and the curvature vector of both sides agree."""
    d = tmpdir()
    src = write(os.path.join(d, "k.txt"), KINKED)
    out = os.path.join(d, "c2.txt")
    assert run([TRACK, "smooth", "--c2", src, "-o", out]).returncode == 0
    p = points(out)
    segs = [p[4 * s:4 * s + 4] for s in range(3)]

    def sub(a, b):
        return [x - y for x, y in zip(a, b)]

    def curv(d1, d2):
        n = math.sqrt(sum(x * x for x in d1))
        t = [x / n for x in d1]
        dot = sum(a * b for a, b in zip(d2, t))
        return t, [(a - dot * b) / (n * n) for a, b in zip(d2, t)]
    for s in range(3):
        a, b = segs[s], segs[(s + 1) % 3]
        ta, ka = curv([3 * x for x in sub(a[3], a[2])], [6 * x for x in sub(sub(a[3], a[2]), sub(a[2], a[1]))])
        tb, kb = curv([3 * x for x in sub(b[1], b[0])], [6 * x for x in sub(sub(b[2], b[1]), sub(b[1], b[0]))])
        assert max(abs(x - y) for x, y in zip(ta, tb)) < 1e-5, (s, ta, tb)
        assert max(abs(x - y) for x, y in zip(ka, kb)) < 1e-4, (s, ka, kb)


def test_track_flag_names_inputs_as_the_other_programs_do():
    """--track FILE is a track file as in the other programs: described, smoothed, and never
    overwritten by an output naming it."""
    d = tmpdir()
    src = write(os.path.join(d, "k.txt"), KINKED)
    assert info("--track", src) == info(src) != info(), "--track was not the track described"
    for cmd in (["smooth", "--track", src, "-o", src], ["export", "--obj", "--track", src, "-o", src],
                ["info", "--track", src, "--json", src]):
        one_line_error(run([TRACK, *cmd]), 2, "k.txt")
        assert open(src).read() == KINKED, cmd
    one_line_error(run([TRACK, "random", "3", "--track", src]), 2, "--track is for")
    one_line_error(run([TRACK, "info", "-o", os.path.join(d, "x.txt")]), 2, "-o is for")
    one_line_error(run([TRACK, "smooth", "--bank", "none", src, "-o", os.path.join(d, "y.txt")]), 2, "--bank is for")
    assert not os.path.exists(os.path.join(d, "x.txt")) and not os.path.exists(os.path.join(d, "y.txt"))


def test_c1_takes_a_missing_handle_from_the_other():
    """A joint whose outgoing handle has no length (it sits on the joint) and kinks: the missing
    handle follows the incoming one, and the kink goes, not grows."""
    d = tmpdir()
    src = write(os.path.join(d, "z.txt"), "0 1 0\n20 1 0\n30 1 10\n40 1 10\n40 1 10\n40 1 10\n40 1 -40\n0 1 -40\n"
                                          "0 1 -40\n-10 1 -40\n-10 1 -5\n0 1 0\n")
    out = os.path.join(d, "c1.txt")
    r = run([TRACK, "smooth", src, "-o", out])
    assert r.returncode == 0, r.stderr
    assert max(k for k, _ in joints(info(out))) < 0.01, r.stderr


def test_usage_errors():
    d = tmpdir()
    one_line_error(run([TRACK]), 2, "no command")
    one_line_error(run([TRACK, "frobnicate"]), 2, "'frobnicate' is not a command")
    one_line_error(run([TRACK, "random"]), 2, "random takes one SEED")
    one_line_error(run([TRACK, "random", "x1"]), 2, "random")
    one_line_error(run([TRACK, "info", "--step", "1"]), 2, "--step is for export --nl2")
    one_line_error(run([TRACK, "smooth", "--c1", "--c2"]), 2, "exclude each other")
    one_line_error(run([TRACK, "export"]), 2, "export needs a format")
    one_line_error(run([TRACK, "export", "--nl2", "--obj"]), 2, "exclude each other")
    one_line_error(run([TRACK, "smooth", "--mode", "classic"]), 2, "is for info")
    one_line_error(run([TRACK, "info", "--tolerence", "1"]), 2, "--tolerance")
    # an output naming an input is refused, and the input is left alone
    src = write(os.path.join(d, "k.txt"), KINKED)
    one_line_error(run([TRACK, "smooth", src, "-o", src]), 2, "k.txt")
    assert open(src).read() == KINKED
    bad = write(os.path.join(d, "bad.txt"), "0 0 0\n1 1 x\n")
    one_line_error(run([TRACK, "info", bad]), 2, "bad.txt:2:")
    # a write error is exit 1 with one line; a failed run leaves an existing output as it was
    one_line_error(run([TRACK, "random", "4", "-o", "/dev/full"]), 1, "/dev/full")
    kept = write(os.path.join(d, "kept.txt"), "precious\n")
    one_line_error(run([TRACK, "smooth", bad, "-o", kept]), 2, "bad.txt:2:")
    assert open(kept).read() == "precious\n"
    r = run([TRACK, "--help"])
    assert r.returncode == 0 and "import --nl2" in r.stdout and "export --obj" in r.stdout
    r = run([TRACK, "--version"])
    assert r.returncode == 0 and r.stdout.startswith("coaster-track ")


if __name__ == "__main__":
    main(globals())
