"""Result files as the report embeds them."""

from __future__ import annotations

import base64
import struct
from pathlib import Path

__all__ = ["figure", "png_print_width"]


def png_print_width(data: bytes) -> float:
    """The width of a PNG at its own resolution [in]: pixels (IHDR) over pixels per inch (pHYs).

    Figures are drawn at their print size, so showing them at this width keeps their fonts at
    the sizes they were drawn with.
    """
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    width = struct.unpack(">I", data[16:20])[0]
    pos, ppi = 8, 96.0
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"pHYs":
            x, _, unit = struct.unpack(">IIB", data[pos + 8:pos + 17])
            if unit == 1:  # pixels per metre
                ppi = x * 0.0254
            break
        if kind == b"IDAT":
            break
        pos += 12 + length
    return width / ppi


def figure(path: str | Path, alt: str) -> dict:
    """An embedded figure: ``src`` (a ``data:`` URI, so the HTML opens from disk with no other file),
    ``alt``, ``file`` and ``width_in`` (its print width); the file must exist."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"report: figure {path} is missing (did its rule run?)")
    data = path.read_bytes()
    return {"src": "data:image/png;base64," + base64.b64encode(data).decode("ascii"), "alt": alt,
            "file": str(path), "width_in": round(png_print_width(data), 3)}
