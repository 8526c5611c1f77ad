/* test_api.c - the shape of the 0.4 header (lib/coaster.h, read from the repository's root, where
 * the tests run): ONE point query and the table are the only calls that give a point, and the
 * header stays short enough to read. */
#include <ctype.h>
#include "helpers.h"

#define HEADER "lib/coaster.h"
#define HEADER_MAX_LINES 450

static char text[1 << 20];

/* Does decl (one COASTER_API declaration, comments removed) output a point: a parameter of type
 * coaster_point * or coaster_table *, or returning one (by value or pointer)? */
static int gives_a_point(const char *decl)
{
    const char *types[] = {"coaster_point", "coaster_table"}, *paren = strchr(decl, '(');
    size_t k;
    for (k = 0; k < 2; k++) {
        const char *p = decl;
        size_t n = strlen(types[k]);
        while ((p = strstr(p, types[k])) != NULL) {
            const char *q = p + n;
            int word = (p == decl || !(isalnum((unsigned char)p[-1]) || p[-1] == '_')) && !(isalnum((unsigned char)*q) || *q == '_');
            while (*q == ' ' || *q == '\t' || *q == '\n') q++;
            if (word && (*q == '*' || (paren && p < paren))) return 1; /* a pointer, or the return type */
            p += n;
        }
    }
    return 0;
}

/* The function's name: the identifier before the first '('. */
static void name_of(const char *decl, char *out, size_t cap)
{
    const char *paren = strchr(decl, '('), *e, *b;
    size_t n;
    out[0] = '\0';
    if (!paren) return;
    e = paren;
    while (e > decl && isspace((unsigned char)e[-1])) e--;
    b = e;
    while (b > decl && (isalnum((unsigned char)b[-1]) || b[-1] == '_')) b--;
    n = (size_t)(e - b) < cap - 1 ? (size_t)(e - b) : cap - 1;
    memcpy(out, b, n);
    out[n] = '\0';
}

/* Remove comments (block and line) and preprocessor lines, in place. */
static void strip(char *s)
{
    char *r = s, *w = s;
    int bol = 1;
    while (*r) {
        if (r[0] == '/' && r[1] == '*') {
            char *e = strstr(r + 2, "*/");
            r = e ? e + 2 : r + strlen(r);
            *w++ = ' ';
        } else if (r[0] == '/' && r[1] == '/') {
            while (*r && *r != '\n') r++;
        } else if (bol && *r == '#') {
            while (*r && !(*r == '\n' && r[-1] != '\\')) r++;
        } else {
            bol = *r == '\n' ? 1 : (bol && (*r == ' ' || *r == '\t'));
            *w++ = *r++;
        }
    }
    *w = '\0';
}

static void only_two_calls_give_a_point(void **state)
{
    char *p, found[8][64];
    int n = 0, decls = 0, i;
    long len;
    (void)state;
    len = read_file(HEADER, text, sizeof text);
    if (len <= 0) fail_msg("cannot read %s (the tests run from the repository's root)", HEADER);
    strip(text);
    for (p = strstr(text, "COASTER_API"); p; p = strstr(p, "COASTER_API")) {
        char decl[2048], *end;
        size_t k;
        p += strlen("COASTER_API");
        if (isalnum((unsigned char)*p) || *p == '_') continue; /* another identifier */
        end = strpbrk(p, ";{");
        if (!end) break;
        k = (size_t)(end - p) < sizeof decl - 1 ? (size_t)(end - p) : sizeof decl - 1;
        memcpy(decl, p, k);
        decl[k] = '\0';
        if (!strchr(decl, '(')) continue; /* the macro's own definition */
        decls++;
        if (gives_a_point(decl)) {
            if (n < 8) name_of(decl, found[n], sizeof found[n]);
            n++;
        }
        p = end;
    }
    print_message("%d COASTER_API declarations, %d give a point\n", decls, n);
    for (i = 0; i < n && i < 8; i++) print_message("  %s\n", found[i]);
    assert_true(decls > 50); /* the scan found the header's calls */
    if (n != 2) fail_msg("%d calls give a point, want 2 (coaster_track_point, coaster_track_table)", n);
    assert_true((strcmp(found[0], "coaster_track_point") == 0 && strcmp(found[1], "coaster_track_table") == 0) ||
                (strcmp(found[1], "coaster_track_point") == 0 && strcmp(found[0], "coaster_track_table") == 0));
}

/* The scan itself: it finds what it should in a made-up header, and nothing else. */
static void the_scan_finds_point_outputs(void **state)
{
    (void)state;
    assert_true(gives_a_point(" coaster_result f(const coaster_track *t, coaster_point *out)"));
    assert_true(gives_a_point(" coaster_result g(const coaster_track *t, int s, coaster_table*out)"));
    assert_true(gives_a_point(" coaster_point *h(void)"));
    assert_false(gives_a_point(" coaster_result k(const coaster_track *t, coaster_point_kind kind)"));
    assert_false(gives_a_point(" coaster_result m(const coaster_track *t, coaster_joint *out)"));
    assert_true(gives_a_point(" coaster_point n(void)"));
    assert_false(gives_a_point(" float o(const coaster_track *t, coaster_point p)"));
}

static void header_is_short(void **state)
{
    long len, i, lines = 0;
    (void)state;
    len = read_file(HEADER, text, sizeof text);
    if (len <= 0) fail_msg("cannot read %s (the tests run from the repository's root)", HEADER);
    for (i = 0; i < len; i++) lines += text[i] == '\n';
    if (len > 0 && text[len - 1] != '\n') lines++;
    print_message("%s: %ld lines\n", HEADER, lines);
    if (lines > HEADER_MAX_LINES) fail_msg("%s has %ld lines, at most %d wanted", HEADER, lines, HEADER_MAX_LINES);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_scan_finds_point_outputs),
        cmocka_unit_test(only_two_calls_give_a_point),
        cmocka_unit_test(header_is_short),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
