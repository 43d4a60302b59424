/* PNG writing with libpng: BGRX rows in, RGB out (each row converted here, then written). */
#include "render/png.h"

#include <errno.h>
#include <png.h>
#include <zlib.h> /* crc32, adler32 for the flat-image writer */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct png_job {
    char *err;
    size_t errlen;
    const char *path;
} png_job;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_job *j = png_get_error_ptr(png);
    if (j->err) snprintf(j->err, j->errlen, "%s: libpng: %s", j->path, msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static const int filters[5] = {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG,
                               PNG_FILTER_PAETH};

/* One row of w BGRX pixels as RGB bytes. Done here rather than by libpng's transforms
 * (png_set_bgr, png_set_filler), which cost a fifth of the encoding time of a plot. */
static void bgrx_to_rgb(const uint8_t *bgrx, int w, png_bytep rgb)
{
    for (int x = 0; x < w; x++, bgrx += 4, rgb += 3) {
        rgb[0] = bgrx[2];
        rgb[1] = bgrx[1];
        rgb[2] = bgrx[0];
    }
}

/* The libpng part, separate so that setjmp's restrictions on locals stay in one frame. */
static int encode(FILE *f, const uint8_t *bgrx, int w, int h, size_t stride, int level, int filter,
                  png_job *job, png_bytep rgb)
{
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, job, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        if (job->err) snprintf(job->err, job->errlen, "%s: libpng: out of memory", job->path);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, level);
    /* zlib's hash table at half its default size: it is slid every 32 KiB of input, which at
     * level 1 is ~40 % of the instructions; the plots encode ~8 % faster, 0.02 % larger */
    png_set_compression_mem_level(png, 7);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, filters[filter]);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        bgrx_to_rgb(bgrx + (size_t)y * stride, w, rgb);
        png_write_row(png, rgb);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int rnd_png_write_bgrx(const char *path, const uint8_t *bgrx, int w, int h, size_t stride,
                       int level, int filter, char *err, size_t errlen)
{
    if (!path || !bgrx || w < 1 || h < 1 || level < 0 || level > 9 || filter < 0 || filter > 4) {
        if (err) snprintf(err, errlen, "%s: bad PNG arguments", path ? path : "(null)");
        return -1;
    }
    size_t n = strlen(path) + 5;
    char *tmp = malloc(n);
    png_bytep rgb = malloc((size_t)w * 3);
    if (!tmp || !rgb) {
        free(tmp);
        free(rgb);
        if (err) snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    snprintf(tmp, n, "%s.tmp", path);
    png_job job = {err, errlen, path};
    int rc = -1;
    FILE *f = fopen(tmp, "wb");
    if (f) setvbuf(f, NULL, _IOFBF, (size_t)1 << 16); /* libpng writes 8 KiB at a time */
    if (!f) {
        if (err) snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
    } else {
        rc = encode(f, bgrx, w, h, stride, level, filter, &job, rgb);
        if (fclose(f) != 0 && rc == 0) {
            if (err) snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
            rc = -1;
        }
        if (rc == 0 && rename(tmp, path) != 0) {
            if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno));
            rc = -1;
        }
        if (rc != 0) remove(tmp);
    }
    free(tmp);
    free(rgb);
    return rc;
}

/* ---- The flat-image writer (rnd_png_write_bgrx_flat) ----------------------------------
 * One deflate block with the fixed codes of RFC 1951 (no code tables to build or send), its
 * matches found only at three distances: the byte before (runs of a grey or white), the pixel
 * before (runs of a colour), the row above (whatever repeats from row to row: the background,
 * grid lines, the frame, a flat stretch of a trace). A plot is mostly that: it encodes at a
 * fraction of zlib's level 1, which hashes every position. Rows are filtered with "none". */

/* The fixed literal/length code of symbol sym (RFC 1951 3.2.6), bit-reversed for an LSB-first
 * stream, in *code, its length returned. */
static int fixed_code(int sym, uint32_t *code)
{
    uint32_t c;
    int n;
    if (sym < 144) c = 0x30 + (uint32_t)sym, n = 8;
    else if (sym < 256) c = 0x190 + (uint32_t)(sym - 144), n = 9;
    else if (sym < 280) c = (uint32_t)(sym - 256), n = 7;
    else c = 0xc0 + (uint32_t)(sym - 280), n = 8;
    uint32_t r = 0;
    for (int i = 0; i < n; i++) r |= ((c >> i) & 1u) << (n - 1 - i);
    *code = r;
    return n;
}

