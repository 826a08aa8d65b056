#!/usr/bin/env python3
"""ppm_to_png.py: a binary PPM (P6, maxval 255, as icet_bench --ppm writes) as an 8-bit RGB PNG,
rows in the same order, so that the project's imgdiff (PNG only) can compare IceT's picture with
delta_compose --png's. Standard library only.

    ppm_to_png.py IN.ppm OUT.png
"""
import struct
import sys
import zlib


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; '#' comments allowed between them
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while end < len(data) and not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    pos += 1  # the single whitespace byte before the pixels
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise ValueError("%s: not a binary PPM with maxval 255" % path)
    w, h = int(fields[1]), int(fields[2])
    pixels = data[pos:pos + 3 * w * h]
    if len(pixels) != 3 * w * h:
        raise ValueError("%s: %d bytes of pixels, a %d x %d picture needs %d" % (path, len(pixels), w, h, 3 * w * h))
    return w, h, pixels


def write_png(path, w, h, pixels):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    raw = b"".join(b"\0" + pixels[3 * w * y:3 * w * (y + 1)] for y in range(h))  # filter 0 on every row
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def main():
    if len(sys.argv) != 3:
        sys.stderr.write("usage: ppm_to_png.py IN.ppm OUT.png\n")
        return 2
    try:
        write_png(sys.argv[2], *read_ppm(sys.argv[1]))
    except (OSError, ValueError) as e:
        sys.stderr.write("ppm_to_png: %s\n" % e)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
