"""AUTO-07p's output file fort.7, parsed: one row per point (branch, point, type code, label,
the numbers named by the header above it; AUTO's manual, "Output files").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

__all__ = ["AUTO_TYPES", "AutoPoint", "AutoBranch", "parse_fort7"]


#: AUTO's type codes in fort.7 (its manual), by our special-point names.
AUTO_TYPES = {1: "BP", 2: "LP", 3: "HB", 5: "LPC", 6: "BPC", 7: "PD", 8: "NS", 9: "END", -4: "UZ", 4: "UZ"}


@dataclass
class AutoPoint:
    """One row of fort.7: its numbers by the column names of the header above it."""

    branch: int
    point: int
    type: int
    label: int
    values: dict
    stable: bool

    @property
    def R(self) -> float:
        return self.values["PAR(1)"]

    @property
    def amplitude(self) -> float:
        """Half the peak-to-peak of the measured state (PVLS's PAR(20) - PAR(21)); 0 on an equilibrium."""
        return 0.5 * (self.values["PAR(20)"] - self.values["PAR(21)"])

    @property
    def period(self) -> float:
        return self.values.get("PERIOD", float("nan"))

    def state(self) -> dict[int, float]:
        """The state components fort.7 prints for an equilibrium, by 0-based index (AUTO
        prints only the first few)."""
        return {int(k[2:-1]) - 1: v for k, v in self.values.items() if k.startswith("U(")}

    def at_state(self, x: Mapping[int, float], rel: float = 1e-3) -> bool:
        """Whether each state component fort.7 prints lies within ``rel`` of ``x``'s (by
        0-based index; relative, with 1 as the floor of the scale)."""
        return all(abs(v - x[i]) <= rel * (1.0 + abs(x[i])) for i, v in self.state().items() if i in x)


@dataclass
class AutoBranch:
    """The rows of one AUTO run."""

    points: list[AutoPoint] = field(default_factory=list)

    def special(self) -> list[AutoPoint]:
        return [p for p in self.points if p.type in AUTO_TYPES]


def parse_fort7(text: str) -> AutoBranch:
    """Parse fort.7: each data row (BR != 0) as BR, PT, TY, LAB and its numbers, named by the
    last header row (``0 PT TY LAB PAR(1) L2-NORM ...``; AUTO prints only the first few
    state columns, so the names are read, not assumed). A negative PT marks a stable solution."""
    out = AutoBranch()
    names: list[str] = []
    for line in text.splitlines():
        f = line.split()
        if not f:
            continue
        if f[0] == "0":
            if len(f) > 4 and f[1:4] == ["PT", "TY", "LAB"]:
                # Column names may hold one space ("MAX U(1)"): split on runs of 2+ spaces.
                import re

                names = re.split(r"\s{2,}", line.split("LAB", 1)[1].strip())
            continue
        try:
            br, pt, ty, lab = (int(v) for v in f[:4])
            vals = [float(v.replace("D", "E")) for v in f[4:]]
        except ValueError as e:
            raise ValueError(f"fort.7: unreadable row {line!r}") from e
        if not names or len(vals) != len(names):
            raise ValueError(f"fort.7: row with {len(vals)} numbers under a header of {len(names)}: {line!r}")
        out.points.append(AutoPoint(br, abs(pt), ty, lab, dict(zip(names, vals)), pt < 0))
    return out


def _same_point(a: AutoPoint, b: AutoPoint) -> bool:
    """Whether two special points are one point found on two runs: R within 1e-4 and every
    printed state component within 1e-3, relative. AUTO locates a point to EPSS (1e-8 on
    equilibria, 1e-6 on cycles) in its own step measure; one Hopf point met on two runs
    differed by up to 5e-6 in R at 1e-6."""
    return abs(a.R - b.R) <= 1e-4 * abs(b.R) and a.at_state(b.state())
