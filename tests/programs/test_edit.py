"""coaster-view as an editor, driven by scripts in Xvfb: a handle's drag keeps its joint C1 (J breaks
it, on the HUD), drags stay on the ground plane or (Shift) go up and down, segments are inserted and
deleted, every edit undoes and redoes (127 steps, a fixed ring), and Ctrl+S keeps the files' text."""
import math
import os
import shutil

import test_view as tv
from harness import main, one_line_error, prog, run, slow, tmpdir, write
from pngread import diff_count
from test_view import controls, flat, opposite, pick_handle, read_points, script, view
from xvfb import Xvfb

DT = ("--frame-dt", "0.0166667")
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

# A flat circle of four segments, with comments, a lift, a station, a brake and a bank line.
MINE = """# my coaster: a test of the editor
# the station and the lift
lift 3
station 1.5 to 0.2
bank 0
20 2 0
20 2 11.05   # a handle
11.05 2 20
0 2 20

# the far side
0 2 20
-11.05 2 20
-20 2 11.05
-20 2 0
# the brake into the station
brake 2 from 0.5
-20 2 0
-20 2 -11.05
-11.05 2 -20
0 2 -20
0 2 -20
11.05 2 -20
20 2 -11.05
20 2 0
# the end
"""


def edit_run(d, events, *args, frames=None, save=None):
    """Run the viewer on the events (a list of "FRAME VERB ..." lines), saving to `save`."""
    last = max(int(e.split()[0]) for e in events)
    s = script(d, "events.txt", "\n".join(events) + "\n")
    extra = ("--save", save) if save else ()
    r = view("--size", "640x360", "--camera", "free", "--frames", str(frames or last + 2), "--script", s, *DT, *extra, *args)
    assert r.returncode == 0, r.stderr
    return r


def segments(pts):
    return [pts[i:i + 4] for i in range(0, len(pts), 4)]


def kinks(pts):
    """Each joint's kink, degrees: the angle between the incoming and outgoing handles."""
    seg = segments(pts)
    out = []
    for j in range(len(seg)):
        a, b = seg[j - 1], seg[j]
        ti = [x - y for x, y in zip(a[3], a[2])]
        to = [x - y for x, y in zip(b[1], b[0])]
        c = sum(x * y for x, y in zip(ti, to)) / math.sqrt(sum(x * x for x in ti) * sum(x * x for x in to))
        out.append(math.degrees(math.acos(max(-1.0, min(1.0, c)))))
    return out


def bezier(p, t):
    s = 1 - t
    return tuple(s ** 3 * a + 3 * s * s * t * b + 3 * s * t * t * c + t ** 3 * e for a, b, c, e in zip(*p))


def drag_events(x, y, start=3, shift=False):
    ev = [f"{start - 1} keydown shift"] if shift else []
    ev += [f"{start} press {x:.0f} {y:.0f}", f"{start + 1} move {x + 20:.0f} {y:.0f}",
           f"{start + 2} move {x + 60:.0f} {y - 15:.0f}", f"{start + 3} release {x + 60:.0f} {y - 15:.0f}"]
    return ev + ([f"{start + 4} keyup shift"] if shift else [])


def test_a_handle_drag_keeps_the_joint_c1():
    """Dragged handles leave no kink over 1 degree in the saved file (coaster-ride agrees); with J
    the joints are broken, the same drag kinks, and the HUD says so."""
    d = tmpdir()
    pts = controls(d)
    base = tv.default_points()
    assert max(kinks(base)) < 1.0
    saved = os.path.join(d, "saved.txt")
    h = pick_handle(pts)
    h2 = pick_handle(pts, only=[k for k in pts if k not in (h, opposite(h, 3))])
    ev = ["1 key K"] + drag_events(*pts[h]) + drag_events(*pts[h2], start=9) + ["15 key ctrl+s"]
    edit_run(d, ev, save=saved)
    back = read_points(saved)
    moved = [i for i in range(12) if back[i] != base[i]]
    assert flat(h) in moved and flat(h2) in moved, (h, h2, moved)
    worst = max(kinks(back))
    assert worst < 1.0, kinks(back)
    print(f"      largest kink after two handle drags: {worst:.2e} degrees")
    r = run([prog("coaster-ride"), "--track", saved, "--seconds", "1"])
    assert r.returncode == 0 and "kinks by" not in r.stderr, r.stderr
    # J: the joints broken, the handle moves alone: a deliberate kink the ride warns of
    kinked = os.path.join(d, "kinked.txt")
    edit_run(d, ["1 key K", "2 key J"] + drag_events(*pts[h]) + ["8 key ctrl+s"], save=kinked)
    back = read_points(kinked)
    assert [i for i in range(12) if back[i] != base[i]] == [flat(h)]
    assert max(kinks(back)) > 1.0, kinks(back)
    r = run([prog("coaster-ride"), "--track", kinked, "--seconds", "1"])
    assert "kinks by" in r.stderr, r.stderr
    # the HUD's edit line says BROKEN (not C1) once J is pressed, and J again mends them
    a, _ = tv.shot(d, "c1.png", "--frames", "4", "--script", script(d, "k.txt", "1 key K\n"))
    b, _ = tv.shot(d, "broken.png", "--frames", "4", "--script", script(d, "kj.txt", "1 key K\n2 key J\n"))
    c, _ = tv.shot(d, "mended.png", "--frames", "4", "--script", script(d, "kjj.txt", "1 key K\n2 key J\n3 key J\n"))
    rows = (43, 54)  # the compact HUD's note, under its three lines (the message is at the bottom)
    assert diff_count(a, b, rows=rows) > 30 and diff_count(a, c, rows=rows) == 0


