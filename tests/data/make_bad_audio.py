#!/usr/bin/env python3
"""Makes the small broken audio files of tests/data (run once; the files are committed)."""
import math
import struct
import wave
from pathlib import Path

d = Path(__file__).parent
with wave.open(str(d / "mono.wav"), "wb") as w:  # one channel: vad needs one per seat
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(48000)
    w.writeframes(b"".join(struct.pack("<h", int(8000 * math.sin(2 * math.pi * 440 * i / 48000))) for i in range(24000)))
with wave.open(str(d / "empty.wav"), "wb") as w:  # a header and no samples
    w.setnchannels(2); w.setsampwidth(2); w.setframerate(48000); w.writeframes(b"")
# Two channels of 32-bit float with one NaN (WAVE_FORMAT_IEEE_FLOAT = 3).
data = b"".join(struct.pack("<ff", 0.1 * math.sin(i / 10), float("nan") if i == 1234 else 0.0) for i in range(4800))
fmt = struct.pack("<HHIIHH", 3, 2, 48000, 48000 * 8, 8, 32)
riff = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + data
(d / "nan.wav").write_bytes(b"RIFF" + struct.pack("<I", len(riff)) + riff)
(d / "truncated.flac").write_bytes(b"fLaC\x00\x00\x00\x22" + b"\x00" * 10)  # a FLAC cut inside its header
