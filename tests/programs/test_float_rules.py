"""The float rules the same bits depend on, checked where they are made (make portable-check runs
the builds they produce): tools/float-flags names the flag a compiler needs, coaster.h refuses a
wider float evaluation and tcc 0.9.27 with the documented messages and lets the COASTER_ALLOW_*
macros through, internal.h's pragma keeps gcc and clang from fusing a * b + c whatever the flags,
and coaster.pc carries the flag. Each needs a cross compiler (tools/deps check installs them)."""
import os
import re
import shutil

from harness import ROOT, main, run, tmpdir

LIB = os.path.join(ROOT, "lib")
FLOAT_MSG = "coaster: FLT_EVAL_METHOD is not 0 (float evaluated in a wider type)"
TCC_MSG = "coaster: tcc 0.9.27 miscompiles functions returning coaster_vec3"


def need(*tools):
    missing = [t for t in tools if not shutil.which(t)]
    assert not missing, f"{missing} not installed (tools/deps check installs them)"


def float_flags(cc, *flags):
    r = run([os.path.join(ROOT, "tools", "float-flags"), *flags], env=dict(os.environ, CC=cc))
    assert r.returncode == 0, r.stderr
    return r.stdout.strip()


def compile_lib(cc, *flags, src="bezier.c", out="-fsyntax-only"):
    args = cc.split() + [*flags, "-I" + LIB, "-c", os.path.join(LIB, src)]
    args += ["-fsyntax-only"] if out == "-fsyntax-only" else ["-S", "-o", out]
    return run(args)


def test_float_flags_per_compiler():
    need("s390x-linux-gnu-gcc", "i686-linux-gnu-gcc", "aarch64-linux-gnu-gcc", "clang")
    assert float_flags("gcc", "-std=c99") == ""
    assert float_flags("aarch64-linux-gnu-gcc", "-std=c99") == ""
    assert float_flags("s390x-linux-gnu-gcc", "-std=c99") == "-fexcess-precision=fast"
    assert float_flags("s390x-linux-gnu-gcc") == ""  # GNU mode evaluates float in float already
    assert float_flags("i686-linux-gnu-gcc", "-std=c99") == "-msse2 -mfpmath=sse"
    assert float_flags("clang --target=i686-linux-gnu", "-std=c99") == "-msse2 -mfpmath=sse"


def test_wider_evaluation_is_refused_with_the_message():
    need("s390x-linux-gnu-gcc", "i686-linux-gnu-gcc")
    for cc, fix in [("s390x-linux-gnu-gcc", "-fexcess-precision=fast"), ("i686-linux-gnu-gcc", "-msse2 -mfpmath=sse")]:
        r = compile_lib(cc, "-std=c99")
        assert r.returncode != 0 and FLOAT_MSG in r.stderr, (cc, r.stderr[-500:])
        assert "#error" in r.stderr and r.stderr.count("error:") == 1, "one error, not a cascade: " + r.stderr[-500:]
        r = compile_lib(cc, "-std=c99", *fix.split())
        assert r.returncode == 0, r.stderr
        r = compile_lib(cc, "-std=c99", "-DCOASTER_ALLOW_EXCESS_PRECISION")
        assert r.returncode == 0, r.stderr


def test_fast_math_is_refused_unless_allowed():
    need("clang")
    for cc in ["gcc", "clang"]:
        r = compile_lib(cc, "-O2", "-ffast-math")
        assert r.returncode != 0 and "coaster: -ffast-math changes float results" in r.stderr, (cc, r.stderr[-300:])
        assert compile_lib(cc, "-O2", "-ffast-math", "-DCOASTER_ALLOW_FAST_MATH").returncode == 0


def test_tcc_is_refused_unless_allowed():
    need("tcc")
    r = run(["tcc", "-I" + LIB, "-c", os.path.join(LIB, "physics.c"), "-o", os.path.join(tmpdir(), "p.o")])
    assert r.returncode != 0 and TCC_MSG in r.stderr, r.stderr
    r = run(["tcc", "-DCOASTER_ALLOW_TCC", "-I" + LIB, "-c", os.path.join(LIB, "classic.c"), "-o", os.path.join(tmpdir(), "c.o")])
    assert r.returncode == 0, r.stderr  # the library compiles (FLT_MAX, not HUGE_VALF, in static tables)


def fused(cc, *flags):
    """Fused multiply-adds in lib/bezier.c's code (the cascade's lerps are a*b+c shaped)."""
    out = os.path.join(tmpdir(), "b.s")
    r = compile_lib(cc, "-O2", *flags, out=out)
    assert r.returncode == 0, r.stderr
    return len(re.findall(r"\bfn?m(add|sub)|\bfml[as]\b", open(out).read()))


def test_the_pragma_holds_contraction_off():
    need("aarch64-linux-gnu-gcc", "clang")
    gcc, clang = "aarch64-linux-gnu-gcc", "clang --target=aarch64-linux-gnu"
    # asked for: gcc in GNU mode with contraction fast, clang under -std=c99 (its default contracts)
    assert fused(gcc, "-std=gnu99", "-ffp-contract=fast") == 0
    assert fused(clang, "-std=c99") == 0
    # the pragma let go: the same flags fuse, so the counts above are not zero by accident
    assert fused(gcc, "-std=gnu99", "-ffp-contract=fast", "-DCOASTER_ALLOW_CONTRACTION") > 0
    assert fused(clang, "-std=c99", "-DCOASTER_ALLOW_CONTRACTION") > 0


def test_coaster_pc_carries_the_flag():
    need("s390x-linux-gnu-gcc")
    build = tmpdir()
    pc = os.path.join(build, "coaster.pc")
    r = run(["make", "--no-print-directory", "-s", "-C", ROOT, "NO_DEPS=1", "BUILD=" + build, "CC=s390x-linux-gnu-gcc", pc])
    assert r.returncode == 0, r.stderr
    cflags = [l for l in open(pc) if l.startswith("Cflags:")][0]
    # the float flag, and since 0.4 no capacity (the sizes are chosen at run time)
    assert cflags.rstrip().endswith("-ffp-contract=off -fexcess-precision=fast"), cflags
    assert "-DCOASTER" not in cflags, cflags
    r = run(["make", "--no-print-directory", "-s", "-C", ROOT, "NO_DEPS=1", "BUILD=" + build, "CC=gcc", pc])
    cflags = [l for l in open(pc) if l.startswith("Cflags:")][0]
    assert "excess" not in cflags and "  " not in cflags, cflags


if __name__ == "__main__":
    main(globals())
