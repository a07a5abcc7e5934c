"""The gallery: AUTO-07p's demos as configured models (``<demo>.yaml``) and AUTO's answers on them
(``reference.yaml``); the picture of one, and its comparison with the reference, for
tests/test_gallery.py and benchmarks/bench_gallery.py."""

from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace
from pathlib import Path

import numpy as np
import yaml

HERE = Path(__file__).parent
DEMOS = ("ab", "abc", "fhn", "lrz", "phs", "plp", "pp2", "ppp", "pp3", "tor", "chu")
#: Relative tolerances: a point's parameter and period; a homoclinic limit and the other ends.
TOL = {"value": 1e-5, "period": 1e-4, "homoclinic": 1e-3, "end": 1e-4}
CYCLE_TYPES = ("LPC", "PD", "NS", "BPC")


def reference() -> dict:
    return yaml.safe_load((HERE / "reference.yaml").read_text())


def scenario(name: str):
    """The demo's scenario: (ModelScenario, parameter vector, range)."""
    from cutterdyn.pipeline.config import load_config
    from cutterdyn.pipeline.scenarios import resolve_model_scenario

    config = load_config(HERE / f"{name}.yaml")
    sc = resolve_model_scenario(config, name)
    return sc, np.array(sc.parameters, dtype=float), tuple(config["scenarios"][name]["range"])


def picture(name: str):
    """The own engine's picture of the demo (what ``cutterdyn continue`` computes)."""
    from cutterdyn.bifurcation.picture import bifurcation_picture
    from cutterdyn.linear.numeric import linear_model
    from cutterdyn.nonlinear.lyapunov import multilinear_forms

    sc, p, rng = scenario(name)
    return bifurcation_picture(linear_model(sc.model), multilinear_forms(sc.model), p, rng,
                               seeds=sc.equilibrium_seeds(p, rng[0]))


def _close(a: float, b: float, rel: float, scale: float) -> bool:
    return abs(a - b) <= rel * max(abs(b), scale)


@dataclass
class Comparison:
    """Each reference point found or missing, each computed point matched or not, each family's end."""

    agree: list = field(default_factory=list)
    missing: list = field(default_factory=list)
    extra: list = field(default_factory=list)       # computed points no reference point matches
    ends: list = field(default_factory=list)         # (family, expected, computed, agree)
    incomplete: list = field(default_factory=list)
    unreferenced: list = field(default_factory=list)  # (AUTO) switched families the reference lacks

    @property
    def ok(self) -> bool:
        return not (self.missing or self.extra or self.incomplete) and all(e[-1] for e in self.ends)


def _same(t: str, v: float, T: float, r: dict, scale: float) -> bool:
    return t == r["type"] and _close(v, r["value"], TOL["value"], scale) and _close(T, r["period"], TOL["period"], 1e-12)


def _match_points(out: Comparison, tag: str, found: list, expected: list, scale: float, confirm=None) -> None:
    """Each expected cycle point agreeing or missing among ``found`` ((type, value, period, point)),
    and each found one no expected point matches, and ``confirm(point)`` does not confirm, extra."""
    for r in expected:
        hit = any(_same(t, v, T, r, scale) for t, v, T, _ in found)
        (out.agree if hit else out.missing).append((tag, r["type"], r["value"], r["period"]))
    for t, v, T, q in found:
        if not any(_same(t, v, T, r, scale) for r in expected) and not (confirm and confirm(q)):
            out.extra.append((tag, t, v, T))


def _family_of(pic, hopf: float, scale: float):
    """Our cycle branches born at, or ending on, the Hopf point at ``hopf``."""
    out = []
    for b in pic.cycles:
        o = pic.origins[b.id]
        ends = [o["R"]] + ([o["ends_at"]["R"]] if "ends_at" in o else [])
        if "switch" not in o and any(_close(e, hopf, 1e-5, scale) for e in ends):
            out.append(b)
    return out


