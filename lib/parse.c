/* parse.c - the track text format (coaster-track(5), docs/reference.md): validate the whole text
 * first, then append, so a bad file never changes the destination. A check that fails returns
 * an error's number (below) and leaves what the message needs in a perr; the one report()
 * turns it into the status, so each check is a compare and a small return, and a firmware
 * built with COASTER_NO_MESSAGES links no text (docs/embedded.md). */
#include <string.h>
#include "internal.h"

#define MAX_TOK 6

typedef struct pending {
    vec3 pts[4];
    int npts, lift, bank, line, nsec;
    int dline; /* the first lift/bank/section line, for "not followed by a segment" */
    float lift_speed, bank_deg;
    coaster_section sec[COASTER_SECTIONS];
} pending;

/* A parse error: its number, the line, and the number and token its message names. */
typedef struct perr {
    int line;
    long n;
    const char *tok;
    size_t toklen;
} perr;

/* The errors in the order of their texts below, grouped by code: EPARSE, ERANGE, ECAPACITY, EEMPTY. */
enum {
    E_NUL = 1, E_LONG, E_EMPTY_FIELD, E_KEYWORD, E_COUNT, E_NAN, E_LIFT_INSIDE, E_BANK_INSIDE, E_LIFT_TWICE,
    E_BANK_TWICE, E_LIFT_ARGS, E_BANK_ARGS, E_BANK_NEEDS, E_LIFT_NAN, E_BANK_NAN, E_SEC_INSIDE, E_LAUNCH_NEEDS,
    E_SEC_WORD, E_FROM_NEEDS, E_TO_NEEDS, E_OVERLAP, E_SEC_TOKENS, E_PARTIAL, E_LIFT_ALONE, E_BANK_ALONE, E_SEC_ALONE,
    E_BEYOND, E_LIFT_RANGE, E_BANK_RANGE, E_SEC_SPEED, E_SEC_T, E_SEC_ORDER, /* ERANGE */
    E_SECTIONS, E_SEGMENTS,                                                  /* ECAPACITY */
    E_NO_POINTS                                                              /* EEMPTY */
};

#ifndef COASTER_NO_MESSAGES
/* One text an error, in the order above: %d is the perr's number, %s an "s" unless it is 1, %q its
 * token in quotes (cut to what fits 40 bytes counted from the text's start or the last %). */
static const char texts[] =
    "NUL byte in text\0line longer than %d bytes\0empty field (a comma with no number before or after it)\0"
    "unknown keyword %q (expected x y z, or lift, bank, brake, station, launch)\0"
    "expected 3 numbers (x y z), found %d field%s\0not a number in field %d: %q\0"
    "'lift' inside a segment (must precede its first point)\0'bank' inside a segment (must precede its first point)\0"
    "second 'lift' for one segment\0second 'bank' for one segment\0'lift' takes at most one speed\0"
    "'bank' takes one angle in degrees\0'bank' needs an angle in degrees\0lift speed is not a number\0"
    "bank angle is not a number\0a section line inside a segment (must precede its first point)\0"
    "'launch' needs a speed in m/s\0expected 'from T' or 'to T' after the section's speed\0"
    "'from' needs a t in [0, 1]\0'to' needs a t in [0, 1]\0sections overlap in one segment\0"
    "a section line takes a speed, 'from T' and 'to T' at most\0"
    "segment has %d of 4 points (point count must be a multiple of 4)\0'lift' not followed by a segment\0"
    "'bank' not followed by a segment\0a section line not followed by a segment\0"
    "coordinate out of range (beyond 1e6) in field %d\0lift speed must be in (0, 100] m/s\0"
    "bank angle must be within +-3600 degrees\0section speed must be in (0, 100] m/s\0"
    "a section's t must be in [0, 1]\0a section's 'from' must be before its 'to'\0"
    "more than %d sections in one segment (COASTER_SECTIONS)\0"
    "the track holds %d segments at most\0no control points";

/* The token in quotes at out[k], k - mark counted as in a 40-byte buffer (a message is one
 * line: control bytes as '?'); returns the new k. */
static size_t quote(char *out, size_t k, size_t mark, const char *tok, size_t n)
{
    size_t i, end = mark + 40;
    if (k + 1 < end) out[k++] = '\'';
    for (i = 0; i < n && k + 5 < end; i++) out[k++] = (unsigned char)tok[i] < 32 || tok[i] == 127 ? '?' : tok[i];
    if (i < n && k + 4 < end) { out[k++] = '.'; out[k++] = '.'; out[k++] = '.'; }
    if (k + 1 < end) out[k++] = '\'';
    return k;
}

