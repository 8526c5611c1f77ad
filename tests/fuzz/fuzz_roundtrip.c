/* libFuzzer target: parse -> format -> parse must give the same track. */
#include <stdint.h>
#include "targets.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_roundtrip_one((const char *)data, size);
    return 0;
}
