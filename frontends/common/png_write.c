/* png_write.c - see png_write.h. */
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>
#include "outfile.h"
#include "png_write.h"

int png_write_rgba(const char *path, const unsigned char *rgba, int w, int h, int bottom_up, char *err, size_t errlen)
{
    outfile out;
    png_structp png;
    png_infop info;
    int y;
    if (outfile_open(&out, path, err, errlen) != 0) return -1;
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        snprintf(err, errlen, "%s: libpng: out of memory", path);
        png_destroy_write_struct(&png, &info);
        outfile_abort(&out);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        snprintf(err, errlen, "%s: libpng could not write the image", path);
        png_destroy_write_struct(&png, &info);
        outfile_abort(&out);
        return -1;
    }
    png_init_io(png, out.f);
    /* opaque scene: store RGB, smaller and what viewers expect */
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER);
    for (y = 0; y < h; y++) {
        int row = bottom_up ? h - 1 - y : y;
        png_write_row(png, (png_const_bytep)(rgba + (size_t)row * (size_t)w * 4));
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return outfile_commit(&out, err, errlen);
}
