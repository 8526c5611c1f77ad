/* cmocka.h - the part of cmocka's interface the unit tests use, for a target without cmocka
 * (make portable-check runs the tests on a big-endian core, statically linked under qemu-user,
 * where Debian has no cross-built cmocka). The same checks as cmocka 1.1: a failed assertion
 * prints file:line and the values, and ends that test; the group's result is the number of tests
 * that failed. The host builds use Debian's cmocka, not this. */
#ifndef COASTER_MINI_CMOCKA_H
#define COASTER_MINI_CMOCKA_H

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

struct CMUnitTest {
    const char *name;
    void (*test_func)(void **state);
};
typedef int (*CMFixtureFunction)(void **state);

#define cmocka_unit_test(f) {#f, f}
#define cmocka_run_group_tests(group, setup, teardown) \
    mini_cmocka_run(#group, group, sizeof(group) / sizeof((group)[0]), setup, teardown)

static jmp_buf mini_cmocka_jump;

static inline void mini_cmocka_fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s:%d: error: ", file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    longjmp(mini_cmocka_jump, 1);
}

static inline void print_message(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
}

/* cmocka's float_compare: close within epsilon, or within FLT_EPSILON of the larger. */
static inline int mini_cmocka_float_near(float a, float b, float eps)
{
    float d = fabsf(a - b), big = fabsf(a) > fabsf(b) ? fabsf(a) : fabsf(b);
    return d <= eps || d <= big * FLT_EPSILON;
}

#define MINI_FAIL(...) mini_cmocka_fail(__FILE__, __LINE__, __VA_ARGS__)
#define assert_true(c) ((c) ? (void)0 : MINI_FAIL("%s", #c))
#define assert_false(c) (!(c) ? (void)0 : MINI_FAIL("!(%s)", #c))
#define assert_non_null(p) ((p) != NULL ? (void)0 : MINI_FAIL("%s is NULL", #p))
#define assert_null(p) ((p) == NULL ? (void)0 : MINI_FAIL("%s is not NULL", #p))
#define assert_int_equal(a, b)                                                                     \
    ((uintmax_t)(a) == (uintmax_t)(b) ? (void)0                                                    \
                                      : MINI_FAIL("%jd != %jd", (intmax_t)(uintmax_t)(a), (intmax_t)(uintmax_t)(b)))
#define assert_int_not_equal(a, b) \
    ((uintmax_t)(a) != (uintmax_t)(b) ? (void)0 : MINI_FAIL("%jd == %jd", (intmax_t)(uintmax_t)(a), (intmax_t)(uintmax_t)(b)))
#define assert_float_equal(a, b, e) \
    (mini_cmocka_float_near((float)(a), (float)(b), (float)(e)) ? (void)0 : MINI_FAIL("%f != %f", (double)(a), (double)(b)))
#define assert_memory_equal(a, b, n) \
    (memcmp((a), (b), (n)) == 0 ? (void)0 : MINI_FAIL("%s and %s differ in their %lu bytes", #a, #b, (unsigned long)(n)))
#define assert_string_equal(a, b) (strcmp((a), (b)) == 0 ? (void)0 : MINI_FAIL("\"%s\" != \"%s\"", (a), (b)))
#define fail() MINI_FAIL("fail()")
#define fail_msg(...) MINI_FAIL(__VA_ARGS__)

static inline int mini_cmocka_run(const char *group, const struct CMUnitTest *t, size_t n, CMFixtureFunction setup,
                           CMFixtureFunction teardown)
{
    volatile int failed = 0;
    size_t i;
    void *state = NULL;
    if (setup && setup(&state) != 0) return (int)n;
    fprintf(stderr, "[==========] %s: Running %lu test(s).\n", group, (unsigned long)n);
    for (i = 0; i < n; i++) {
        fprintf(stderr, "[ RUN      ] %s\n", t[i].name);
        if (setjmp(mini_cmocka_jump) == 0) {
            t[i].test_func(&state);
            fprintf(stderr, "[       OK ] %s\n", t[i].name);
        } else {
            fprintf(stderr, "[  FAILED  ] %s\n", t[i].name);
            failed++;
        }
    }
    if (teardown) teardown(&state);
    fprintf(stderr, "[  %s  ] %lu test(s).\n", failed ? "FAILED" : "PASSED", failed ? (unsigned long)failed : (unsigned long)n);
    return failed;
}

#endif
