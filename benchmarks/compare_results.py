"""Compare two results/ trees, as every speed-up and refactor must: before and after.

Prints, for every CSV and JSON result (benchmarks and the report aside): identical, or the
largest relative difference of its numbers, or what differs in its structure; then every
figure (PNG, SVG) that is not byte-identical; then whether the claims' verdicts are
identical. Exits 1 if a verdict, a file's presence or a file's structure differs, a number
moves by more than --rtol (default 1e-9, relative to max(1, |value|)), or a figure differs.

    python benchmarks/compare_results.py BEFORE/results AFTER/results [--rtol 1e-9]
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

_SKIP = ("benchmarks/", "report/")
_TABLES = (".csv", ".json")
_FIGURES = (".png", ".svg")


def _files(root: Path, suffixes: tuple[str, ...] = _TABLES) -> dict[str, Path]:
    return {p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*"))
            if p.is_file() and p.suffix in suffixes and not p.relative_to(root).as_posix().startswith(_SKIP)}


def _leaves(obj, path=""):
    """(path, value) of every leaf of parsed JSON or CSV rows."""
    if isinstance(obj, dict):
        for k in sorted(obj):
            yield from _leaves(obj[k], f"{path}/{k}")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _leaves(v, f"{path}[{i}]")
    else:
        yield path, obj


def _number(v):
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def _parse(p: Path):
    if p.suffix == ".json":
        return json.loads(p.read_text())
    return list(csv.DictReader(p.open(newline="")))


def compare(a: Path, b: Path) -> tuple[float, list[str]]:
    """The largest relative number difference and the structural differences of two files."""
    la, lb = list(_leaves(_parse(a))), list(_leaves(_parse(b)))
    if [k for k, _ in la] != [k for k, _ in lb]:
        return math.inf, ["different keys, rows or columns"]
    worst, other = 0.0, []
    for (k, x), (_, y) in zip(la, lb):
        if x == y:
            continue
        nx, ny = _number(x), _number(y)
        if nx is None or ny is None or math.isnan(nx) != math.isnan(ny):
            other.append(f"{k}: {x!r} -> {y!r}")
        elif not (math.isnan(nx) and math.isnan(ny)):
            worst = max(worst, abs(nx - ny) / max(1.0, abs(nx)))
    return worst, other


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before", type=Path)
    ap.add_argument("after", type=Path)
    ap.add_argument("--rtol", type=float, default=1e-9)
    args = ap.parse_args(argv)
    fa, fb = _files(args.before), _files(args.after)
    bad = 0
    for name in sorted(set(fa) | set(fb)):
        if name not in fa or name not in fb:
            print(f"only in {'after' if name in fb else 'before'}: {name}")
            bad += 1
            continue
        if fa[name].read_bytes() == fb[name].read_bytes():
            continue
        worst, other = compare(fa[name], fb[name])
        print(f"{name}: largest relative difference {worst:.3g}" + (f"; {len(other)} other: {other[:3]}" if other else ""))
        bad += bool(other) or worst > args.rtol
    same = len([n for n in fa if n in fb and fa[n].read_bytes() == fb[n].read_bytes()])
    print(f"{same} of {len(set(fa) | set(fb))} files byte-identical")
    ga, gb = _files(args.before, _FIGURES), _files(args.after, _FIGURES)
    differ = sorted(n for n in set(ga) | set(gb) if n not in ga or n not in gb or ga[n].read_bytes() != gb[n].read_bytes())
    for name in differ:
        print(f"figure differs: {name}" if name in ga and name in gb else
              f"figure only in {'after' if name in gb else 'before'}: {name}")
    print(f"{len(set(ga) | set(gb)) - len(differ)} of {len(set(ga) | set(gb))} figures byte-identical")
    bad += len(differ)
    ca, cb = args.before / "claims.csv", args.after / "claims.csv"
    if ca.exists() and cb.exists():
        va = [(r.get("scenario"), r.get("variant"), r.get("claim"), r.get("verdict")) for r in _parse(ca)]
        vb = [(r.get("scenario"), r.get("variant"), r.get("claim"), r.get("verdict")) for r in _parse(cb)]
        print("claims.csv verdicts: " + ("identical" if va == vb else "DIFFER"))
        bad += va != vb
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
