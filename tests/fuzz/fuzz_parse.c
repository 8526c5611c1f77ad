/* libFuzzer target: the track parser on arbitrary bytes. */
#include <stdint.h>
#include "targets.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_parse_one((const char *)data, size);
    return 0;
}
