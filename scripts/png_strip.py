#!/usr/bin/env python3
"""Joins 8-bit grayscale PNGs side by side into one labelled contact strip.

    png_strip.py -o STRIP.png TILE.png[=LABEL] TILE.png[=LABEL] ...

Only the Python 3 standard library is used (zlib + struct). The tiles must be
8-bit grayscale (colour type 0), non-interlaced PNGs, which is what
`suiboku-cli lines` and `suiboku-cli render` write; they must all have the
same height. Each tile gets its LABEL written above it in a small built-in
5x7 bitmap font (upper case letters, digits and a little punctuation; other
characters are drawn as blanks), so no font library is needed. The tiles are
separated by a thin grey gap, and the result is written as an 8-bit grayscale
PNG.
"""

import argparse
import struct
import sys
import zlib

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# 5x7 glyphs, one string of 5 characters per row, '#' = ink.
FONT = {
    "A": [".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"],
    "B": ["####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."],
    "C": [".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."],
    "D": ["###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###.."],
    "E": ["#####", "#....", "#....", "####.", "#....", "#....", "#####"],
    "F": ["#####", "#....", "#....", "####.", "#....", "#....", "#...."],
    "G": [".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"],
    "H": ["#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"],
    "I": [".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."],
    "J": ["..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."],
    "K": ["#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"],
    "L": ["#....", "#....", "#....", "#....", "#....", "#....", "#####"],
    "M": ["#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"],
    "N": ["#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"],
    "O": [".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."],
    "P": ["####.", "#...#", "#...#", "####.", "#....", "#....", "#...."],
    "Q": [".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"],
    "R": ["####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"],
    "S": [".####", "#....", "#....", ".###.", "....#", "....#", "####."],
    "T": ["#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."],
    "U": ["#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."],
    "V": ["#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."],
    "W": ["#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."],
    "X": ["#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"],
    "Y": ["#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."],
    "Z": ["#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"],
    "0": [".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."],
    "1": ["..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."],
    "2": [".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"],
    "3": ["#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."],
    "4": ["...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."],
    "5": ["#####", "#....", "####.", "....#", "....#", "#...#", ".###."],
    "6": ["..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."],
    "7": ["#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."],
    "8": [".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."],
    "9": [".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."],
    " ": ["....."] * 7,
    "-": [".....", ".....", ".....", "#####", ".....", ".....", "....."],
    "+": [".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."],
    "=": [".....", ".....", "#####", ".....", "#####", ".....", "....."],
    ".": [".....", ".....", ".....", ".....", ".....", ".##..", ".##.."],
    ",": [".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."],
    ":": [".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."],
    "/": [".....", "....#", "...#.", "..#..", ".#...", "#....", "....."],
    "(": ["...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."],
    ")": [".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."],
}
GLYPH_W, GLYPH_H = 5, 7


class PngError(Exception):
    pass


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def read_gray_png(path):
    """Returns (width, height, rows) with rows a list of bytearrays."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != PNG_SIGNATURE:
        raise PngError(f"{path}: not a PNG file")
    pos, header, idat = 8, None, []
    while pos + 8 <= len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise PngError(f"{path}: no IHDR chunk")
    width, height, depth, colour, _compression, _filter, interlace = header
    if depth != 8 or colour != 0 or interlace != 0:
        raise PngError(f"{path}: only 8-bit grayscale non-interlaced PNGs are supported "
                       f"(got bit depth {depth}, colour type {colour}, interlace {interlace})")
    raw = zlib.decompress(b"".join(idat))
    stride = width
    if len(raw) != height * (stride + 1):
        raise PngError(f"{path}: image data has {len(raw)} bytes, expected {height * (stride + 1)}")
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        ftype = raw[start]
        line = bytearray(raw[start + 1:start + 1 + stride])
        if ftype == 1:
            for x in range(1, stride):
                line[x] = (line[x] + line[x - 1]) & 0xFF
        elif ftype == 2:
            for x in range(stride):
                line[x] = (line[x] + prev[x]) & 0xFF
        elif ftype == 3:
            for x in range(stride):
                left = line[x - 1] if x else 0
                line[x] = (line[x] + ((left + prev[x]) >> 1)) & 0xFF
        elif ftype == 4:
            for x in range(stride):
                left = line[x - 1] if x else 0
                upleft = prev[x - 1] if x else 0
                line[x] = (line[x] + _paeth(left, prev[x], upleft)) & 0xFF
        elif ftype != 0:
            raise PngError(f"{path}: bad filter type {ftype} in row {y}")
        rows.append(line)
        prev = line
    return width, height, rows


def _chunk(kind, body):
    return (struct.pack(">I", len(body)) + kind + body
            + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))


def write_gray_png(path, width, rows):
    # Filter "Up" (2) for every row: cheap and compresses line drawings and
    # smooth shading well.
    out, prev = bytearray(), bytearray(width)
    for row in rows:
        out.append(2)
        out += bytes((row[x] - prev[x]) & 0xFF for x in range(width))
        prev = row
    ihdr = struct.pack(">IIBBBBB", width, len(rows), 8, 0, 0, 0, 0)
    png = (PNG_SIGNATURE + _chunk(b"IHDR", ihdr)
           + _chunk(b"IDAT", zlib.compress(bytes(out), 9)) + _chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def text_width(text, scale):
    return len(text) * (GLYPH_W + 1) * scale - scale if text else 0


def draw_text(rows, x0, y0, text, scale, ink=0):
    for i, ch in enumerate(text.upper()):
        glyph = FONT.get(ch, FONT[" "])
        gx = x0 + i * (GLYPH_W + 1) * scale
        for gy, bits in enumerate(glyph):
            for gxx, bit in enumerate(bits):
                if bit != "#":
                    continue
                for dy in range(scale):
                    y = y0 + gy * scale + dy
                    if not 0 <= y < len(rows):
                        continue
                    row = rows[y]
                    for dx in range(scale):
                        x = gx + gxx * scale + dx
                        if 0 <= x < len(row):
                            row[x] = ink


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tiles", nargs="+", metavar="TILE.png[=LABEL]")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--gap", type=int, default=6, help="grey gap between tiles, pixels")
    ap.add_argument("--scale", type=int, default=3, help="label font scale (5x7 glyphs)")
    args = ap.parse_args(argv)

    tiles = []
    for spec in args.tiles:
        path, _, label = spec.partition("=")
        tiles.append((read_gray_png(path), label, path))
    height = tiles[0][0][1]
    for (w, h, _), _, path in tiles:
        if h != height:
            raise PngError(f"{path}: height {h} differs from the first tile's {height}")

    gap, scale = args.gap, args.scale
    band = (GLYPH_H + 6) * scale if any(label for _, label, _ in tiles) else 0
    width = sum(w for (w, _, _), _, _ in tiles) + gap * (len(tiles) - 1)
    white, grey = 255, 160
    rows = [bytearray([white]) * width for _ in range(band + height)]

    x = 0
    for n, ((w, h, trows), label, _) in enumerate(tiles):
        if n:
            for row in rows:
                row[x:x + gap] = bytes([grey]) * gap
            x += gap
        for y in range(h):
            rows[band + y][x:x + w] = trows[y]
        if label:
            tw = text_width(label, scale)
            draw_text(rows, x + max(0, (w - tw) // 2), 3 * scale, label, scale)
        x += w

    write_gray_png(args.output, width, rows)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (PngError, OSError, zlib.error) as e:
        print(f"png_strip.py: {e}", file=sys.stderr)
        sys.exit(1)
