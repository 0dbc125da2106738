#!/usr/bin/env python3
"""What each column of a series file costs (issue 17 "output that costs little"), not in CI.

usage: series-columns.py SERIES_FILE [SERIES_FILE ...]   (series_<controller>.csv or .csv.gz,
       or reference.csv[.gz]: any snarc CSV)

Per column: characters per row (with its comma), the gzip bytes of the column alone, and its
share of the file: the gzip size of the whole file minus that of the file without the column
(zlib level 1, as snarc writes). Then the whole file at zlib levels 1..9 and strategies
(bytes, seconds of this Python's zlib): the measurement behind the level snarc uses.
"""
import gzip
import sys
import time
import zlib


def gz_size(data, level=1, strategy=zlib.Z_DEFAULT_STRATEGY, mem=8):
    """Bytes and seconds of data compressed to gzip."""
    t = time.process_time()
    c = zlib.compressobj(level, zlib.DEFLATED, 31, mem, strategy)
    n = len(c.compress(data)) + len(c.flush())
    return n, time.process_time() - t


def main():
    for path in sys.argv[1:]:
        raw = gzip.open(path, "rb").read() if path.endswith(".gz") else open(path, "rb").read()
        lines = raw.split(b"\n")
        if lines and lines[-1] == b"":
            lines.pop()
        head, rows = lines[0].split(b","), [line.split(b",") for line in lines[1:]]
        total, _ = gz_size(raw)
        print(f"{path}: {len(rows)} rows, {len(raw) / 1e6:.2f} MB csv, {total / 1e6:.2f} MB gzip level 1 "
              f"({total / len(rows):.1f} bytes per row)\n")
        print("| column | chars per row | gzip alone, bytes per row | share of the file, bytes per row | share % |")
        print("|---|---:|---:|---:|---:|")
        for c, name in enumerate(head):
            alone = b"\n".join(r[c] for r in rows)
            without = b"\n".join(b",".join(r[:c] + r[c + 1:]) for r in rows)
            a, _ = gz_size(alone)
            w, _ = gz_size(without)
            print(f"| {name.decode()} | {(len(alone) + len(rows)) / len(rows):.1f} | {a / len(rows):.1f} | "
                  f"{(total - w) / len(rows):.1f} | {100 * (total - w) / total:.1f} |")
        print("\n| zlib setting | MB | ratio | CPU s |")
        print("|---|---:|---:|---:|")
        settings = [(f"level {lv}", lv, zlib.Z_DEFAULT_STRATEGY, 8) for lv in range(1, 10)]
        settings += [("level 1, memLevel 9", 1, zlib.Z_DEFAULT_STRATEGY, 9), ("level 6, filtered", 6, zlib.Z_FILTERED, 8),
                     ("level 1, RLE", 1, zlib.Z_RLE, 8), ("Huffman only", 1, zlib.Z_HUFFMAN_ONLY, 8)]
        for label, lv, st, mem in settings:
            n, s = gz_size(raw, lv, st, mem)
            print(f"| {label} | {n / 1e6:.2f} | {len(raw) / n:.2f} | {s:.2f} |")
        print()


if __name__ == "__main__":
    main()
