"""Samples in chunks, each sample's verdicts, the verdict probabilities and the Sobol' indices.

The design's rows are numbered and measured in blocks of :data:`BLOCK` consecutive rows (their
Hopf points located together); chunk k of K holds blocks ``k::K``, so the union of the chunks is
the design whatever K, every row is measured beside the same rows, and the gathered file sorted
by row is byte-identical for every K. Each
sample's claims are judged by the claims' own rule (:func:`cutterdyn.claims.claims.judge_claim`);
P(reproduced) gets a Wilson 95 % interval; the first-order and total Sobol' indices of each
measure are SALib's (Saltelli's estimators, over the design's rows in order).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np

from ..claims.claims import Claim, judge_claim
from .measures import criticality_at
from .sampling import Distribution

__all__ = ["BLOCK", "UncertaintyClaim", "chunk_rows", "claim_value", "sample_verdicts", "verdict_rows", "sensitivity_rows",
           "wilson_interval", "VERDICT_COLUMNS", "SENSITIVITY_COLUMNS",
           "bistable_summary", "bistable_probability", "figure_verdict_rows", "most_sensitive"]

#: Rows measured together. A row's numbers depend on its own parameters but in rare batch effects
#: (a singular Jacobian ends a batched Newton step for the whole block); fixed blocks keep them
#: identical to the last bit whatever the chunk count.
BLOCK = 64

VERDICT_COLUMNS = ("claim", "measure", "paper_value", "tolerance", "n_samples", "n_reproduced", "p_reproduced",
                   "p_low", "p_high", "base_verdict", "flips", "note")
SENSITIVITY_COLUMNS = ("measure", "parameter", "S1", "S1_conf", "ST", "ST_conf", "n_valid", "note")


@dataclass(frozen=True)
class UncertaintyClaim:
    """A claim whose measure a sample gives: its sample column (or a criticality at Kn)."""

    claim: Claim
    column: str
    Kn: float | None = None   # a criticality claim: at this Kn


def claim_value(c: UncertaintyClaim, row: Mapping) -> dict:
    """The claim's value in one sample, as a stage reports it to :func:`judge_claim`."""
    if c.Kn is not None:
        value = criticality_at(row, c.Kn)
        return {"absent": True, "note": "no boundary Hopf point"} if value is None else {"value": value}
    x = float(row[c.column])
    return {"absent": True, "note": "no boundary Hopf point"} if not math.isfinite(x) else {"value": x}


def chunk_rows(design: np.ndarray, names: Sequence[str], chunk: int, chunks: int,
               evaluate: Callable[[Sequence[dict]], list[dict]]) -> list[dict]:
    """The rows of blocks ``chunk::chunks`` of the design, each with its inputs, the parameters
    they map to, and its measures (``evaluate``, called on one block at a time)."""
    rows = []
    for start in range(chunk * BLOCK, design.shape[0], chunks * BLOCK):
        stop = min(start + BLOCK, design.shape[0])
        inputs = [dict(zip(names, map(float, design[i]))) for i in range(start, stop)]
        rows += [{"sample": i, **x, **y} for i, x, y in zip(range(start, stop), inputs, evaluate(inputs))]
    return rows


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion k / n (95 % by default)."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    mid = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    # The interval holds p exactly (k = n gave hi = 1 - 1e-16 < p by rounding).
    return (min(p, max(0.0, mid - half)), max(p, min(1.0, mid + half)))


def sample_verdicts(claims: Sequence[UncertaintyClaim], rows: Sequence[Mapping]) -> dict[str, list[str]]:
    """Each claim's verdict in each sample, by claim id, in the rows' order."""
    return {c.claim.id: [judge_claim(c.claim, claim_value(c, r))[1] for r in rows] for c in claims}


def verdict_rows(claims: Sequence[UncertaintyClaim], rows: Sequence[Mapping], base: Mapping,
                 verdicts: Mapping[str, Sequence[str]] | None = None) -> list[dict]:
    """One row per claim: P(reproduced) over the samples with its 95 % interval, the verdict at the
    scenario's own parameters (``base``, a sample's measures there) and whether any sample flips it.
    ``verdicts``: :func:`sample_verdicts` of the rows, where the caller has them already."""
    verdicts_of = verdicts if verdicts is not None else sample_verdicts(claims, rows)
    return [_verdict_row(c.claim, c.column if c.Kn is None else f"criticality at Kn = {c.Kn:g}",
                         verdicts_of[c.claim.id], judge_claim(c.claim, claim_value(c, base))[1])
            for c in claims]


def _verdict_row(claim: Claim, measure: str, verdicts: Sequence[str], base_verdict: str, design: str = "",
                 how: str = "") -> dict:
    """One row of ``verdicts.csv``: P(reproduced) over the samples' ``verdicts``, its Wilson
    interval, and how many samples (of ``design``, said so) turn the scenario's own verdict."""
    k = sum(v == "reproduced" for v in verdicts)
    lo, hi = wilson_interval(k, len(verdicts))
    flips = sum(v != base_verdict for v in verdicts)
    return {"claim": claim.id, "measure": measure, "paper_value": claim.paper_text(),
            "tolerance": claim.tolerance_text(), "n_samples": len(verdicts), "n_reproduced": k,
            "p_reproduced": k / len(verdicts) if verdicts else None, "p_low": lo, "p_high": hi,
            "base_verdict": base_verdict, "flips": flips > 0,
            "note": f"{flips} of {len(verdicts)} samples{design} give another verdict than the scenario's own{how}"}


