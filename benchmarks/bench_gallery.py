"""AUTO-07p's demo suite (tests/gallery/): the own engine and AUTO-07p on every demo, side by side.

For each demo: the own engine's picture (what ``cutterdyn continue`` computes) and AUTO-07p's
through cutterdyn's driver (what ``cutterdyn continue --engine auto`` computes, started from the own
engine's equilibrium branches), each compared with AUTO's reference answers on the demo's own
files (tests/gallery/reference.yaml): the reference points agreeing and missing, the points
reported that the reference lacks and no independent route confirms (spurious), the ends that
agree, and the seconds each took. A first pass over all demos, untimed, compiles every kernel and
executable; the second is timed. The last line::

    gallery: cutterdyn X s, AUTO-07p Y s, ratio Z

Usage: ``python benchmarks/bench_gallery.py [demo ...] [--details]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "gallery"))
import compare as gallery  # noqa: E402

from cutterdyn.bifurcation.auto.fortran import auto_available  # noqa: E402


def _counts(c) -> str:
    ends = sum(1 for e in c.ends if e[-1])
    return (f"{len(c.agree):3d} agree {len(c.missing):2d} missing {len(c.extra):2d} spurious "
            f"{ends}/{len(c.ends)} ends")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("demos", nargs="*", default=list(gallery.DEMOS))
    parser.add_argument("--details", action="store_true", help="list each missing and spurious point")
    args = parser.parse_args(argv)
    reason = auto_available()
    ref = gallery.reference()
    for name in args.demos:  # compile every kernel and AUTO executable before timing
        gallery.picture(name)
        if not reason:
            gallery.auto_picture(name)[1]()
    print(f"{'demo':5s} | {'cutterdyn':45s} | {'AUTO-07p (cutterdyn driver)':37s} | seconds: own  AUTO")
    total_own = total_auto = 0.0
    notes = []
    for name in args.demos:
        t = time.perf_counter()
        pic = gallery.picture(name)
        t_own = time.perf_counter() - t
        own = gallery.compare(name, pic, ref[name], gallery.shooting_verifier(name))
        total_own += t_own
        line = f"{name:5s} | {_counts(own)} {len(own.incomplete)} incomplete | "
        if reason:
            line += f"{'not run':37s} | {t_own:9.2f}     -"
        else:
            run = gallery.auto_picture(name)[1]
            t = time.perf_counter()
            auto = run()
            t_auto = time.perf_counter() - t
            theirs = gallery.compare_auto(name, auto, ref[name])
            total_auto += t_auto
            line += f"{_counts(theirs)} | {t_own:9.2f} {t_auto:5.2f}"
            notes += [f"  {name} AUTO-07p {kind}: {e}" for kind, es in
                      (("missing", theirs.missing), ("spurious", theirs.extra), ("failed run", auto.errors)) for e in es]
            notes += [f"  {name} AUTO-07p end: {e[1]} against {e[2]}" for e in theirs.ends if not e[-1]]
        print(line, flush=True)
        notes += [f"  {name} cutterdyn {kind}: {e}" for kind, es in
                  (("missing", own.missing), ("spurious", own.extra), ("incomplete", own.incomplete)) for e in es]
        notes += [f"  {name} cutterdyn end: {e[1]} against {e[2]}" for e in own.ends if not e[-1]]
    if args.details and notes:
        print("\n".join(notes))
    if reason:
        print(f"AUTO-07p not run: {reason}")
        print(f"gallery: cutterdyn {total_own:.2f} s, AUTO-07p not run, ratio -")
    else:
        print(f"gallery: cutterdyn {total_own:.2f} s, AUTO-07p {total_auto:.2f} s, ratio {total_own / total_auto:.2f}")


if __name__ == "__main__":
    main()
