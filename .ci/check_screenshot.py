#!/usr/bin/env python3
"""Checks that a window screenshot is not blank: a PNG of plausible size whose
pixels take many distinct colours, with no single colour covering almost all of it.

    python3 .ci/check_screenshot.py window.png
    python3 .ci/check_screenshot.py window.png 960x600    (and of this size)
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width, height, depth, ctype = 8, b"", 0, 0, 0, 0
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    if depth != 8 or ctype not in (2, 6):
        raise SystemExit(f"{path}: expected 8-bit RGB or RGBA, got depth {depth} type {ctype}")
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def main():
    path = sys.argv[1]
    w, h, bpp, rows = read_png(path)
    counts = {}
    for row in rows[:: max(1, h // 200)]:
        for x in range(0, w * bpp, bpp * max(1, w // 300)):
            px = row[x : x + 3]
            counts[px] = counts.get(px, 0) + 1
    total = sum(counts.values())
    top = max(counts.values()) / total
    print(f"{path}: {w}x{h}, {len(counts)} distinct colours in a sample of {total}, the commonest covers {top:.0%}")
    if w < 320 or h < 200 or len(counts) < 50 or top > 0.9:
        raise SystemExit(f"{path}: looks blank")
    if len(sys.argv) > 2 and f"{w}x{h}" != sys.argv[2]:
        raise SystemExit(f"{path}: {w}x{h}, expected {sys.argv[2]}")


main()
