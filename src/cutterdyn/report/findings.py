"""The report's main findings: plain sentences generated from the collected results."""

from __future__ import annotations

from typing import Mapping

__all__ = ["summarize_findings", "format_number"]


def format_number(x, digits: int = 4) -> str:
    """Format a number to ``digits`` significant figures (text passes through)."""
    if x is None or x == "":
        return "–"
    if isinstance(x, bool):
        return "true" if x else "false"
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    return f"{v:.{digits}g}"


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


def _claim_findings(data: Mapping) -> list[str]:
    out = []
    focus = data["focus"]
    for o in data["claims"]["overall"]:
        if o["scenario"] != focus:
            continue
        c = o["counts"]
        fitted = f", {o['fitted']} of them calibration targets" if o["fitted"] else ""
        out.append(f"Scenario '{focus}', {o['variant']} model: {c['reproduced']} of {c['total']} claims "
                   f"reproduced, {c['not_reproduced']} not reproduced, {c['not_checkable']} not checkable"
                   f"{fitted}.")
    return out


def _audit_findings(data: Mapping) -> list[str]:
    rows = data["derivation"]["audit"]
    differs = [r for r in rows if r["status"] != "agrees"]
    if not differs:
        return [f"All {len(rows)} audited printed equations agree with the derivation."]
    out = [f"{len(differs)} of {len(rows)} audited printed equations differ from the Lagrange–Maxwell "
           f"derivation: " + ", ".join(r["equation"] for r in differs) + "."]
    out += [f"{r['equation']}: {r['note']}." for r in differs]
    return out


def _hopf_findings(data: Mapping) -> list[str]:
    rows = [r for r in data["claims"]["rows"] if r["claim"] == "R0"]
    out = []
    for r in rows:
        verdict = r["verdict"].replace("_", " ")
        out.append(f"Hopf point R0 of the original system ({r['variant']} model): computed "
                   f"{r['computed_value'] or 'none'}, paper {r['paper_value']}: {verdict}.")
    return out


def _calibration_findings(data: Mapping) -> list[str]:
    out = []
    run = {sc["name"] for sc in data["scenarios"]}
    for cal in data["calibrations"]:
        if not cal["primary"] or cal["name"] not in run:
            continue
        held = list(cal["fit"].get("held_out", {}).values())
        held_ok = sum(h["verdict"] == "reproduced" for h in held)
        out.append(f"Scenario '{cal['name']}' takes the fit under the {cal['variant']} model: {held_ok} of "
                   f"{len(held)} held-out stability claims reproduced.")
    return out


def _nonlinear_findings(data: Mapping) -> list[str]:
    """Per variant: the original system's criticality, and the controlled system's at each Kn
    over the configured Kc, in one sentence each (the l1 table of the nonlinear section holds
    the numbers)."""
    out = []
    rows = [r for r in data["nonlinear"]["lyapunov"] if r["boundary"] == "true"]
    for v in sorted({r["variant"] for r in rows}):
        mine = [r for r in rows if r["variant"] == v]
        for r in (r for r in mine if r["system"] == "original"):
            out.append(f"{v.capitalize()} model, original system: the Hopf point at R = {format_number(r['R0'], 5)} "
                       f"is {r['criticality']} (l1 = {format_number(r['l1'], 3)}).")
        ctl = [r for r in mine if r["system"] == "controlled"]
        parts = []
        for kn in sorted({float(r["Kn"]) for r in ctl}):
            at = [r for r in ctl if float(r["Kn"]) == kn]
            kinds = sorted({r["criticality"] for r in at})
            parts.append(f"Kn = {kn:g}: " + "; ".join(
                k + " at Kc = " + ", ".join(f"{float(r['Kc']):g}" for r in at if r["criticality"] == k) for k in kinds))
        if parts:
            out.append(f"{v.capitalize()} model, controlled system, at its boundary Hopf points: " + "; ".join(parts) + ".")
    for v, nf in data["nonlinear"]["normal_form"].items():
        if nf.get("absent"):
            out.append(f"{v.capitalize()} model: no normal form ({nf.get('note', '')}).")
        elif nf.get("kn_threshold") is not None:
            out.append(f"{v.capitalize()} model: the controlled Hopf point is supercritical when "
                       f"{nf.get('supercritical_when', '')} (Kn threshold {format_number(nf['kn_threshold'], 4)}).")
    return out


def _sweep_findings(data: Mapping) -> list[str]:
    out = []
    for v, sw in data["simulations"]["sweeps"].items():
        d = sw["data"]
        grid = d["chi_grid"]
        span = f"chi in [{format_number(min(grid))}, {format_number(max(grid))}]"
        if d["all_hold_chi"]:
            out.append(f"{v.capitalize()} model: every figure claim holds at chi = "
                       + ", ".join(format_number(c) for c in d["all_hold_chi"]) + f" ({span}).")
        else:
            out.append(f"{v.capitalize()} model: no chi on the grid {span} makes every figure claim hold.")
    return out


