"""Decode 8-bit RGB/RGBA non-interlaced PNGs (what coaster writes) with the standard library."""
import struct
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, (depth, ctype, interlace)
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return Image(w, h, bpp, rows)


class Image:
    def __init__(self, w, h, bpp, rows):
        self.w, self.h, self.bpp, self.rows = w, h, bpp, rows

    def px(self, x, y):
        r = self.rows[y]
        return tuple(r[x * self.bpp:x * self.bpp + 3])

    def pixels(self):
        for y in range(self.h):
            for x in range(self.w):
                yield self.px(x, y)


def diff_count(a, b, tol=0, rows=None):
    """Pixels whose channels differ by more than tol (only rows y0 <= y < y1 if rows is given)."""
    assert (a.w, a.h) == (b.w, b.h)
    n = 0
    y0, y1 = rows or (0, a.h)
    for ra, rb in zip(a.rows[y0:y1], b.rows[y0:y1]):
        if ra == rb:
            continue
        for i in range(0, len(ra), a.bpp):
            if max(abs(ra[i + k] - rb[i + k]) for k in range(3)) > tol:
                n += 1
    return n