typedef struct flat_writer {
    FILE *f;
    uint64_t bits;               /* pending bits, LSB first */
    int nbits;
    unsigned char out[1 << 16];  /* the IDAT chunk being filled */
    size_t used;
    int failed;
    uint32_t lit_code[256];      /* literals: code and length */
    uint8_t lit_len[256];
    uint32_t len_code[259];      /* match lengths 3..258: code with its extra bits */
    uint8_t len_len[259];
} flat_writer;

static void put_be32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24), p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8), p[3] = (unsigned char)v;
}

/* Write a chunk (type, data) with its length and CRC. */
static void flat_chunk(flat_writer *fw, const char *type, const unsigned char *data, size_t n)
{
    unsigned char head[8], crc[4];
    put_be32(head, (uint32_t)n);
    memcpy(head + 4, type, 4);
    uLong c = crc32(0L, head + 4, 4);
    if (n) c = crc32(c, data, (uInt)n);
    put_be32(crc, (uint32_t)c);
    if (fwrite(head, 1, 8, fw->f) != 8 || (n && fwrite(data, 1, n, fw->f) != n) ||
        fwrite(crc, 1, 4, fw->f) != 4)
        fw->failed = 1;
}

static void flat_byte(flat_writer *fw, unsigned char b)
{
    fw->out[fw->used++] = b;
    if (fw->used == sizeof fw->out) {
        flat_chunk(fw, "IDAT", fw->out, fw->used);
        fw->used = 0;
    }
}

/* Append n bits (n <= 32) of v, LSB first. */
static inline void flat_bits(flat_writer *fw, uint32_t v, int n)
{
    fw->bits |= (uint64_t)v << fw->nbits;
    fw->nbits += n;
    while (fw->nbits >= 8) {
        flat_byte(fw, (unsigned char)fw->bits);
        fw->bits >>= 8;
        fw->nbits -= 8;
    }
}

/* The code tables: literals, and each match length with its extra bits folded in. */
static void flat_tables(flat_writer *fw)
{
    static const int base[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35,
                                 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static const int extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3,
                                  3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int b = 0; b < 256; b++) fw->lit_len[b] = (uint8_t)fixed_code(b, &fw->lit_code[b]);
    for (int k = 0; k < 29; k++) {
        int top = k == 28 ? 258 : base[k + 1] - 1;
        if (k == 27) top = 257; /* 258 has a code of its own (285) */
        uint32_t code;
        int n = fixed_code(257 + k, &code);
        for (int len = base[k]; len <= top; len++) {
            fw->len_code[len] = code | (uint32_t)(len - base[k]) << n;
            fw->len_len[len] = (uint8_t)(n + extra[k]);
        }
    }
}

/* The distance code of d (1 .. 32768) with its extra bits, bit-reversed code first. */
static int dist_code(int d, uint32_t *code)
{
    int sym = 0, ebits = 0, base = 1;
    while (1) {
        int e = sym < 4 ? 0 : (sym - 2) / 2;
        int span = 1 << e;
        if (d < base + span) {
            ebits = e;
            break;
        }
        base += span;
        sym++;
    }
    uint32_t r = 0;
    for (int i = 0; i < 5; i++) r |= (((uint32_t)sym >> i) & 1u) << (4 - i);
    *code = r | (uint32_t)(d - base) << 5;
    return 5 + ebits;
}

/* Length of the common prefix of a and b, at most max. */
static inline int common(const unsigned char *a, const unsigned char *b, int max)
{
    int n = 0;
    while (n + 8 <= max) {
        uint64_t x, y;
        memcpy(&x, a + n, 8);
        memcpy(&y, b + n, 8);
        if (x != y) return n + (__builtin_ctzll(x ^ y) >> 3); /* little-endian */
        n += 8;
    }
    while (n < max && a[n] == b[n]) n++;
    return n;
}