def _continuation_findings(data: Mapping) -> list[str]:
    """One sentence per variant: its folds of cycles and where it is bistable (the special-points
    table of the continuation section holds every branch)."""
    by_variant: dict[str, list] = {}
    for name, d in sorted(data["continuation"]["folds"].items()):
        by_variant.setdefault(d.get("variant", name.split(",")[0]), []).append((name, d))
    out = []
    for v, items in sorted(by_variant.items()):
        folds = sum(len(b["folds"]) for _, d in items for b in d["cycles"].values())
        bist = [f"{name.split(', ', 1)[1]}: " + " and ".join(f"[{format_number(lo, 5)}, {format_number(hi, 5)}]"
                                                            for lo, hi in d["bistable_R"])
                for name, d in items if d["bistable_R"]]
        n_cyc = sum(len(d["cycles"]) for _, d in items)
        branches = f"{n_cyc} cycle branch" + ("" if n_cyc == 1 else "es")
        out.append(f"{v.capitalize()} model: {branches} ({_plural(folds, 'fold')} of cycles); "
                   + ("bistable (a stable equilibrium and a stable cycle at once) for R in " + "; ".join(bist)
                      if bist else "no R with a stable equilibrium and a stable cycle at once") + ".")
    return out


def _erratum_findings(data: Mapping) -> list[str]:
    e = data["erratum"]
    out = []
    rows = sorted({(d["equation"], d["state"]) for d in e["differences"]})
    if rows:
        out.append("The derived and printed models differ only in " + ", ".join(
            f"the {s} equation of {eq}" for eq, s in rows) + "; every difference in results between the "
            "variants follows from that.")
    for v in data["variants"]:
        quiet = [sc for sc, rows in data["temperature"]["rows"].items() if not any(r["variant"] == v for r in rows)]
        if quiet:
            stable = [sc for sc in quiet if data["max_re"][sc][v] and data["max_re"][sc][v][1] < 0]
            unstable = [sc for sc in quiet if data["max_re"][sc][v] and data["max_re"][sc][v][0] > 0]
            text = (f"{v.capitalize()} model: no crossing of the imaginary axis in the searched range of R in "
                    f"scenario(s) {', '.join(quiet)}, for the original system or at any configured Kc")
            if stable:
                worst = max(data["max_re"][sc][v][1] for sc in stable)
                text += (f"; in {', '.join(stable)} the equilibrium is stable throughout (largest real part "
                         f"of an eigenvalue at most {format_number(worst, 3)} 1/s), so there is no Hopf "
                         f"bifurcation for the controller to shift")
            if unstable:
                text += f"; in {', '.join(unstable)} it is unstable throughout"
            out.append(text + ".")
    for c in e["consequences"]["scenarios"]:
        if c["printed_only"]:
            n = len(c["printed_only"])
            verb = "holds" if n == 1 else "hold"
            # A long list belongs to the appendix table; the sentence keeps the count.
            which = (": " + ", ".join(c["printed_only"]) if n <= _LIST_AT_MOST else " (Appendix G lists them)")
            out.append(f"Scenario '{c['scenario']}': {_plural(n, 'claim')} {verb} only under the "
                       f"paper's printed model, not under the derived one{which}.")
    for v in sorted({r["variant"] for r in e["reachability"]}):
        mine = [r for r in e["reachability"] if r["variant"] == v]
        reached = [r["name"] + (" (admissible only)" if r["admissible_only"] else "") for r in mine if r["reached"]]
        out.append(f"Fitted under the {v} model, {len(reached)} of {len(mine)} calibrations reach every target"
                   + (f" ({', '.join(reached)})" if reached else "") + "; the table of the Erratum has each residual.")
    return out


_LIST_AT_MOST = 8


