"""The bad-input matrix: every rejection class of the track format, through each of the
three programs: exit 2, one line naming the file (and line), the existing output untouched."""
import os

from harness import main, one_line_error, prog, run, tmpdir

PROGRAMS = {
    "coaster-ride": lambda out: ["--log", out],
    "coaster-render": lambda out: ["--out", out, "--size", "64x36"],
    "coaster-view": lambda out: ["--frames", "1", "--screenshot", out],
}

CASES = [  # name, contents, the "file:line" the message must name (None: the file only), a word
    ("not-a-number", "0 0 0\n1 x 1\n", 2, "not a number"),
    ("nan", "0 0 nan\n", 1, "not a number"),
    ("infinity", "inf 0 0\n", 1, "not a number"),
    ("out-of-range", "0 0 2e6\n", 1, "beyond 1e6"),
    ("two-numbers", "0 0\n", 1, "found 2"),
    ("four-numbers", "0 0 0 0\n", 1, "found 4"),
    ("five-points", "0 0 0\n1 1 1\n2 2 2\n3 3 3\n4 4 4\n", 5, "multiple of 4"),
    ("empty", "", 1, "no control points"),
    ("comments-only", "# nothing\n\n# here\n", 3, "no control points"),
    ("nul-byte", "0 0 0\n0 \0 0\n", 2, "NUL"),
    ("overlong-line", "0 0 0" + " " * 300 + "\n", 1, "longer than"),
    ("zero-length", "5 5 5\n5 5 5\n5 5 5\n5 5 5\n", 1, "zero length"),
    ("section-speed", "brake 101\n0 0 0\n1 0 0\n2 1 0\n3 1 0\n", 1, "(0, 100]"),
    ("section-range", "station from 0.5 to 0.5\n0 0 0\n1 0 0\n2 1 0\n3 1 0\n", 1, "before its 'to'"),
    ("section-overlap", "brake to 0.5\nlaunch 9 from 0.4\n0 0 0\n1 0 0\n2 1 0\n3 1 0\n", 2, "overlap"),
    ("section-last", "0 0 0\n1 0 0\n2 1 0\n3 1 0\nbrake\n", 5, "not followed by a segment"),
]


def check(name, args, out, needle):
    for p, outflag in PROGRAMS.items():
        r = run([prog(p)] + args + outflag(out), timeout=30)
        one_line_error(r, 2, *needle)
        with open(out) as f:
            assert f.read() == "precious", f"{p} {name}: the existing output changed"


def test_every_rejection_class_in_every_program():
    d = tmpdir()
    out = os.path.join(d, "out.existing")
    with open(out, "w") as f:
        f.write("precious")
    for name, text, line, word in CASES:
        path = os.path.join(d, name + ".txt")
        with open(path, "w", newline="") as f:
            f.write(text)
        check(name, ["--track", path], out, [f"{name}.txt:{line}:", word])
    check("directory", ["--track", d], out, [d, "directory"])
    check("missing", ["--track", os.path.join(d, "missing.txt")], out, ["missing.txt", "No such file"])
    # unreadable: as root every file opens, but /proc/self/mem refuses the read itself
    check("unreadable", ["--track", "/proc/self/mem"], out, ["/proc/self/mem"])
    # a bad file after a good one still names the bad one
    good = os.path.join(os.path.dirname(__file__), "..", "..", "data", "track-1.txt")
    check("second-file", ["--track", good, "--track", os.path.join(d, "nan.txt")], out, ["nan.txt:1:"])
    assert sorted(os.listdir(d)) == sorted([c[0] + ".txt" for c in CASES] + ["out.existing"]), os.listdir(d)


