"""tests/compat/cmocka/cmocka.h, the runner the unit tests use on a core without cmocka (make
portable-check, s390x): every assertion the tests use fails when it should and passes when it
should, a failed test ends there and is counted, and the group's result is the failures' count,
as with cmocka. Built and run here, with the host's compiler."""
import os

from harness import ROOT, main, run, tmpdir, write

PROGRAM = r"""
#include <cmocka.h>
static int reached;
static void passes(void **state)
{
    float a = 1.0f;
    (void)state;
    assert_true(1); assert_false(0); assert_non_null(&a); assert_null(NULL);
    assert_int_equal(-3, -3); assert_int_not_equal(2, 3);
    assert_float_equal(1.0f, 1.05f, 0.1f); assert_float_equal(1e8f, 1e8f + 8.0f, 0.0f);
    assert_memory_equal("abc", "abc", 3); assert_string_equal("x", "x");
    print_message("passes ran\n");
}
#define FAILING(name, stmt) static void name(void **state) { (void)state; stmt; reached++; }
FAILING(f_true, assert_true(0))
FAILING(f_false, assert_false(1))
FAILING(f_non_null, assert_non_null(NULL))
FAILING(f_null, assert_null("p"))
FAILING(f_int, assert_int_equal(-1, 1))
FAILING(f_int_not, assert_int_not_equal(4, 4))
FAILING(f_float, assert_float_equal(1.0f, 1.2f, 0.1f))
FAILING(f_memory, assert_memory_equal("abc", "abd", 3))
FAILING(f_string, assert_string_equal("x", "y"))
FAILING(f_fail, fail())
FAILING(f_fail_msg, fail_msg("said %d", 7))
int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(passes), cmocka_unit_test(f_true), cmocka_unit_test(f_false), cmocka_unit_test(f_non_null),
        cmocka_unit_test(f_null), cmocka_unit_test(f_int), cmocka_unit_test(f_int_not), cmocka_unit_test(f_float),
        cmocka_unit_test(f_memory), cmocka_unit_test(f_string), cmocka_unit_test(f_fail), cmocka_unit_test(f_fail_msg),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    return failed == 11 && reached == 0 ? 0 : 100 + failed;
}
"""


def test_each_assertion_fails_and_passes_as_cmocka_does():
    d = tmpdir()
    src = write(os.path.join(d, "t.c"), PROGRAM)
    exe = os.path.join(d, "t")
    r = run(["cc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-I" + os.path.join(ROOT, "tests", "compat", "cmocka"),
             src, "-o", exe, "-lm"])
    assert r.returncode == 0, r.stderr
    r = run([exe])
    assert r.returncode == 0, (r.returncode, r.stderr[-800:])  # 11 failed, none ran past its assertion
    assert "passes ran" in r.stdout
    assert "[       OK ] passes" in r.stderr and "[  FAILED  ] f_fail_msg" in r.stderr
    assert "t.c:" in r.stderr and "said 7" in r.stderr and "-1 != 1" in r.stderr
    assert r.stderr.rstrip().endswith("[  FAILED  ] 11 test(s).")


if __name__ == "__main__":
    main(globals())
