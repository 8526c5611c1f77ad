/* libFuzzer target: the viewer's script parser (frontends/view/script.c) on arbitrary
 * bytes. A parse either fails with "name:line: what" or gives events whose frames start
 * at 1 and never go backwards, with terminated paths. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "script.h"

/* script_load reads files through trackload; the fuzzer only parses memory. */
int trackload_read(const char *path, char *buf, size_t cap, size_t *len, char *err, size_t errlen);
int trackload_read(const char *path, char *buf, size_t cap, size_t *len, char *err, size_t errlen)
{
    (void)path; (void)buf; (void)cap; (void)len; (void)err; (void)errlen;
    return -1;
}

static script s;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[512];
    int i;
    err[0] = '\0';
    if (script_parse(&s, "fuzz", (const char *)data, size, NULL, err, sizeof err) != 0) {
        if (strncmp(err, "fuzz:", 5) != 0 || strchr(err, '\n')) abort(); /* one line, naming the place */
        return 0;
    }
    for (i = 0; i < s.count; i++) {
        if (s.ev[i].frame < 1 || (i > 0 && s.ev[i].frame < s.ev[i - 1].frame)) abort();
        if (memchr(s.ev[i].path, '\0', sizeof s.ev[i].path) == NULL) abort();
    }
    return 0;
}
