"""Result files as the report embeds them."""

from __future__ import annotations

import base64
from pathlib import Path

__all__ = ["embed_png", "figure"]


def embed_png(path: str | Path) -> str:
    """A PNG as a ``data:`` URI, so the HTML opens from disk with no other file."""
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def figure(path: str | Path, alt: str) -> dict:
    """An embedded figure (``src``, ``alt``, ``file``); the file must exist."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"report: figure {path} is missing (did its rule run?)")
    return {"src": embed_png(path), "alt": alt, "file": str(path)}
