"""coaster-prebuild as an integrator runs it: track files in, a C file out that compiles and
holds exactly the track the library builds from those files."""
import os
import subprocess

from harness import BUILD, ROOT, main, one_line_error, prog, run, tmpdir

PRE = prog("coaster-prebuild")
FILES = [os.path.join(ROOT, "data", f"track-{i}.txt") for i in (1, 2, 3)]

CHECK = r"""
#include <stdio.h>
#include <string.h>
#include "coaster.h"
extern const coaster_track coaster_prebuilt_track;
static coaster_track t;
static char buf[65536];
int main(int argc, char **argv)
{
    int i;
    coaster_ride r;
    coaster_track_init(&t);
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        if (coaster_track_parse(&t, argv[i], buf, n, 0) != COASTER_OK) return 3;
    }
    coaster_track_close(&t);
    if (coaster_track_build(&t, 0) != COASTER_OK) return 4;
    if (coaster_ride_init(&r, &coaster_prebuilt_track, 0) != COASTER_OK) return 5;
    return memcmp(&t, &coaster_prebuilt_track, sizeof t) != 0;
}
"""


def test_the_c_file_is_the_built_track():
    d = tmpdir()
    out, main_c, exe = os.path.join(d, "track.c"), os.path.join(d, "main.c"), os.path.join(d, "check")
    r = run([PRE, "-o", out] + FILES)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    with open(main_c, "w") as f:
        f.write(CHECK)
    cc = os.environ.get("CC", "cc")
    lib = os.path.join(BUILD, "libcoaster.a")
    syms = subprocess.run(["nm", lib], capture_output=True, text=True).stdout
    san = ["-fsanitize=address,undefined"] if "__asan_init" in syms else []  # make check-sanitize's build
    subprocess.run([cc, "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", *san, "-I" + os.path.join(ROOT, "lib"),
                    "-o", exe, main_c, out, lib, "-lm"], check=True)
    assert subprocess.run([exe] + FILES).returncode == 0
    # another capacity refuses to compile, naming the one it was built for
    r = subprocess.run([cc, "-std=c99", "-DCOASTER_STEPS=200", "-I" + os.path.join(ROOT, "lib"), "-c", out, "-o",
                        os.path.join(d, "x.o")], capture_output=True, text=True)
    assert r.returncode != 0 and "COASTER_STEPS=1000" in r.stderr, r.stderr


def test_bad_input_keeps_the_old_output():
    d = tmpdir()
    out, bad = os.path.join(d, "track.c"), os.path.join(d, "bad.txt")
    with open(out, "w") as f:
        f.write("keep me\n")
    with open(bad, "w") as f:
        f.write("0 0 0\n1 1 x\n")
    one_line_error(run([PRE, "-o", out, bad]), 2, "bad.txt:2:")
    one_line_error(run([PRE, "-n", "9lives", "-o", out] + FILES), 2, "C identifier")
    one_line_error(run([PRE, "-o", d + "/"] + FILES), 1, "coaster-prebuild:")
    one_line_error(run([PRE]), 2, "no track files")
    with open(out) as f:
        assert f.read() == "keep me\n"


if __name__ == "__main__":
    main(globals())
