"""Every shell command block of the README, run verbatim in a scratch copy of the tree (with its
build), as a newcomer would paste it. Skipped, and listed: the lines that need a real GPIO chip
or sudo, and `make check` (this test is part of it)."""
import os
import re
import shutil
import subprocess

from harness import BUILD, ROOT, main, slow, tmpdir

SKIP = (
    (re.compile(r"^coaster-ride --gpio-chip gpiochip"), "needs a real GPIO chip (make gpio-check proves it in a VM)"),
    (re.compile(r"\bsudo\b"), "needs sudo"),
    (re.compile(r"^make check\b"), "runs the whole suite, of which this test is part"),
)
HEAVY = ("gpio-vm", "target", "cross", "clang", "sanitize", "stage", "bench", "fuzz", "portable")


def blocks():
    docs = os.path.join(ROOT, "docs")
    text = "".join(open(os.path.join(ROOT, f)).read() for f in
                   ["README.md"] + [os.path.join("docs", n) for n in sorted(os.listdir(docs)) if n.endswith(".md")])
    return [m.group(1) for m in re.finditer(r"```(?:sh|bash|shell)\n(.*?)```", text, re.S)]


def source_files():
    """The tracked files of a checkout; in a source archive (no .git) every file but the build."""
    if os.path.isdir(os.path.join(ROOT, ".git")) and shutil.which("git"):
        return subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    skip = {os.path.basename(BUILD.rstrip("/")), "build", ".git", "__pycache__"}
    files = []
    for top, dirs, names in os.walk(ROOT):
        dirs[:] = [n for n in dirs if n != "__pycache__" and not (top == ROOT and (n in skip or n.startswith(".")))]
        files += [os.path.relpath(os.path.join(top, n), ROOT) for n in names]
    return files


def scratch():
    """The tree as a clone has it, the build beside it with its times (so make finds it done)."""
    d = tmpdir()
    files = source_files()
    for f in files:
        os.makedirs(os.path.join(d, os.path.dirname(f)), exist_ok=True)
        shutil.copy2(os.path.join(ROOT, f), os.path.join(d, f), follow_symlinks=False)
    shutil.copytree(BUILD, os.path.join(d, "build"), symlinks=True,
                    ignore=lambda path, names: [n for n in names if path == BUILD and n in HEAVY])
    return d


def ignored(path, patterns):
    """Whether .gitignore's patterns (the forms it uses: /anchored, dir/, *.glob) cover path."""
    import fnmatch
    parts = path.split(os.sep)
    for p in patterns:
        anchored, p = p.startswith("/"), p.lstrip("/")
        if p.endswith("/"):
            if (parts[0] == p[:-1]) if anchored else (p[:-1] in parts[:-1]):
                return True
        elif fnmatch.fnmatch(path if anchored else parts[-1], p):
            return True
    return False


def new_files(d, before):
    out = []
    for top, dirs, names in os.walk(d):
        dirs[:] = [n for n in dirs if not (top == d and n in ("build", ".git"))]
        out += [os.path.relpath(os.path.join(top, n), d) for n in names]
    return sorted(set(out) - before)


@slow
def test_every_readme_command_runs_verbatim():
    d, ran, skipped = scratch(), 0, []
    before = set(new_files(d, set()))
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # a newcomer's headless machine: make run renders instead
    env.pop("BUILD", None)  # the commands as written: the build folder is ./build
    for block in blocks():
        for line in block.splitlines():
            cmd = line.split("   #")[0].split("  #")[0].strip() if " #" in line else line.strip()
            if not cmd or cmd.startswith("#"):
                continue
            why = next((w for pat, w in SKIP if pat.search(cmd)), None)
            if why:
                skipped.append(f"{cmd}  ({why})")
                continue
            r = subprocess.run(["sh", "-c", cmd], cwd=d, env=env, capture_output=True, text=True, timeout=600)
            assert r.returncode == 0, f"README command failed (exit {r.returncode}): {cmd}\n{r.stderr[-2000:]}"
            ran += 1
    assert os.path.getsize(os.path.join(d, "compare.png")) > 1000
    assert len(os.listdir(os.path.join(d, "frames"))) == 300
    patterns = [l.strip() for l in open(os.path.join(ROOT, ".gitignore")) if l.strip() and not l.startswith("#")]
    stray = [f for f in new_files(d, before) if not ignored(f, patterns)]
    assert not stray, f"the docs' commands leave files .gitignore does not cover: {stray}"
    print(f"  ran {ran} README commands; skipped {len(skipped)}:")
    for s in skipped:
        print("    " + s)
    assert ran >= 7


def test_man_pages_carry_the_version_and_licence():
    header = open(os.path.join(ROOT, "lib", "coaster.h")).read()
    version = re.search(r'#define COASTER_VERSION "([^"]+)"', header).group(1)
    pages = sorted(os.listdir(os.path.join(ROOT, "man")))
    assert len(pages) >= 5, pages
    for page in pages:
        text = open(os.path.join(ROOT, "man", page)).read()
        assert f'"coaster {version}"' in text.splitlines()[0], f"{page}: .TH does not say coaster {version}"
        assert ".SH LICENSE" in text and "MIT" in text, f"{page}: no licence"
    assert "MIT" in open(os.path.join(ROOT, "LICENSE")).read().splitlines()[0]
    assert "MIT" in open(os.path.join(ROOT, "README.md")).read()


if __name__ == "__main__":
    main(globals())