def test_drags_stay_on_the_ground_or_go_up_with_shift():
    """A drag keeps the point's height; with Shift held it moves the point up and down only."""
    d = tmpdir()
    pts = controls(d)
    base = tv.default_points()
    h = pick_handle(pts)
    ground, up = os.path.join(d, "ground.txt"), os.path.join(d, "up.txt")
    edit_run(d, ["1 key K"] + drag_events(*pts[h]) + ["8 key ctrl+s"], save=ground)
    p, q = read_points(ground)[flat(h)], base[flat(h)]
    assert p[1] == q[1] and math.hypot(p[0] - q[0], p[2] - q[2]) > 1.0, (p, q)
    edit_run(d, ["1 key K"] + drag_events(*pts[h], shift=True) + ["9 key ctrl+s"], save=up)
    p = read_points(up)[flat(h)]
    assert (p[0], p[2]) == (q[0], q[2]) and p[1] > q[1] + 1.0, (p, q)  # the cursor went up: so did it


def select(n):
    """Key events selecting point n (segment n // 3, point n % 3) from none."""
    return ["2 key ]"] * (n + 1)


def test_insert_and_delete_keep_the_file_and_undo_to_the_byte():
    d = tmpdir()
    track = write(os.path.join(d, "mine.txt"), MINE)
    out = os.path.join(d, "out.txt")
    orig = segments(read_points(track))
    # N: segment 1 split at its middle, the curve unchanged, every other line kept
    r = edit_run(d, ["1 key K"] + select(3) + ["3 key N", "4 key ctrl+s"], "--track", track, save=out)
    assert r.stdout == f"coaster-view: saved {out}\n", r.stdout
    seg = segments(read_points(out))
    assert len(seg) == 5 and seg[0] == orig[0] and seg[3:] == orig[2:]
    for k in range(11):
        t = k / 10
        a = bezier(orig[1], t)
        b = bezier(seg[1], 2 * t) if t < 0.5 else bezier(seg[2], 2 * t - 1)
        assert max(abs(x - y) for x, y in zip(a, b)) < 1e-4, (t, a, b)
    text = open(out).read()
    for line in MINE.splitlines():
        if line.startswith("#") or line.startswith(("lift", "station", "brake", "bank")) or line == "":
            assert line in text.splitlines(), line
    # Delete: segment 1 removed, segment 0 now runs to segment 2's start (its comment lines went with it)
    edit_run(d, ["1 key K"] + select(3) + ["3 key delete", "4 key ctrl+s"], "--track", track, save=out)
    seg = segments(read_points(out))
    assert len(seg) == 3 and seg[0][0] == orig[0][0] and seg[0][3] == orig[2][0] and seg[1:] == orig[2:]
    text = open(out).read()
    assert "# the far side" not in text and "# my coaster: a test of the editor" in text and "# the end" in text
    assert "station 1.5 to 0.1" in text  # the station's part of the joined segment
    assert max(kinks(read_points(out))) < 1.0
    # insert, delete (another segment), undo, undo: the file to the byte
    for ev in (["3 key N", "3 key ]", "3 key ]", "3 key ]", "3 key delete", "4 key ctrl+z", "4 key ctrl+z"],
               ["3 key N", "3 key delete", "4 key ctrl+z", "4 key ctrl+z"],  # the new segment itself
               ["3 key N", "3 key delete", "4 key ctrl+z", "4 key ctrl+z", "5 key ctrl+y", "5 key ctrl+shift+z",
                "6 key ctrl+z", "6 key ctrl+z"]):
        edit_run(d, ["1 key K"] + select(3) + ev + ["7 key ctrl+s"], "--track", track, save=out)
        assert open(out, "rb").read() == MINE.encode(), (ev, open(out).read())
    # insert then delete the new half: the segment is back (to float rounding), its comments kept
    edit_run(d, ["1 key K"] + select(3) + ["3 key N", "3 key delete", "4 key ctrl+s"], "--track", track, save=out)
    seg = segments(read_points(out))
    assert len(seg) == 4 and max(abs(a - b) for p, q in zip(seg[1], orig[1]) for a, b in zip(p, q)) < 1e-4
    assert "# the far side" in open(out).read()