def compare(name: str, pic, ref: dict, verify=None) -> Comparison:
    """Compare a picture with the demo's reference. ``verify(branch, point) -> bool``: whether an
    independent route confirms a computed point the reference lacks (within ``period_max``)."""
    _, _, rng = scenario(name)
    scale = 1e-3 * (rng[1] - rng[0])  # (relative to the range where a value is 0)
    out = Comparison()
    eq = [sp for b in pic.equilibria for sp in b.special if sp.type in ("HB", "LP", "BP")]
    for r in ref["equilibria"]:
        hit = [sp for sp in eq if sp.type == r["type"] and _close(sp.R, r["value"], TOL["value"], scale)]
        (out.agree if hit else out.missing).append(("equilibrium", r["type"], r["value"]))
    for sp in eq:
        if not any(sp.type == r["type"] and _close(sp.R, r["value"], TOL["value"], scale) for r in ref["equilibria"]) \
                and not _eigenvalues_confirm(name, sp):
            out.extra.append(("equilibrium", sp.type, sp.R, sp.branch))
    period_max = ref.get("period_max", np.inf)
    matched = set()
    for fam in ref["cycles"]:
        mine = _family_of(pic, fam["hopf"], scale)
        if not mine:
            out.missing.append(("family", fam["hopf"]))
            continue
        for b in mine:
            matched.add(b.id)
            pts = [(sp.type, sp.R, sp.period, sp) for sp in b.special if sp.type in CYCLE_TYPES and sp.period <= period_max]
            _match_points(out, b.id, pts, fam["points"], scale, verify and (lambda sp, b=b: verify(b, sp)))
            out.ends.append((b.id, fam["end"], b.end, _end_agrees(pic, b, fam["end"], scale)))
            if not b.complete:
                out.incomplete.append((b.id, b.end))
    for fam in ref.get("switched", []):
        o = fam["from"]
        mine = [b for b in pic.cycles if pic.origins[b.id].get("switch") == o["type"]
                and _close(pic.origins[b.id]["R"], o["value"], TOL["value"], scale)]
        if not mine:
            out.missing.append(("switched family", o["type"], o["value"]))
            continue
        for b in mine:
            matched.add(b.id)
            pts = [(sp.type, sp.R, sp.period, sp) for sp in b.special if sp.type in CYCLE_TYPES and sp.period <= period_max]
            _match_points(out, b.id, pts, fam["points"], scale, verify and (lambda sp, b=b: verify(b, sp)))
            if not b.complete:
                out.incomplete.append((b.id, b.end))
    for b in pic.cycles:
        if b.id in matched:
            continue
        if not b.complete:
            out.incomplete.append((b.id, b.end))
        if "switch" not in pic.origins[b.id]:
            out.extra.append(("family", b.id, pic.origins[b.id]["R"]))
            continue
        # A family switched onto at a branch point or period doubling that the reference lacks: its
        # points within period_max confirmed independently.
        for sp in b.special:
            if sp.type in CYCLE_TYPES and sp.period <= period_max and not (verify and verify(b, sp)):
                out.extra.append((b.id, sp.type, sp.R, sp.period))
    return out


def _eigenvalues_confirm(name: str, sp) -> bool:
    """An equilibrium's special point the reference lacks, confirmed by its Jacobian's eigenvalues: a
    real one at 0 (LP, BP), or a pure imaginary pair (HB), to 1e-6 of the largest."""
    from cutterdyn.linear.numeric import linear_model

    sc, p, _ = scenario(name)
    q = p.copy()
    q[0] = sp.R
    lam = np.linalg.eigvals(linear_model(sc.model).jacobian(sp.x, q))
    scale = 1.0 + float(np.max(np.abs(lam)))
    if sp.type == "HB":
        return bool(np.any((np.abs(lam.real) < 1e-6 * scale) & (np.abs(lam.imag) > 1e-6 * scale)))
    return bool(np.any(np.abs(lam) < 1e-6 * scale))


def _end_agrees(pic, b, end: dict, scale: float) -> bool:
    last = b.special[-1]
    if end["type"] == "homoclinic":
        return last.type == "HOM" and _close(last.R, end["value"], TOL["homoclinic"], scale)
    if end["type"] == "range":
        return b.end.startswith("left the") and _close(last.R, end["value"], TOL["end"], scale)
    o = pic.origins[b.id]
    ends = [o["R"]] + ([o["ends_at"]["R"]] if "ends_at" in o else [])
    return b.end.startswith("arrival at the Hopf point") and any(_close(e, end["value"], TOL["end"], scale) for e in ends)


