"""Deterministic result files: CSV and JSON with fixed formatting and sorted keys,
so two runs compare byte for byte."""

from __future__ import annotations

import csv
import hashlib
import json
import math
import os
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

__all__ = ["DiskFullError", "discard_partial", "raise_disk_error", "to_plain", "write_json", "read_json", "write_csv", "read_csv", "write_text", "write_bytes",
           "record_checksum", "verify_checksums", "verify_tree", "checksum_path"]


def to_plain(obj: Any) -> Any:
    """Convert numpy scalars/arrays and tuples to plain JSON types; non-finite floats to None."""
    if isinstance(obj, Mapping):
        return {str(k): to_plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return [to_plain(v) for v in obj.tolist()]
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer, int)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        return x if math.isfinite(x) else None
    if isinstance(obj, complex):
        return [to_plain(obj.real), to_plain(obj.imag)]
    return obj


def checksum_path(path: str | Path) -> Path:
    """Where the checksum of a result file is recorded: a hidden sidecar beside it."""
    path = Path(path)
    return path.with_name(f".{path.name}.sha256")


def record_checksum(path: str | Path, data: bytes | None = None) -> None:
    """Record the SHA-256 of a result file its producer has just written."""
    path = Path(path)
    digest = hashlib.sha256(path.read_bytes() if data is None else data).hexdigest()
    side = checksum_path(path)
    tmp = side.with_name(side.name + ".tmp")
    tmp.write_text(digest + "\n")
    os.replace(tmp, side)


def verify_checksums(paths: Iterable[str | Path]) -> None:
    """Compare each file with the checksum its producer recorded; a file changed since (even
    with its modification time kept) is an error naming it. Files without a record pass."""
    from .intermediates import IntermediateError

    for p in map(Path, paths):
        side = checksum_path(p)
        if not side.exists() or not p.is_file():
            continue
        if hashlib.sha256(p.read_bytes()).hexdigest() != side.read_text().strip():
            raise IntermediateError(p, "was changed after its stage wrote it (its checksum differs); "
                                       "delete it to have it recomputed")


def verify_tree(root: str | Path) -> None:
    """:func:`verify_checksums` for every result file under ``root`` that has a record."""
    root = Path(root)
    if root.is_dir():
        verify_checksums(side.with_name(side.name[1:-len(".sha256")]) for side in sorted(root.rglob(".*.sha256")))


def write_bytes(data: bytes, path: str | Path) -> None:
    """Write bytes atomically: to a temporary name, then renamed, so no reader sees half a file;
    the checksum is recorded first, so that a file and its record never disagree unnoticed."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        tmp.write_bytes(data)
        record_checksum(path, data)
        os.replace(tmp, path)
    except OSError as exc:
        discard_partial(tmp, checksum_path(path).with_name(checksum_path(path).name + ".tmp"))
        raise_disk_error(exc, path)


def discard_partial(*paths: str | Path) -> None:
    """Remove what a failed write left (a temporary file, maybe empty), quietly."""
    for p in paths:
        try:
            Path(p).unlink(missing_ok=True)
        except OSError:
            pass


def raise_disk_error(exc: OSError, path: str | Path) -> None:
    """Re-raise a failed write; a full disk as one line naming the file and the free space."""
    import errno
    import shutil

    if exc.errno == errno.ENOSPC:
        free = shutil.disk_usage(Path(path).parent).free / 1e6
        raise DiskFullError(f"disk full: {path} cannot be written ({free:.0f} MB free); free some space and run "
                            "again: finished results are kept") from None
    raise exc


class DiskFullError(OSError):
    """A result could not be written for want of space; the message is one line naming it."""


def write_text(text: str, path: str | Path) -> None:
    """Write UTF-8 text atomically (see :func:`write_bytes`)."""
    write_bytes(text.encode("utf-8"), path)



def write_json(obj: Any, path: str | Path) -> None:
    """Write JSON with sorted keys and a trailing newline."""
    write_text(json.dumps(to_plain(obj), indent=1, sort_keys=True) + "\n", path)


def read_json(path: str | Path) -> Any:
    """Read a JSON file; an empty or truncated one is an error naming it."""
    from .intermediates import IntermediateError

    text = Path(path).read_text()
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise IntermediateError(path, "is empty" if not text.strip() else
                                f"is not valid JSON at line {exc.lineno} (truncated?)") from None


def _cell(v: Any) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return repr(float(v)) if math.isfinite(v) else ""
    return "" if v is None else str(v)


def read_csv(path: str | Path) -> list[dict[str, str]]:
    """Rows of a CSV file as dicts of text; an empty file, or a row longer than the header, is
    an error naming the file (kinds with known columns: :func:`cutterdyn.intermediates.read_table`)."""
    from .intermediates import IntermediateError

    text = Path(path).read_text()
    if not text.strip():
        raise IntermediateError(path, "is empty (a table always has its header)")
    import io

    rows = list(csv.DictReader(io.StringIO(text, newline="")))
    for i, r in enumerate(rows, start=2):
        if None in r:
            raise IntermediateError(path, f"line {i} has more cells than the header")
    return rows


def write_csv(rows: Iterable[Mapping[str, Any]], columns: Sequence[str], path: str | Path) -> None:
    """Write rows (dicts) as CSV with the given columns; floats in shortest round-trip form."""
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in columns])
    write_text(buf.getvalue(), path)
