"""A tiny test harness for the program tests: plain functions named test_*,
run in order, closing with the line 'N passed, N failed'."""
import os
import subprocess
import sys
import tempfile
import traceback

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("BUILD", os.path.join(ROOT, "build"))


def prog(name):
    return os.path.join(BUILD if os.path.isabs(BUILD) else os.path.join(ROOT, BUILD), name)


def run(args, timeout=120, **kw):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout, cwd=kw.pop("cwd", ROOT), **kw)


def one_line_error(r, code, *needles):
    assert r.returncode == code, f"exit {r.returncode}, wanted {code}: {r.stderr!r}"
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, f"want one error line, got {r.stderr!r}"
    for n in needles:
        assert n in lines[0], f"{n!r} not in {lines[0]!r}"


def read_csv(path):
    with open(path) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    return rows[0], rows[1:]


def tmpdir():
    return tempfile.mkdtemp(prefix="coaster-test-")


def main(module_globals):
    tests = [(n, f) for n, f in module_globals.items() if n.startswith("test_") and callable(f)]
    passed = failed = 0
    for name, fn in tests:
        try:
            fn()
            passed += 1
            print(f"[ OK ] {name}")
        except Exception:  # noqa: BLE001 - report every failure and go on
            failed += 1
            print(f"[FAIL] {name}")
            traceback.print_exc(file=sys.stdout)
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