def shooting_verifier(name: str, segments: int = 64, tol: float = 5e-2):
    """``verify(branch, point)``: the point's multipliers by shooting, the variational equations
    integrated (DOP853-class, rtol 1e-12) over ``segments`` pieces of the period from the orbit's
    states there and the pieces' product taken as the collocation's is (the flow deflated, the lifted
    eigenproblem): a route independent of the collocation's equations, which does not have to close
    a long unstable orbit in one integration. Confirmed: each piece lands on the next piece's start
    to 1e-5 of the orbit's swing, and a multiplier is within ``tol`` of -1 (PD), of +1 (LPC, BPC), or
    a pair on the unit circle (NS) (the states' own error, 1e-7 of the swing on the longest orbits,
    moves a multiplier by up to a few per cent where the others reach 1e-30).""" 
    from cutterdyn.bifurcation.floquet import floquet_multipliers
    from cutterdyn.bifurcation.shooting import ShootingProblem
    from cutterdyn.linear.numeric import linear_model

    sc, p, _ = scenario(name)
    problem = ShootingProblem(linear_model(sc.model), p, rtol=1e-12, atol=1e-13, bound=1e9)

    def verify(branch, sp) -> bool:
        pt = next(q for q in branch.points if q.R == sp.R and q.T == sp.period)
        orb = pt.profile
        tau = np.linspace(0.0, 1.0, segments + 1)
        X = orb.at(tau[:-1])
        M, flow = [], []
        for j in range(segments):
            try:
                xe, Phi, _, _ = problem.flow(X[j], (tau[j + 1] - tau[j]) * orb.T, sp.R)
            except RuntimeError:
                return False
            if np.max(np.abs(xe - X[(j + 1) % segments])) > 1e-5 * max(float(np.max(pt.amplitude)), 1e-12):
                return False
            M.append(Phi)
            flow.append(problem.f(X[j], problem._p(sp.R)))
        mu, _ = floquet_multipliers(np.array(M), np.array(flow))
        if sp.type == "PD":
            return bool(np.min(np.abs(mu + 1.0)) < tol)
        if sp.type in ("LPC", "BPC"):
            return bool(np.min(np.abs(mu - 1.0)) < tol)
        return bool(np.any((np.abs(np.abs(mu) - 1.0) < tol) & (np.abs(mu.imag) > 1e-6)))

    return verify


#: AUTO-07p's type codes of the points compared.
AUTO_EQ = {1: "BP", 2: "LP", 3: "HB"}
AUTO_CYCLE = {5: "LPC", 6: "BPC", 7: "PD", 8: "NS"}


def auto_picture(name: str):
    """AUTO-07p's picture of the demo through cutterdyn's driver, as ``cutterdyn continue --engine
    auto`` computes it: started from the own engine's equilibrium branches (what they need from it:
    where to start, the states' size, the Hopf points to look for again)."""
    from cutterdyn.bifurcation.auto.runner import AutoRunner
    from cutterdyn.bifurcation.auto_drive import auto_picture as drive
    from cutterdyn.bifurcation.auto_drive import auto_step
    from cutterdyn.bifurcation.picture import equilibrium_picture
    from cutterdyn.linear.numeric import linear_model
    from cutterdyn.nonlinear.lyapunov import multilinear_forms

    sc, p, rng = scenario(name)
    eqs = equilibrium_picture(linear_model(sc.model), p, rng, multilinear_forms(sc.model),
                              seeds=sc.equilibrium_seeds(p, rng[0]))
    return eqs, lambda: drive(AutoRunner(), sc.model, p, eqs, rng, step=auto_step(rng))


def _auto_points(points, period_max: float) -> list:
    return [(AUTO_CYCLE[q.type], q.R, q.period, q) for q in points if q.type in AUTO_CYCLE and q.period <= period_max]


