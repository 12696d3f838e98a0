"""Read the board's record stream from a serial line: messages (docs/record-layout.md) one after another,
each decoded with golden's stream decoder (golden.locate.records.unpack).

    python -m sim.boards.listen --port /dev/ttyUSB0 [--baud 115200] [--frames N] [--records OUT.bin]

prints one JSON line per frame (header fields and the records' bounding boxes). `MessageSplitter` is the
byte-stream splitter the board simulation (sim/boards/tb_ulx3s.py) uses as well: it finds the header magic,
takes as many bytes as the header announces, and resynchronises byte by byte after a damaged message (a
serial line can start in the middle of one).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterator
from dataclasses import asdict

from golden.locate.records import FrameResult, S, StreamError, unpack

MAGIC = S.magic.to_bytes(4, "little")
_COUNT_OFFSET = next(f.offset for f in S.header if f.name == "record_count")


class MessageSplitter:
    """Feed bytes in any pieces; get (message bytes, FrameResult or the StreamError) per complete message."""

    def __init__(self) -> None:
        self.buf = bytearray()
        self.skipped = 0  # bytes dropped while looking for a header

    def feed(self, data: bytes) -> Iterator[tuple[bytes, FrameResult | StreamError]]:
        self.buf += data
        while True:
            i = self.buf.find(MAGIC)
            if i < 0:
                keep = len(MAGIC) - 1
                self.skipped += max(0, len(self.buf) - keep)
                del self.buf[:max(0, len(self.buf) - keep)]
                return
            self.skipped += i
            del self.buf[:i]
            if len(self.buf) < S.header_bytes:
                return
            count = int.from_bytes(self.buf[_COUNT_OFFSET:_COUNT_OFFSET + 2], "little")
            total = S.header_bytes + count * S.record_bytes + S.trailer_bytes
            if len(self.buf) < total:
                return
            msg = bytes(self.buf[:total])
            try:
                res: FrameResult | StreamError = unpack(msg)
            except StreamError as e:
                res = e
            if isinstance(res, StreamError):
                del self.buf[:1]  # a false or damaged header: look for the next magic
                self.skipped += 1
            else:
                del self.buf[:total]
            yield msg, res


def summary(res: FrameResult) -> dict[str, object]:
    h = asdict(res.header)
    h["records"] = [{"bbox": [r.x0, r.y0, r.x1, r.y1], "area": r.area, "edge_count": r.edge_count,
                     "white": r.white_count, "yellow": r.yellow_count, "blue": r.blue_count}
                    for r in res.records]
    return h


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sim.boards.listen", description=__doc__.split("\n\n")[0])
    ap.add_argument("--port", required=True, help="serial device or pyserial URL (/dev/ttyUSB0, socket://...)")
    ap.add_argument("--baud", type=int, default=115200, help="baud rate (ulx3s_top: 25 MHz / CLKS_PER_BIT)")
    ap.add_argument("--frames", type=int, default=0, help="stop after this many frames (0: run until ^C)")
    ap.add_argument("--records", help="also append every good message's bytes to this file")
    args = ap.parse_args(argv)
    import serial

    try:
        port = serial.serial_for_url(args.port, baudrate=args.baud, timeout=0.5)
    except (serial.SerialException, ValueError) as e:
        print(f"listen: error: cannot open {args.port}: {e}", file=sys.stderr)
        return 2
    out = open(args.records, "ab") if args.records else None  # closed in the finally below
    split, n = MessageSplitter(), 0
    try:
        while not args.frames or n < args.frames:
            try:
                data = port.read(4096)
            except serial.SerialException:
                break
            for msg, res in split.feed(data):
                if isinstance(res, StreamError):
                    print(json.dumps({"error": str(res)}), flush=True)
                    continue
                n += 1
                if out:
                    out.write(msg)
                print(json.dumps(summary(res)), flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        port.close()
        if out:
            out.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
