#!/usr/bin/env python3
"""Draws kosei's window icon, assets/icons/kosei.png: two stick figures dancing, in the viewer's
first two performer colours (amber and sky blue, app/editor/performers.cpp) on a dark rounded
square. Standard library only (zlib for the PNG); the output is deterministic, so re-running it
reproduces the committed file byte for byte.

    python3 scripts/make_icon.py [OUTPUT] [SIZE]   (defaults: assets/icons/kosei.png, 64)
"""
import math
import os
import struct
import sys
import zlib

BACKGROUND = (0.075, 0.080, 0.095)  # the panels' background (app/ui/ui.cpp)
AMBER = (0.96, 0.62, 0.28)
SKY = (0.30, 0.76, 0.88)

# Figures in a unit square (x right, y down): (x0, y0, x1, y1) bones and a head (x, y, r).
# The amber dancer reaches up with one arm and steps out; the blue one mirrors it lower.
AMBER_BONES = [
    (0.36, 0.34, 0.33, 0.58),  # spine
    (0.36, 0.38, 0.20, 0.20),  # raised arm
    (0.36, 0.38, 0.52, 0.46),  # arm out
    (0.33, 0.58, 0.22, 0.84),  # leg stepping out
    (0.33, 0.58, 0.40, 0.84),  # standing leg
]
AMBER_HEAD = (0.375, 0.245, 0.065)
SKY_BONES = [
    (0.65, 0.40, 0.68, 0.62),  # spine
    (0.65, 0.44, 0.82, 0.30),  # raised arm
    (0.65, 0.44, 0.50, 0.54),  # arm across
    (0.68, 0.62, 0.60, 0.85),  # standing leg
    (0.68, 0.62, 0.81, 0.80),  # leg out
]
SKY_HEAD = (0.64, 0.31, 0.06)
BONE_RADIUS = 0.038
CORNER = 0.18  # corner radius of the background square
SUPERSAMPLE = 4


def segment_distance(px, py, x0, y0, x1, y1):
    dx, dy = x1 - x0, y1 - y0
    t = max(0.0, min(1.0, ((px - x0) * dx + (py - y0) * dy) / (dx * dx + dy * dy)))
    return math.hypot(px - (x0 + t * dx), py - (y0 + t * dy))


def inside_rounded_square(x, y):
    cx = min(max(x, CORNER), 1.0 - CORNER)
    cy = min(max(y, CORNER), 1.0 - CORNER)
    return math.hypot(x - cx, y - cy) <= CORNER


def on_figure(x, y, bones, head):
    hx, hy, hr = head
    if math.hypot(x - hx, y - hy) <= hr:
        return True
    return any(segment_distance(x, y, *b) <= BONE_RADIUS for b in bones)


def sample(x, y):
    """RGBA (0..1) of one point of the icon."""
    if not inside_rounded_square(x, y):
        return (0.0, 0.0, 0.0, 0.0)
    if on_figure(x, y, AMBER_BONES, AMBER_HEAD):
        return AMBER + (1.0,)
    if on_figure(x, y, SKY_BONES, SKY_HEAD):
        return SKY + (1.0,)
    return BACKGROUND + (1.0,)


def render(size):
    rows = []
    n = SUPERSAMPLE
    for j in range(size):
        row = bytearray([0])  # PNG filter type 0 (none)
        for i in range(size):
            acc = [0.0, 0.0, 0.0, 0.0]
            for sj in range(n):
                for si in range(n):
                    r, g, b, a = sample((i + (si + 0.5) / n) / size, (j + (sj + 0.5) / n) / size)
                    acc[0] += r * a
                    acc[1] += g * a
                    acc[2] += b * a
                    acc[3] += a
            alpha = acc[3] / (n * n)
            colour = [c / acc[3] if acc[3] > 0 else 0.0 for c in acc[:3]]
            row += bytes(round(255 * v) for v in colour + [alpha])
        rows.append(bytes(row))
    return b"".join(rows)


def png(size, pixels):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)  # 8-bit RGBA
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(pixels, 9)) + chunk(b"IEND", b""))


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "assets", "icons", "kosei.png")
    size = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    with open(out, "wb") as f:
        f.write(png(size, render(size)))
    print("wrote", out)


if __name__ == "__main__":
    main()