/* Error id's text with the perr's number and token, into out (size > 100: every text fits). */
static void compose(char *out, size_t size, int id, const perr *e)
{
    const char *f = texts;
    size_t k = 0, mark = 0;
    while (--id > 0)
        while (*f++) {}
    for (; *f && k + 41 < size; f++) {
        if (*f != '%') { out[k++] = *f; continue; }
        f++;
        if (*f == 'd') k += coaster_priv_digits(out + k, (unsigned long)e->n, 1);
        else if (*f == 's') { if (e->n != 1) out[k++] = 's'; }
        else k = quote(out, k, mark, e->tok, e->toklen);
        mark = k;
    }
    out[k] = '\0';
}
#endif

static coaster_result report(coaster_status *st, int id, const perr *e)
{
    coaster_result code = id < E_BEYOND ? COASTER_EPARSE : id < E_SECTIONS ? COASTER_ERANGE
                          : id < E_NO_POINTS ? COASTER_ECAPACITY : COASTER_EEMPTY;
#ifdef COASTER_NO_MESSAGES
    return coaster_priv_fail_text(st, code, coaster_priv_at(e->line, -1), "");
#else
    char msg[sizeof st->message];
    if (!st) return code;
    compose(msg, sizeof msg, id, e);
    return coaster_priv_fail_text(st, code, coaster_priv_at(e->line, -1), msg);
#endif
}

/* id, with the number its message names. */
static int with_n(perr *e, int id, long n)
{
    e->n = n;
    return id;
}

/* A token is the keyword w (lower-case), in any case: `Lift` and `LIFT` are `lift`. */
static int word_is(const char *tok, size_t n, const char *w)
{
    size_t i;
    for (i = 0; i < n && w[i]; i++) {
        char c = tok[i] >= 'A' && tok[i] <= 'Z' ? (char)(tok[i] - 'A' + 'a') : tok[i];
        if (c != w[i]) return 0;
    }
    return i == n && !w[i];
}

/* The keywords, in the order of K_: the line's, the section's, and a number's words. */
enum { K_LIFT = 1, K_BANK, K_BRAKE, K_STATION, K_LAUNCH, K_FROM, K_TO, K_INF, K_INFINITY, K_NAN };
static int is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

/* The keyword a token is (K_), or 0. */
static int keyword(const char *tok, size_t n)
{
    static const char words[] = "lift\0bank\0brake\0station\0launch\0from\0to\0inf\0infinity\0nan\0";
    const char *w = words;
    int k;
    if (!n || !is_letter(tok[0])) return 0; /* a number, mostly */
    for (k = 1; *w; k++) {
        if (word_is(tok, n, w)) return k;
        while (*w++) {}
    }
    return 0;
}