def sensitivity_rows(dists: Sequence[Distribution], rows: Sequence[Mapping], measures: Sequence[str],
                     seed: int) -> list[dict]:
    """First-order and total Sobol' indices (SALib) of each measure over the design's rows.

    A measure absent in some samples (no Hopf point there) has no indices: Saltelli's estimators
    need every row of the design; its rows say how many were valid. Nor has one that is the same
    in every sample (a bistable width of 0); the note says which.
    """
    from SALib.analyze import sobol

    problem = {"num_vars": len(dists), "names": [d.name for d in dists], "bounds": [[0.0, 1.0]] * len(dists)}
    ordered = sorted(rows, key=lambda r: r["sample"])
    out = []
    for m in measures:
        y = np.array([float(r[m]) for r in ordered])
        valid = int(np.isfinite(y).sum())
        if valid < y.size or np.ptp(y) == 0:
            note = (f"absent in {y.size - valid} of {y.size} samples" if valid < y.size
                    else f"the same in every sample ({y[0]:g})")
            out += [{"measure": m, "parameter": d.name, "S1": None, "S1_conf": None, "ST": None, "ST_conf": None,
                     "n_valid": valid, "note": note} for d in dists]
            continue
        res = sobol.analyze(problem, y, calc_second_order=False, print_to_console=False, seed=int(seed))
        out += [{"measure": m, "parameter": d.name, "S1": float(res["S1"][j]), "S1_conf": float(res["S1_conf"][j]),
                 "ST": float(res["ST"][j]), "ST_conf": float(res["ST_conf"][j]), "n_valid": valid, "note": ""}
                for j, d in enumerate(dists)]
    return out


def bistable_summary(rows: Sequence[Mapping], Kn_values: Sequence[float]) -> list[dict]:
    """Per Kn: the samples whose bistable interval was resolved, how many are bistable
    (P with its Wilson 95 % interval), and the width's median and 95th percentile among those."""
    from .costly_measures import bistable_columns

    out = []
    for Kn in Kn_values:
        _, c_width = bistable_columns(Kn)
        w = np.array([float(r[c_width]) for r in rows])
        ok = w[np.isfinite(w)]
        k = int(np.sum(ok > 0))
        lo, hi = wilson_interval(k, ok.size)
        pos = ok[ok > 0]
        out.append({"Kn": float(Kn), "n_samples": len(rows), "n_resolved": int(ok.size), "n_bistable": k,
                    "p_bistable": k / ok.size if ok.size else None, "p_low": lo, "p_high": hi,
                    "width_median": float(np.median(pos)) if pos.size else None,
                    "width_p95": float(np.quantile(pos, 0.95)) if pos.size else None})
    return out


def bistable_probability(rows: Sequence[Mapping], Kn: float, temperature: Callable[[float], float],
                         T: np.ndarray) -> np.ndarray:
    """P(bistable) at each winding temperature of ``T``: the share of the resolved samples whose
    bistable interval R0* < R < R_LPC, mapped by ``temperature`` (the copper law, increasing in
    R), holds it."""
    from .costly_measures import bistable_columns

    c_fold, c_width = bistable_columns(Kn)
    inside = np.zeros(T.size)
    n = 0
    for r in rows:
        w = float(r[c_width])
        if not math.isfinite(w):
            continue
        n += 1
        if w > 0:
            t0, t1 = temperature(float(r[c_fold]) - w), temperature(float(r[c_fold]))
            inside += (T > t0) & (T < t1)
    return inside / n if n else np.full(T.size, np.nan)


def figure_verdict_rows(claims: Sequence[Claim], rows: Sequence[Mapping], base: Mapping) -> list[dict]:
    """Rows of ``verdicts.csv`` for the figure claims over the figure-case design: a sample's
    verdict is ``reproduced`` where the claim holds on its simulated cases (``holds:<claim>``)."""
    from ..claims.figure_sweep import figure_claim_cases

    def verdict(holds: float) -> str:
        return "reproduced" if float(holds) == 1.0 else "not_reproduced"

    return [_verdict_row(c, "figure case " + ", ".join(figure_claim_cases(c)),
                         [verdict(r[f"holds:{c.id}"]) for r in rows], verdict(base[f"holds:{c.id}"]),
                         " of the figure-case design", " (its cases simulated by the chi sweep's batched route)")
            for c in claims]


def most_sensitive(sens: Sequence[Mapping]) -> dict:
    """Per measure, the parameter of the largest total index (where the indices exist)."""
    out = {}
    for r in sens:
        if r["ST"] is None:
            continue
        if r["measure"] not in out or r["ST"] > out[r["measure"]]["ST"]:
            out[r["measure"]] = {"parameter": r["parameter"], "ST": r["ST"]}
    return out
