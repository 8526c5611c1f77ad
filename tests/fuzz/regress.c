/* Replays files (crashes the fuzzers once found, and the seed corpus) through both
 * fuzz targets without libFuzzer; run by `make check`. Prints 'N passed, 0 failed'. */
#include <stdio.h>
#include "targets.h"

static char buf[1 << 20];

int main(int argc, char **argv)
{
    int i, n = 0;
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        size_t len;
        if (!f) { perror(argv[i]); return 1; }
        len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        fuzz_parse_one(buf, len);
        fuzz_roundtrip_one(buf, len);
        n++;
    }
    printf("%d passed, 0 failed\n", n);
    return 0;
}