def test_more_segments_than_0_3_took_are_not_refused():
    """0.3 refused a 33rd segment (its compiled capacity of 32); since 0.4 a track holds what it loads."""
    import math
    d = tmpdir()
    path = os.path.join(d, "forty.txt")
    n, r = 40, 60.0
    k = 4.0 / 3.0 * math.tan(math.pi / (2 * n)) * r
    with open(path, "w") as f:
        for s in range(n):
            a, b = 2 * math.pi * s / n, 2 * math.pi * (s + 1) / n
            p0, p3 = (r * math.cos(a), r * math.sin(a)), (r * math.cos(b), r * math.sin(b))
            t0, t3 = (-math.sin(a), math.cos(a)), (-math.sin(b), math.cos(b))
            pts = [p0, (p0[0] + k * t0[0], p0[1] + k * t0[1]), (p3[0] - k * t3[0], p3[1] - k * t3[1]), p3]
            f.write("".join(f"{x:.6f} 2 {z:.6f}\n" for x, z in pts))
    r1 = run([prog("coaster-track"), "info", "--track", path])
    assert r1.returncode == 0 and "40 segments" in r1.stdout, r1.stderr
    r2 = run([prog("coaster-ride"), "--track", path, "--mode", "constant", "--seconds", "5", "--quiet"])
    assert r2.returncode == 0, r2.stderr


def test_absurd_flags_exit_2_quickly():
    matrix = {
        "coaster-ride": [["--seconds", "-1"], ["--rate", "0"], ["--pwm-hz", "1e9"], ["--log-every", "-5"],
                         ["--max-speed", "0"], ["--random", "abc"], ["--seconds", "1e99"], ["--speed", "nan"],
                         ["--friction", "-0.1"], ["--gpio-lines", "99999"], ["--nope"], ["--log"],
                         ["--min-speed", "1e9"], ["--save-track"]],
        "coaster-render": [["--size", "1x999999"], ["--size", "0x0"], ["--time", "-1"], ["--fps", "0"],
                           ["--frames", "0"], ["--rate", "0"], ["--size"], ["--camera", ""], ["-x"],
                           ["--min-speed", "-3"]],
        "coaster-view": [["--size", "1x999999"], ["--frames", "-1"], ["--frame-dt", "0"], ["--rate", "0"],
                         ["--script", "/nonexistent/script"], ["--frames"], ["--min-speed", "nan"]],
    }
    for p, cases in matrix.items():
        for args in cases:
            r = run([prog(p)] + args + (["--frames", "1"] if p == "coaster-view" and "--frames" not in args else []),
                    timeout=20)
            one_line_error(r, 2)


def test_unknown_flag_suggests_the_nearest_and_h_is_help():
    names = ["coaster-ride", "coaster-render", "coaster-view", "coaster-prebuild", "coaster-track"]
    typos = {"coaster-ride": ("--sconds", "--seconds"), "coaster-render": ("--camra", "--camera"),
             "coaster-view": ("--scrennshot", "--screenshot"), "coaster-prebuild": ("--bnak", "--bank"),
             "coaster-track": ("--tolerence", "--tolerance")}
    for p in names:
        typo, want = typos[p]
        cmd = ["import"] if p == "coaster-track" else []  # its options follow a command
        r = run([prog(p), *cmd, typo, "x"], timeout=20)
        one_line_error(r, 2, f"unknown option '{typo}'; did you mean '{want}'?")
        r = run([prog(p), *cmd, "--qqqqqqqq"], timeout=20)
        one_line_error(r, 2, "unknown option '--qqqqqqqq' (see --help)")
        assert "did you mean" not in r.stderr
        if p == "coaster-ride":  # an ambiguous abbreviation names its candidates; a run-on word, the option it begins
            one_line_error(run([prog(p), "--gpio", "x"], timeout=20), 2,
                           "unknown option '--gpio': it could be --gpio-chip, --gpio-lines, --gpio-trace")
            one_line_error(run([prog(p), "--limitsastm"], timeout=20), 2, "did you mean '--limits'?")
        h, long_help = run([prog(p), "-h"], timeout=20), run([prog(p), "--help"], timeout=20)
        assert h.returncode == 0 and h.stdout == long_help.stdout and "--" in h.stdout, (p, h.stderr)


if __name__ == "__main__":
    main(globals())