def compare_auto(name: str, auto, ref: dict) -> Comparison:
    """AUTO-07p's picture (:class:`cutterdyn.bifurcation.auto.picture.AutoPicture`) against the
    demo's reference, by the same tolerances as :func:`compare`. The switched families the
    reference has (tor's at its BPC) are compared as the Hopf points' are; the others the driver
    follows are listed as ``unreferenced``. A family's end: its last point at the Hopf point,
    the range's bound, or (homoclinic) at the limit value. An equilibrium point the reference
    lacks is confirmed by the Jacobian's eigenvalues where fort.7 prints the whole state."""
    sc, _, rng = scenario(name)
    n = len(sc.model.states)
    scale = 1e-3 * (rng[1] - rng[0])
    out = Comparison()
    eq: list = []  # (type, value, state where fort.7 prints all of it)
    for b in auto.equilibria:
        for q in b.points:
            if q.type in AUTO_EQ and q.point > 1 and not any(
                    t == AUTO_EQ[q.type] and _close(q.R, v, 1e-7, scale) for t, v, _ in eq):
                x = q.state()
                eq.append((AUTO_EQ[q.type], q.R, np.array([x[i] for i in range(len(x))]) if len(x) == n else None))
    for r in ref["equilibria"]:
        hit = [v for t, v, _ in eq if t == r["type"] and _close(v, r["value"], TOL["value"], scale)]
        (out.agree if hit else out.missing).append(("equilibrium", r["type"], r["value"]))
    for t, v, x in eq:
        if not any(t == r["type"] and _close(v, r["value"], TOL["value"], scale) for r in ref["equilibria"]) \
                and not (x is not None and _eigenvalues_confirm(name, SimpleNamespace(type=t, R=v, x=x))):
            out.extra.append(("equilibrium", t, v))
    period_max = ref.get("period_max", np.inf)
    matched = set()
    for fam in ref["cycles"]:
        ends = [fam["hopf"]] + ([fam["end"]["value"]] if fam["end"]["type"] == "hopf" else [])
        mine = [(hb, b) for hb, b in auto.cycle_branches() if any(_close(hb.R, e, 1e-5, scale) for e in ends)]
        if not mine:
            out.missing.append(("family", fam["hopf"]))
            continue
        for hb, b in mine:
            matched.add(id(b))
            tag = f"AUTO from {hb.R:.10g}"
            _match_points(out, tag, _auto_points(b.points, period_max), fam["points"], scale)
            last, end = b.points[-1], fam["end"]
            if end["type"] == "homoclinic":
                ok = _close(last.R, end["value"], TOL["homoclinic"], scale)
            elif end["type"] == "range":
                ok = _close(last.R, end["value"], TOL["end"], scale)
            else:  # either Hopf point of the pair, whichever this run started from
                ok = any(_close(last.R, e, TOL["end"], scale) for e in ends if not _close(e, hb.R, 1e-5, scale))
            out.ends.append((tag, end, f"last point at {last.R:.10g} (AUTO type {last.type})", ok))
    for fam in ref.get("switched", []):
        o = fam["from"]
        mine = [(q, b) for q, b in auto.switched
                if AUTO_CYCLE[q.type] == o["type"] and _close(q.R, o["value"], TOL["value"], scale)]
        if not mine:
            out.missing.append(("switched family", o["type"], o["value"]))
        for q0, b in mine:
            matched.add(id(b))
            tag = f"AUTO switched at {AUTO_CYCLE[q0.type]} {q0.R:.10g}"
            _match_points(out, tag, _auto_points(b.points[1:], period_max), fam["points"], scale)
    for hb, b in auto.cycle_branches():
        if id(b) not in matched:
            out.extra.append(("family", f"AUTO from {hb.R:.10g}"))
    # A family switched onto that the reference lacks (a period doubling's, say): its points within
    # period_max are not AUTO's reference answers, so they are neither agreeing nor spurious here.
    out.unreferenced = [(AUTO_CYCLE[q0.type], q0.R, len(b.points)) for q0, b in auto.switched if id(b) not in matched]
    return out