def large_cycle_finding(folds: Mapping, variant: str, Kc: float, Kn: float, R0: float
                        ) -> tuple[str, float, list] | None:
    """What the completed family of cycles born at R0 (controlled system, these gains; an entry of
    ``folds.json``) and the simulations started on it say about a stable large cycle: (a
    sentence with ``{v}`` in place of its first probe's R, that R, its ``folds.json`` key path),
    or None where there is no such family."""
    said = {"decays": "decays to the equilibrium", "diverges": "diverges"}
    for label, e in folds.items():
        if not (e.get("variant") == variant and e.get("system") == "controlled" and float(e.get("Kc", -1)) == Kc
                and float(e.get("Kn", -1)) == Kn):
            continue
        for bid, cyc in e["cycles"].items():
            lc = e.get("large_cycle", {}).get(bid)
            if lc is None or not lc["probes"] or abs(float(cyc["from_hopf"]["R"]) - R0) > 1e-6 * abs(R0):
                continue
            runs = []
            for j, pr in enumerate(lc["probes"]):
                r = "{v}" if j == 0 else format_number(pr["R"], 6)
                what = (f"settles on a cycle of ω1 amplitude {format_number(pr['amplitude_omega1'], 3)} rad/s"
                        if pr["outcome"] == "limit_cycle" else said.get(pr["outcome"], pr["note"]))
                runs.append(f"at R = {r} {what}")
            whole = "unstable along the whole family" if not lc["stable_anywhere"] else "stable on part of the family"
            end = lc["edge"]
            where = ("its fold of cycles" if end["type"] == "LPC" else "its end") + f" at R = {format_number(end['R'], 6)}"
            verdict = ("so a stable large cycle exists" if lc["stable_large_cycle"]
                       else "so no stable large cycle exists with these parameters")
            note = end["note"].replace("{", "(").replace("}", ")")
            text = (f"the cycles born at R0* = {format_number(R0, 5)} ({bid}) are {whole}, which reaches {where} "
                    f"({note}); started on its largest cycle there, a simulation {' and '.join(runs)}, {verdict}")
            return text, float(lc["probes"][0]["R"]), [label, "large_cycle", bid, "probes", 0, "R"]
    return None


def _chart_findings(data: Mapping) -> list[str]:
    """The controller-design findings: soft onset, bistable intervals at the configured y."""
    ax = data["charts"]["axes"]
    x, y, at = ax["x"], ax["y"], ax["at"]
    out = []
    for v, per_Kc in sorted(data["charts"]["summary"].items()):
        for Kc, c in sorted(per_Kc.items()):
            head = f"{v.capitalize()} model, {at} = {Kc}"
            if c["R0"] is None:
                out.append(f"{head}: the operating equilibrium has no Hopf point in the {x} window, so there is no "
                           "design chart.")
                continue
            if c["soft_onset"]:
                so = c["soft_onset"]
                cmp = ">" if so["side"] == "above" else "<"
                b = c["bautin"][0]
                out.append(f"{head}: the onset at {x}0* = {format_number(c['R0'], 5)} is soft "
                           f"(supercritical) for {y} {cmp} {format_number(so[y], 5)}, the Bautin point "
                           f"(l2 = {format_number(b['l2'], 3)}).")
            else:
                out.append(f"{head}: no Bautin point in the {y} window; the criticality at "
                           f"{x}0* = {format_number(c['R0'], 5)} does not change there.")
            for k, a in sorted(c[f"at_{y}"].items(), key=lambda kv: float(kv[0])):
                if a["bistable"]:
                    r0, r1 = a[f"bistable_{x}"]
                    where = f"{x} in [{format_number(r0, 6)}, {format_number(r1, 6)}]"
                    if a.get("bistable_T"):
                        t0, t1 = a["bistable_T"]
                        where += (f" ohm, i.e. winding temperatures [{format_number(t0, 4)}, "
                                  f"{format_number(t1, 4)}] °C")
                    out.append(f"  At {y} = {k}: bistable for {where}.")
                else:
                    text = f"  At {y} = {k}: no {x} with a stable operating point and a stable cycle at once"
                    found = (large_cycle_finding(data["continuation"]["folds"], v, float(Kc), float(k), c["R0"])
                             if (x, y, at) == ("R", "Kn", "Kc") else None)
                    out.append(text + (f"; {found[0].format(v=format_number(found[1], 6))}." if found else "."))
            counts = ", ".join(f"{n['agree']}/{n['checked']} {lab}" for lab, n in sorted(c["check_counts"].items()))
            if counts:
                out.append(f"  Region labels confirmed by direct simulation: {counts}.")
    return out


def summarize_findings(data: Mapping) -> list[dict]:
    """Plain-sentence findings, grouped by the report section they come from."""
    groups = [
        ("Claims", "claims", _claim_findings(data)),
        ("Derivation", "derivation", _audit_findings(data)),
        ("Linear stability", "stability", _hopf_findings(data)),
        ("Calibration", "parameters", _calibration_findings(data)),
        ("Nonlinear analysis", "nonlinear", _nonlinear_findings(data)),
        ("Simulations", "simulations", _sweep_findings(data)),
        ("Continuation", "continuation", _continuation_findings(data)),
        ("Controller design", "design", _chart_findings(data)),
        ("Erratum", "erratum", _erratum_findings(data)),
    ]
    return [{"title": t, "anchor": a, "sentences": s} for t, a, s in groups if s]