def edits(n):
    """n edits, one undo step each: moves of the next point by the arrows and PageUp / PageDown,
    inserts and deletes."""
    keys = ["right", "up", "pageup", "left", "down", "pagedown"]
    ev = ["1 key K"]
    for i in range(n):
        f = 2 + i // 20
        if i % 10 == 3:
            ev.append(f"{f} key N")
        elif i % 10 == 7:
            ev.append(f"{f} key delete")
        else:
            ev += [f"{f} key ]", f"{f} key {keys[i % 6]}"]
    return ev


def test_100_edits_and_100_undos_give_the_original():
    d = tmpdir()
    track = write(os.path.join(d, "mine.txt"), MINE)
    out, after = os.path.join(d, "out.txt"), os.path.join(d, "after.txt")
    ev = edits(100)
    edit_run(d, ev + ["20 key ctrl+s"], "--track", track, save=after)
    assert open(after).read() != MINE
    edit_run(d, ev + ["20 key ctrl+z"] * 100 + ["21 key ctrl+s"], "--track", track, save=out)
    assert open(out, "rb").read() == MINE.encode()
    # each edit was one step: 99 undos do not reach the start
    edit_run(d, ev + ["20 key ctrl+z"] * 99 + ["21 key ctrl+s"], "--track", track, save=out)
    assert open(out).read() != MINE


@slow
def test_100_redos_and_the_ring_bound():
    """100 redos after 100 undos give the edits back; the ring keeps 127 steps, no more."""
    d = tmpdir()
    track = write(os.path.join(d, "mine.txt"), MINE)
    out, after = os.path.join(d, "out.txt"), os.path.join(d, "after.txt")
    ev = edits(100)
    edit_run(d, ev + ["20 key ctrl+s"], "--track", track, save=after)
    edit_run(d, ev + ["20 key ctrl+z"] * 100 + ["21 key ctrl+y"] * 50 + ["21 key ctrl+shift+z"] * 50 + ["22 key ctrl+s"],
             "--track", track, save=out)
    assert open(out).read() == open(after).read()
    # the ring is bounded: after 130 edits 127 undo, and the first 3 stay
    three = os.path.join(d, "three.txt")
    edit_run(d, edits(3) + ["20 key ctrl+s"], "--track", track, save=three)
    edit_run(d, edits(130) + ["20 key ctrl+z"] * 130 + ["21 key ctrl+s"], "--track", track, save=out)
    assert open(out).read() == open(three).read() != MINE


def test_a_drag_is_one_step():
    d = tmpdir()
    pts = controls(d)
    out = os.path.join(d, "out.txt")
    original = "".join(open(os.path.join(ROOT, "data", f"track-{k}.txt")).read() for k in (1, 2, 3))
    h = pick_handle(pts)
    edit_run(d, ["1 key K"] + drag_events(*pts[h]) + ["8 key ctrl+s"], save=out)
    assert open(out).read() != original
    edit_run(d, ["1 key K"] + drag_events(*pts[h]) + ["8 key ctrl+z", "9 key ctrl+s"], save=out)
    assert open(out).read() == original
    edit_run(d, ["1 key K"] + drag_events(*pts[h]) + ["8 key ctrl+z", "8 key ctrl+y", "9 key ctrl+s"],
             save=os.path.join(d, "again.txt"))
    edit_run(d, ["1 key K"] + drag_events(*pts[h]) + ["8 key ctrl+s"], save=out)
    assert open(os.path.join(d, "again.txt")).read() == open(out).read()


