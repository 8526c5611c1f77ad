"""tools/docs-figures writes docs/embedded.md's measured figures from the tools' output: a run's
figures land in the tables, --check tells a stale document from a current one, and a log without
the figures is refused rather than half-written."""
import os
import shutil

from harness import ROOT, main, run, tmpdir, write

TOOL = os.path.join(ROOT, "tools", "docs-figures")
LOG = os.path.join(ROOT, "tests", "programs", "data", "figures.log")


def doc_copy():
    d = tmpdir()
    path = os.path.join(d, "embedded.md")
    shutil.copy(os.path.join(ROOT, "docs", "embedded.md"), path)
    return d, path


def test_a_run_lands_in_the_tables():
    d, doc = doc_copy()
    import re
    text = re.sub(r"^instructions m4f physics_tick_small \d+$", "instructions m4f physics_tick_small 4321", open(LOG).read(),
                  flags=re.M)
    m0 = int(re.search(r"^instructions m0 physics_tick_small (\d+)$", text, re.M).group(1))
    log = write(os.path.join(d, "run.log"), text)
    r = run([TOOL, "--doc", doc, log])
    assert r.returncode == 0, r.stdout + r.stderr
    body = open(doc).read()
    assert f"| {m0:,} | 4,321 |" in body, "the tick's figure is not in the table"
    assert run([TOOL, "--doc", doc, "--check", log]).returncode == 0
    r = run([TOOL, "--doc", doc, "--check", LOG])
    assert r.returncode == 1 and "instructions" in r.stdout, r.stdout


def test_everything_outside_the_marks_is_kept():
    d, doc = doc_copy()
    before = open(doc).read()
    assert run([TOOL, "--doc", doc, LOG]).returncode == 0
    after = open(doc).read()
    strip = lambda s: [l for l in s.splitlines() if not l.startswith("|") and "figures:" not in l]
    assert strip(before) == strip(after)


def test_a_log_without_figures_changes_nothing():
    d, doc = doc_copy()
    before = open(doc).read()
    r = run([TOOL, "--doc", doc, write(os.path.join(d, "empty.log"), "nothing here\n")])
    assert r.returncode != 0 and "no figure for" in r.stderr, r.stderr
    assert open(doc).read() == before


def test_portable_lines_land_in_the_table_and_the_readme():
    d, doc = doc_copy()
    readme = os.path.join(d, "README.md")
    shutil.copy(os.path.join(ROOT, "README.md"), readme)
    log = write(os.path.join(d, "portable.log"), open(LOG).read() + "\n".join([
        'portable s390x gcc-12 "-O2 -fexcess-precision=fast" identical 0/34 (check 0/24, example 0/10)',
        'portable s390x gcc-12 "-O3 -fexcess-precision=fast" identical 0/34 (check 0/24, example 0/10)',
        'portable i386 gcc-12 "-std=c99 -O2 (no project flags)" refused: coaster: FLT_EVAL_METHOD is not 0 (float ...)',
        'known x86_64 tcc-0.9.27 "-DCOASTER_ALLOW_TCC" differs 14/34 (check 7/24, example 7/10)',
        "portable-probe curvature forced to 0: caught, 7/24 lines differ (the track's line agrees)",
        'portable-tests s390x gcc-12 "-O2" passed: 16 programs, 111 tests (tests/compat/cmocka)']) + "\n")
    r = run([TOOL, "--doc", doc, "--readme", readme, log])
    assert r.returncode == 0, r.stdout + r.stderr
    body = open(doc).read()
    assert "| s390x | gcc-12 | `-O2 -fexcess-precision=fast`, `-O3 -fexcess-precision=fast` | identical 0/34 |" in body
    assert "| i386 | gcc-12 | `-std=c99 -O2 (no project flags)` | refused: FLT_EVAL_METHOD is not 0 |" in body
    assert "| x86_64 | tcc-0.9.27 | `-DCOASTER_ALLOW_TCC` | **differs** 14/34 (documented) |" in body
    text = open(readme).read()
    assert "2 builds bit-identical" in text and "1 refused at compile time with the documented message (FLT_EVAL_METHOD" in text, text
    assert "1 documented difference (x86_64 tcc-0.9.27 `-DCOASTER_ALLOW_TCC`)" in text, text
    assert "caught on 7 of 24 lines" in text and "passed on s390x (16 programs, 111 tests)" in text
    assert run([TOOL, "--doc", doc, "--readme", readme, "--check", log]).returncode == 0


if __name__ == "__main__":
    main(globals())
