#!/usr/bin/env python3
"""Writes the seed PNGs of fuzz/corpus/bump_png (small: mostly flat images of
the bump texture's size, in each colour type and depth the loader handles).
Run again only to change the seeds; the output is committed."""
import os, struct, sys, zlib

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

def png(width, height, colour_type, depth, pixel):
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour_type]
    bytes_per_sample = depth // 8
    raw = bytearray()
    for y in range(height):
        raw.append(0)  # filter: none
        for x in range(width):
            raw += bytes(pixel(x, y, channels, bytes_per_sample))
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")

def ramp(x, y, channels, bps):
    v = (x // 64 + y // 64) * 17 % 256
    return [v] * (channels * bps)

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus", "bump_png")
seeds = {
    "grey8.png": png(1024, 512, 0, 8, ramp),
    "grey16.png": png(1024, 512, 0, 16, ramp),
    "rgb8.png": png(1024, 512, 2, 8, ramp),
    "grey_alpha8.png": png(1024, 512, 4, 8, ramp),
    "rgba16.png": png(1024, 512, 6, 16, ramp),
    "wrong_size.png": png(4, 4, 0, 8, ramp),
}
seeds["truncated.png"] = seeds["grey8.png"][:200]
for name, data in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