def test_several_files_one_save_or_each_in_place():
    """--save writes the files' texts one after another (kept to the byte where nothing changed); with
    --save-in-place Ctrl+S writes back each file whose text changes, and names them."""
    d = tmpdir()
    files = []
    for k in (1, 2, 3):
        text = open(os.path.join(ROOT, "data", f"track-{k}.txt")).read()
        if k == 3:
            text = text.replace("\n", "\r\n") + "# no line end at the end"  # CRLF, and no last newline
        files.append(write(os.path.join(d, f"t{k}.txt"), text))
    before = [open(f, "rb").read() for f in files]
    tracks = [a for f in files for a in ("--track", f)]
    out = os.path.join(d, "all.txt")
    edit_run(d, ["3 key ctrl+s"], *tracks, save=out)
    assert open(out, "rb").read() == before[0] + before[1] + before[2]
    r = run([prog("coaster-ride"), "--track", out, "--seconds", "1", "--quiet"])
    assert r.returncode == 0, r.stderr
    r = edit_run(d, ["3 key ctrl+s"], *tracks, "--save-in-place")
    assert r.stdout == "coaster-view: nothing to save: the track files hold the track\n", r.stdout
    assert [open(f, "rb").read() for f in files] == before
    # a handle at the joint of files 2 and 3: both are written back (the mirror is in the other), file 1 not
    pts = controls(d)
    h = pick_handle(pts, prefer=((1, 2), (2, 1)))
    r = edit_run(d, ["1 key K"] + drag_events(*pts[h]) + ["8 key ctrl+s"], *tracks, "--save-in-place")
    written = {h[0], opposite(h, 3)[0]}
    assert r.stdout == "coaster-view: saved %s (in place)\n" % ", ".join(files[k] for k in sorted(written)), r.stdout
    after = [open(f, "rb").read() for f in files]
    for k in range(3):
        assert (after[k] != before[k]) == (k in written), k
        changed = [a for a, b in zip(after[k].split(b"\n"), before[k].split(b"\n")) if a != b]
        assert len(changed) == (k in written), changed  # one line each: the handle, or its mirror
    assert after[2].endswith(b"-20 1 0\r\n# no line end at the end")  # its CRLF and its last line kept
    assert b"\n" not in after[2].replace(b"\r\n", b"")
    r = run([prog("coaster-ride"), *tracks, "--seconds", "1"])
    assert r.returncode == 0 and "kinks by" not in r.stderr, r.stderr
    # a file whose every segment is removed is not written back (nothing is), and the exit says so
    files2 = [os.path.join(d, f"u{k}.txt") for k in range(3)]
    for f, g in zip(files, files2):
        shutil.copy(f, g)
    before = [open(f, "rb").read() for f in files2]
    tracks2 = [a for f in files2 for a in ("--track", f)]
    s = script(d, "del.txt", "1 key K\n2 key ]\n2 key ]\n2 key ]\n2 key ]\n3 key delete\n4 key ctrl+s\n")
    r = view("--size", "640x360", "--frames", "6", "--script", s, *DT, *tracks2, "--save-in-place")
    assert r.returncode == 1 and "would hold no segment" in r.stderr, (r.returncode, r.stderr)
    assert [open(f, "rb").read() for f in files2] == before


def test_save_in_place_flags():
    d = tmpdir()
    t = write(os.path.join(d, "t.txt"), MINE)
    one_line_error(view("--track", t, "--save-in-place", "--save", os.path.join(d, "x.txt"), "--frames", "1"), 2,
                   "--save-in-place and --save")
    one_line_error(view("--save-in-place", "--frames", "1"), 2, "--save-in-place", "--track")
    one_line_error(view("--random", "3", "--save-in-place", "--frames", "1"), 2, "--save-in-place")
    one_line_error(view("--track", t, "--track", t, "--save-in-place", "--frames", "1"), 2, "--save-in-place", "same file")
    os.chmod(d, 0o555)  # the file's directory cannot take the new file
    try:
        if not os.access(d, os.W_OK):  # (root writes anyway)
            one_line_error(view("--track", t, "--save-in-place", "--frames", "1"), 1, "--save-in-place")
    finally:
        os.chmod(d, 0o755)
    r = view("--help")
    for k in ("--save-in-place", "Ctrl+Z", "Ctrl+Y", "Ctrl+Shift+Z", "Shift: up", "J breaks", "Insert", "Delete"):
        assert k in r.stdout, k


if __name__ == "__main__":
    with Xvfb() as x:
        tv.ENV["DISPLAY"] = x.display
        main(globals())
