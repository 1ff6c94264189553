#!/usr/bin/env python3
"""A camera's depth image (rover_sim --sensors-out: NNNNNN_depth.png, 16-bit grey, millimetres, 0 = no
return) in false colour, with the Python standard library only.

usage: depth_colour.py DEPTH.png OUT.png [--max METRES]

Colour follows the logarithm of the depth: the nearest return is red, then yellow, green and cyan, to blue
at --max (default: the farthest return); no return is black. docs/simulator.md, Sensors.
"""
import math
import struct
import sys
import zlib


def read_grey16(path):
    """(width, height, rows of millimetre values) of a non-interlaced 16-bit grey PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + ": not a PNG file")
    at, idat, width, height = 8, b"", 0, 0
    while at < len(data):
        n, kind = struct.unpack_from(">I4s", data, at)
        body = data[at + 8:at + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if (depth, colour, interlace) != (16, 0, 0):
                raise ValueError(path + ": not a 16-bit grey, non-interlaced PNG")
        elif kind == b"IDAT":
            idat += body
        at += 12 + n
    raw, stride, bpp = zlib.decompress(idat), 2 * width, 2
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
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
        rows.append(struct.unpack(">%dH" % width, bytes(line)))
        prev = line
    return width, height, rows


def colour(t):
    """RGB of t in [0, 1]: red, yellow, green, cyan, blue."""
    stops = [(255, 40, 20), (250, 220, 30), (40, 200, 60), (30, 190, 220), (40, 60, 230)]
    x = min(max(t, 0.0), 1.0) * (len(stops) - 1)
    i = min(int(x), len(stops) - 2)
    f = x - i
    return bytes(round(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])) for k in range(3))


def write_rgb(path, width, height, pixels):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\x00" + pixels[y * width * 3:(y + 1) * width * 3] for y in range(height))
    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                  chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main(argv):
    if len(argv) not in (3, 5) or (len(argv) == 5 and argv[3] != "--max"):
        sys.exit(__doc__.strip().splitlines()[3])
    width, height, rows = read_grey16(argv[1])
    returns = [mm for row in rows for mm in row if mm]
    if not returns:
        returns = [1]
    near, far = min(returns), (float(argv[4]) * 1000.0 if len(argv) == 5 else max(returns))
    span = math.log(far / near) if far > near else 1.0
    pixels = b"".join(colour(math.log(mm / near) / span) if mm else b"\x00\x00\x00" for row in rows for mm in row)
    write_rgb(argv[2], width, height, pixels)


if __name__ == "__main__":
    main(sys.argv)