static int flat_encode(flat_writer *fw, const uint8_t *bgrx, int w, int h, size_t stride)
{
    const int len = 1 + 3 * w; /* a row of the stream: filter byte, RGB */
    /* the rows before and being encoded, side by side: the row above is len bytes back */
    unsigned char *rows = malloc(2 * (size_t)len + 8);
    if (!rows) return -1;
    unsigned char *prev = rows, *cur = rows + len;
    uint32_t dprev_code, d3_code, d1_code;
    const int dprev_n = dist_code(len, &dprev_code), d3_n = dist_code(3, &d3_code),
              d1_n = dist_code(1, &d1_code);
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char ihdr[13];
    put_be32(ihdr, (uint32_t)w);
    put_be32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8, ihdr[9] = 2, ihdr[10] = 0, ihdr[11] = 0, ihdr[12] = 0; /* 8-bit RGB */
    if (fwrite(sig, 1, 8, fw->f) != 8) fw->failed = 1;
    flat_chunk(fw, "IHDR", ihdr, sizeof ihdr);
    flat_byte(fw, 0x78), flat_byte(fw, 0x01); /* zlib: deflate, 32 KiB window, fastest */
    flat_bits(fw, 1u | 1u << 1, 3);          /* the last block, fixed codes */
    uLong adler = adler32(0L, Z_NULL, 0);
    for (int y = 0; y < h && !fw->failed; y++) {
        const uint8_t *src = bgrx + (size_t)y * stride;
        cur[0] = 0; /* filter: none */
        for (int x = 0; x < w; x++) {
            cur[1 + 3 * x] = src[4 * x + 2];
            cur[2 + 3 * x] = src[4 * x + 1];
            cur[3 + 3 * x] = src[4 * x];
        }
        adler = adler32(adler, cur, (uInt)len);
        for (int i = 0; i < len;) {
            int max = len - i < 258 ? len - i : 258;
            int best = 0, which = 0;
            if (y > 0) best = common(cur + i, cur + i - len, max), which = 2;
            if (i >= 3 && best < max) {
                int m = common(cur + i, cur + i - 3, max);
                if (m > best) best = m, which = 3;
            }
            if (i >= 1 && best < max) {
                int m = common(cur + i, cur + i - 1, max);
                if (m >= best) best = m, which = 1; /* as long: the shorter distance code */
            }
            if (best >= 3) {
                flat_bits(fw, fw->len_code[best], fw->len_len[best]);
                if (which == 1) flat_bits(fw, d1_code, d1_n);
                else if (which == 3) flat_bits(fw, d3_code, d3_n);
                else flat_bits(fw, dprev_code, dprev_n);
                i += best;
            } else {
                flat_bits(fw, fw->lit_code[cur[i]], fw->lit_len[cur[i]]);
                i++;
            }
        }
        memcpy(prev, cur, (size_t)len);
    }
    flat_bits(fw, 0, 7); /* end of block (256) */
    if (fw->nbits) flat_bits(fw, 0, 8 - fw->nbits);
    unsigned char a[4];
    put_be32(a, (uint32_t)adler);
    for (int k = 0; k < 4; k++) flat_byte(fw, a[k]);
    if (fw->used) flat_chunk(fw, "IDAT", fw->out, fw->used);
    flat_chunk(fw, "IEND", NULL, 0);
    free(rows);
    return fw->failed ? -1 : 0;
}

int rnd_png_write_bgrx_flat(const char *path, const uint8_t *bgrx, int w, int h, size_t stride,
                            char *err, size_t errlen)
{
    if (!path || !bgrx || w < 1 || h < 1 || w > 10000) {
        if (err) snprintf(err, errlen, "%s: bad PNG arguments", path ? path : "(null)");
        return -1;
    }
    size_t n = strlen(path) + 5;
    char *tmp = malloc(n);
    flat_writer *fw = malloc(sizeof *fw);
    if (!tmp || !fw) {
        free(tmp);
        free(fw);
        if (err) snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    snprintf(tmp, n, "%s.tmp", path);
    memset(fw, 0, offsetof(flat_writer, out));
    fw->used = 0;
    fw->failed = 0;
    flat_tables(fw);
    int rc = -1;
    fw->f = fopen(tmp, "wb");
    if (!fw->f) {
        if (err) snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
    } else {
        rc = flat_encode(fw, bgrx, w, h, stride);
        int saved = errno;
        if (fclose(fw->f) != 0 && rc == 0) rc = -1, saved = errno;
        if (rc != 0 && err) snprintf(err, errlen, "%s: %s", tmp, strerror(saved ? saved : EIO));
        if (rc == 0 && rename(tmp, path) != 0) {
            if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno));
            rc = -1;
        }
        if (rc != 0) remove(tmp);
    }
    free(tmp);
    free(fw);
    return rc;
}
