/* version.c - the library's version and result names. */
#include "coaster.h"

const char *coaster_version(void) { return COASTER_VERSION; }

const char *coaster_result_name(coaster_result r)
{
    switch (r) {
    case COASTER_OK: return "ok";
    case COASTER_EINVAL: return "invalid argument";
    case COASTER_EPARSE: return "parse error";
    case COASTER_ERANGE: return "value out of range";
    case COASTER_ECAPACITY: return "capacity exceeded";
    case COASTER_EEMPTY: return "empty track";
    case COASTER_EZEROLEN: return "zero-length track";
    case COASTER_ESPACE: return "buffer too small";
    case COASTER_EMISMATCH: return "mismatch (unused since 0.4)";
    case COASTER_EOPEN: return "the track is not closed (its segments do not join)";
    }
    return "unknown";
}
