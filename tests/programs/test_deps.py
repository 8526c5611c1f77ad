"""tools/deps installs per purpose: on a machine with nothing installed, `ride` asks for the four
packages coaster-ride needs, `run` for the programs' libraries but no test tool, emulator or peer,
`check` for everything."""
import os

from harness import ROOT, main, run, tmpdir

RIDE = ["pkg-config", "make", "gcc", "libgpiod-dev"]
RUN_ONLY = ["libpng-dev", "libglfw3-dev", "libgl-dev", "libosmesa6-dev", "libstb-dev"]
CHECK_ONLY = ["clang", "libcmocka-dev", "xvfb", "valgrind", "gcc-arm-none-eabi", "libsisl-dev", "qemu-system-arm",
              "qemu-system-x86", "libclang-rt-14-dev", "qemu-user", "tcc", "gcc-s390x-linux-gnu", "gcc-mips-linux-gnu",
              "gcc-powerpc-linux-gnu", "gcc-aarch64-linux-gnu", "gcc-i686-linux-gnu"]


def missing_on_empty_machine(purpose):
    """tools/deps --print with a PATH holding only a shell's basics, a cc and an ls that find
    nothing, and no pkg-config: every package is missing (those found by a file of this machine's,
    the GL driver and newlib's specs, aside)."""
    d = tmpdir()
    for tool in ["sh", "printf", "id", "cat", "test", "["]:
        real = "/usr/bin/" + tool if os.path.exists("/usr/bin/" + tool) else "/bin/" + tool
        if os.path.exists(real):
            os.symlink(real, os.path.join(d, tool))
    for fake in ["cc", "ls"]:
        with open(os.path.join(d, fake), "w") as f:
            f.write("#!/bin/sh\nexit 1\n")
        os.chmod(os.path.join(d, fake), 0o755)
    r = run(["/bin/sh", os.path.join(ROOT, "tools", "deps"), "--print", purpose], env={"PATH": d, "CC": "cc"})
    assert r.returncode == 0, r.stderr
    line = [l for l in r.stdout.splitlines() if l.startswith("deps: missing for " + purpose + ":")]
    assert len(line) == 1, r.stdout
    return line[0].split(purpose + ":", 1)[1].split()


def test_ride_needs_four_packages():
    assert sorted(missing_on_empty_machine("ride")) == sorted(RIDE)


def test_run_installs_no_test_tool():
    got = missing_on_empty_machine("run")
    assert sorted(set(got) - {"libgl1-mesa-dri"}) == sorted(RIDE + RUN_ONLY), got
    assert not set(got) & set(CHECK_ONLY)


def test_check_installs_everything():
    got = missing_on_empty_machine("check")
    assert set(RIDE + RUN_ONLY + CHECK_ONLY) <= set(got), got


def test_unknown_purpose_is_refused():
    r = run(["sh", os.path.join(ROOT, "tools", "deps"), "--print", "everything"])
    assert r.returncode == 2 and "unknown purpose 'everything'" in r.stderr, (r.returncode, r.stderr)


if __name__ == "__main__":
    main(globals())
