#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Compares two renders of the hand loosely (two GL drivers never agree to
# the bit): prints how many pixels are within 8 levels a channel of the
# other image's, and how many show skin (red above blue: the background is
# grey-blue) in each; fails when the sizes differ, fewer than 95 % of the
# pixels agree or either image shows no hand. Plain PNG (8-bit RGB or RGBA,
# not interlaced) as dactyl writes it; nothing beyond Python's library.
#   python3 scripts/windows/compare_png.py linux.png windows.png
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    at, idat, width, height, channels = 8, b"", 0, 0, 0
    while at < len(data):
        (length,) = struct.unpack(">I", data[at : at + 4])
        kind = data[at + 4 : at + 8]
        body = data[at + 8 : at + 8 + length]
        at += 12 + length
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                raise SystemExit(f"{path}: only 8-bit RGB or RGBA, not interlaced")
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    pixels = [tuple(r[x * channels : x * channels + 3]) for r in rows for x in range(width)]
    return width, height, pixels


def main():
    w1, h1, p1 = read_png(sys.argv[1])
    w2, h2, p2 = read_png(sys.argv[2])
    if (w1, h1) != (w2, h2):
        print(f"compare_png: sizes differ: {w1}x{h1} and {w2}x{h2}")
        return 1
    close = sum(1 for a, b in zip(p1, p2) if max(abs(x - y) for x, y in zip(a, b)) <= 8)
    skin1 = sum(1 for r, g, b in p1 if r > b + 20)
    skin2 = sum(1 for r, g, b in p2 if r > b + 20)
    share = close / len(p1)
    print(
        f"compare_png: {close} of {len(p1)} pixels ({100 * share:.1f} %) within 8 levels; "
        f"hand pixels {skin1} (first) and {skin2} (second)"
    )
    return 0 if share >= 0.95 and skin1 > 0 and skin2 > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