static int is_sep(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\v' || c == '\f'; }

/* A `lift [SPEED]` or `bank DEGREES` line, before a segment's first point. */
static int directive(pending *pd, int is_lift, const char **tok, const size_t *toklen, int ntok, int line)
{
    float v = 0.0f;
    int b = !is_lift; /* the bank's error follows the lift's */
    if (pd->npts != 0) return E_LIFT_INSIDE + b;
    if (is_lift ? pd->lift : pd->bank) return E_LIFT_TWICE + b;
    if (ntok > 2) return E_LIFT_ARGS + b;
    if (!is_lift && ntok != 2) return E_BANK_NEEDS;
    if (ntok == 2 && !coaster_priv_parse_number(tok[1], toklen[1], &v)) return E_LIFT_NAN + b;
    if (is_lift) {
        if (ntok == 2 && !(v > 0.0f && v <= 100.0f)) return E_LIFT_RANGE;
        pd->lift = 1;
        pd->lift_speed = v;
    } else {
        if (!(v >= -3600.0f && v <= 3600.0f)) return E_BANK_RANGE;
        pd->bank = 1;
        pd->bank_deg = v;
    }
    if (!pd->dline) pd->dline = line;
    return 0;
}

/* "from T" / "to T" after a section's speed: the part of the segment it covers. */
static int section_range(coaster_section *sc, const char **tok, const size_t *toklen, int i, int ntok)
{
    for (; i < ntok; i += 2) {
        int kw = keyword(tok[i], toklen[i]);
        float v;
        if (kw != K_FROM && kw != K_TO) return E_SEC_WORD;
        if (i + 1 >= ntok || !coaster_priv_parse_number(tok[i + 1], toklen[i + 1], &v))
            return kw == K_FROM ? E_FROM_NEEDS : E_TO_NEEDS;
        if (!(v >= 0.0f && v <= 1.0f)) return E_SEC_T;
        if (kw == K_FROM) sc->from = v; else sc->to = v;
    }
    return sc->from < sc->to ? 0 : E_SEC_ORDER;
}

/* A section copied field by field (gcc makes a struct copy a memcpy call on the Cortex-M0). */
static void put_section(coaster_section *to, const coaster_section *from)
{
    to->kind = from->kind;
    to->speed = from->speed;
    to->from = from->from;
    to->to = from->to;
}

/* `brake [SPEED]`, `station [SPEED]` or `launch SPEED`, each with an optional `from T` and
 * `to T`, before a segment's first point. */
static int section(pending *pd, int kind, const char **tok, const size_t *toklen, int ntok, perr *e)
{
    coaster_section sc;
    int i = 1, k, id;
    memset(&sc, 0, sizeof sc);
    sc.kind = (unsigned char)kind;
    sc.to = 1.0f;
    if (ntok > MAX_TOK) return E_SEC_TOKENS;
    if (pd->npts != 0) return E_SEC_INSIDE;
    if (pd->nsec >= COASTER_SECTIONS) return with_n(e, E_SECTIONS, COASTER_SECTIONS);
    if (ntok > 1 && coaster_priv_parse_number(tok[1], toklen[1], &sc.speed)) {
        if (!(sc.speed > 0.0f && sc.speed <= 100.0f)) return E_SEC_SPEED;
        i = 2;
    } else if (kind == COASTER_SECTION_LAUNCH) {
        return E_LAUNCH_NEEDS;
    }
    if ((id = section_range(&sc, tok, toklen, i, ntok)) != 0) return id;
    for (k = 0; k < pd->nsec; k++)
        if (sc.from < pd->sec[k].to && pd->sec[k].from < sc.to) return E_OVERLAP;
    put_section(&pd->sec[pd->nsec++], &sc); /* its padding stays the pending's zeros */
    if (!pd->dline) pd->dline = e->line;
    return 0;
}

/* The line starting at *at: its end (without the newline or a CR before it), the next
 * line's start in *at. A NUL byte or an overlong line is an error. */
static int next_line(const char *text, size_t len, size_t *at, size_t *end, perr *e)
{
    size_t start = *at;
    while (*at < len && text[*at] != '\n') {
        if (text[*at] == '\0') return E_NUL;
        (*at)++;
    }
    *end = *at;
    if (*at < len) (*at)++; /* the newline */
    if (*end > start && text[*end - 1] == '\r') (*end)--; /* CRLF counts like LF */
    return *end - start > COASTER_MAX_LINE ? with_n(e, E_LONG, COASTER_MAX_LINE) : 0;
}

/* Split [start, end) (comment removed) into fields: blanks separate, and so does one
 * comma among them; two commas in a row, or one at either end, leave an empty field. */
static int split(const char *text, size_t start, size_t end, const char **tok, size_t *toklen, int *ntok)
{
    size_t i;
    int commas = 0;
    *ntok = 0;
    for (i = start; i < end; i++)
        if (text[i] == '#') { end = i; break; }
    for (i = start; i < end;) {
        size_t b;
        for (; i < end && is_sep(text[i]); i++) commas += text[i] == ',';
        if (commas > (*ntok > 0) || (i >= end && commas > 0)) return E_EMPTY_FIELD;
        if (i >= end) break;
        b = i;
        while (i < end && !is_sep(text[i])) i++;
        if (*ntok < MAX_TOK) { tok[*ntok] = text + b; toklen[*ntok] = i - b; }
        (*ntok)++;
        commas = 0;
    }
    return 0;
}

/* A line of three coordinates, added to the pending segment. Every number decimal.c reads is
 * finite or overflows to infinity (inf and nan spelled out are not numbers there), so a
 * coordinate's magnitude is compared in its bits. */
static int point(pending *pd, int kw, const char **tok, const size_t *toklen, int ntok, perr *e)
{
    float c[3];
    int k;
    e->tok = tok[0];
    e->toklen = toklen[0];
    /* a letter first (a keyword out of place, or none), not a number's word: not a number either */
    if (kw ? kw < K_INF : is_letter(tok[0][0]) || tok[0][0] == '_') return E_KEYWORD;
    if (ntok != 3) return with_n(e, E_COUNT, ntok);
    for (k = 0; k < 3; k++) {
        uint32_t u;
        e->tok = tok[k];
        e->toklen = toklen[k];
        if (!coaster_priv_parse_number(tok[k], toklen[k], &c[k])) return with_n(e, E_NAN, k + 1);
        memcpy(&u, &c[k], sizeof u);
        if ((u & 0x7fffffffu) > 0x49742400u) return with_n(e, E_BEYOND, k + 1); /* |c| > 1e6f: COASTER_MAX_COORD */
    }
    if (pd->npts == 0) pd->line = e->line; /* src_line: the segment's first point, as coaster.h says */
    pd->pts[pd->npts++] = v3(c[0], c[1], c[2]);
    return 0;
}

/* A whole pending segment goes into the track at index s (field by field: gcc would call
 * memcpy, which nothing else in a firmware links). */
static void store(coaster_track *track, int s, const pending *pd)
{
    int i;
    for (i = 0; i < 4; i++) {
        track->cp[s][i].x = pd->pts[i].x;
        track->cp[s][i].y = pd->pts[i].y;
        track->cp[s][i].z = pd->pts[i].z;
    }
    track->lift[s] = (unsigned char)pd->lift;
    track->lift_speed[s] = pd->lift_speed;
    track->src_line[s] = pd->line;
    track->bank_fixed[s] = (unsigned char)pd->bank;
    track->bank_deg[s] = pd->bank_deg;
    memset(track->section[s], 0, sizeof track->section[s]);
    for (i = 0; i < pd->nsec; i++) put_section(&track->section[s][i], &pd->sec[i]);
}

/* What is left over at the end of the text (e->line: the last line). */
static int finish(const pending *pd, int any_point, perr *e)
{
    int id = pd->npts ? E_PARTIAL : pd->lift ? E_LIFT_ALONE : pd->bank ? E_BANK_ALONE : pd->nsec ? E_SEC_ALONE : 0;
    if (id) e->line = pd->npts ? pd->line : pd->dline;
    if (id == E_PARTIAL) return with_n(e, id, pd->npts);
    if (id || any_point) return id;
    if (e->line < 1) e->line = 1;
    return E_NO_POINTS;
}

/* One pass over the text. With track == NULL it only validates and counts. Returns 0 or an
 * error (e says where and what). */
static int pass(coaster_track *track, int base, int cap, const char *text, size_t len, perr *e, int *segments)
{
    size_t at = 0;
    int nseg = 0, any_point = 0, id = 0;
    pending pd;
    memset(&pd, 0, sizeof pd);
    e->line = 0;
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB && (unsigned char)text[2] == 0xBF)
        at = 3;
    while (at < len && !id) {
        size_t start = at, end = at;
        const char *tok[MAX_TOK];
        size_t toklen[MAX_TOK];
        int ntok, kw;
        e->line++;
        if ((id = next_line(text, len, &at, &end, e)) != 0 || (id = split(text, start, end, tok, toklen, &ntok)) != 0)
            break;
        if (ntok == 0) continue;
        kw = keyword(tok[0], toklen[0]);
        if (kw == K_LIFT || kw == K_BANK) {
            id = directive(&pd, kw == K_LIFT, tok, toklen, ntok, e->line);
        } else if (kw >= K_BRAKE && kw <= K_LAUNCH) {
            id = section(&pd, kw - K_BRAKE + COASTER_SECTION_BRAKE, tok, toklen, ntok, e);
        } else if ((id = point(&pd, kw, tok, toklen, ntok, e)) == 0) {
            any_point = 1;
            if (pd.npts < 4) continue;
            if (base + nseg >= cap) {
                e->line = pd.line;
                return with_n(e, E_SEGMENTS, cap);
            }
            if (track) store(track, base + nseg, &pd);
            nseg++;
            memset(&pd, 0, sizeof pd);
        }
    }
    *segments = nseg;
    return id ? id : finish(&pd, any_point, e);
}

coaster_result coaster_track_parse(coaster_track *track, const char *name, const char *text, size_t len,
                                   coaster_status *st)
{
    int nseg = 0, id;
    perr e;
    coaster_result r;
    (void)name; /* the status's line says where; the program that read the file names it */
    if ((r = coaster_priv_check_track(track, 0, st)) != COASTER_OK) return r;
    if (!text && len) return coaster_priv_error(st, COASTER_EINVAL, "NULL text with a length");
    if ((id = pass(NULL, track->count, track->cap_, text ? text : "", len, &e, &nseg)) != 0) return report(st, id, &e);
    pass(track, track->count, track->cap_, text, len, &e, &nseg);
    track->count += nseg;
    track->built_ = 0;
    if (st) { st->code = COASTER_OK; st->line = 0; st->segment = -1; st->message[0] = '\0'; }
    return COASTER_OK;
}
