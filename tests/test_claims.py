"""Claims data and verdicts."""

import json
import re
from pathlib import Path

import pytest

from cutterdyn.model.audit import AuditRow
from cutterdyn.claims.claims import (
    Claim, ClaimsError, evaluate_claims, judge_claim, load_claims, read_claim_values, write_claim_values, write_claims_csv
)


def _num(value, **tol):
    return Claim(id="x", section=3, source="s", quantity="q", kind="number", stage="stability",
                 paper_value=value, tolerance=tol)


def test_default_tolerance_is_half_the_last_printed_digit():
    assert _num(0.0565).abs_tolerance() == pytest.approx(5e-5)
    assert _num(0.09).abs_tolerance() == pytest.approx(5e-3)
    assert _num(-26.4589).abs_tolerance() == pytest.approx(5e-5)
    assert _num(1.15396).abs_tolerance() == pytest.approx(5e-6)
    assert _num(2.0, rel=0.01).abs_tolerance() == pytest.approx(0.02)


def test_number_verdicts():
    c = _num(0.0565)
    assert judge_claim(c, {"value": 0.05654})[1] == "reproduced"
    assert judge_claim(c, {"value": 0.05656})[1] == "not_reproduced"
    assert judge_claim(c, {"value": float("nan")})[1] == "not_reproduced"
    assert judge_claim(c, None)[1] == "not_checkable"
    assert judge_claim(c, {"value": None, "note": "no Hopf point in range"}) == (
        "", "not_checkable", "no Hopf point in range")


def test_category_and_boolean_verdicts():
    cat = Claim("f", 4, "s", "q", "category", "simulation", paper_value="limit_cycle",
                accept=("limit_cycle", "diverges"))
    assert judge_claim(cat, {"value": "diverges"})[1] == "reproduced"
    assert judge_claim(cat, {"value": "decays"})[1] == "not_reproduced"
    b = Claim("b", 3, "s", "q", "boolean", "stability", paper_value=True)
    assert judge_claim(b, {"value": False})[1] == "not_reproduced"
    assert judge_claim(b, {"value": True})[1] == "reproduced"


def test_equation_verdict_from_audit_rows():
    c = Claim("eq17", 2, "s", "q", "equation", "derivation", audit="(17)")
    rows = [AuditRow("(17) dI_d/dt", "agrees", "0", "ok"), AuditRow("(17) domega1/dt", "differs", "x", "sign")]
    assert judge_claim(c, None, rows)[:2] == ("differs", "not_reproduced")
    assert judge_claim(c, None, rows[:1])[:2] == ("agrees", "reproduced")
    assert judge_claim(c, None, [AuditRow("(170)", "agrees", "0", "")])[1] == "not_checkable"


def test_paper_claims_are_complete_and_valid():
    claims = load_claims()
    ids = {c.id for c in claims}
    # Every figure, the Hopf points, the eigenvalues and the normal form are entered.
    for cid in [f"fig{i}" for i in range(3, 13)] + ["R0", "R0_Kc0.5", "R0_Kc1", "R0_Kc1.5", "psi_R0",
                                                    "eig_Kc1.5_omega0", "delta_r", "kn_threshold"]:
        assert cid in ids
    assert all(c.stage in {"derivation", "stability", "nonlinear", "simulation", "continuation"}
               for c in claims)


def test_duplicate_claim_ids_are_rejected(tmp_path):
    item = {"id": "a", "section": 3, "source": "s", "quantity": "q", "kind": "boolean", "stage": "continuation",
            "paper_value": True}
    (tmp_path / "c.yaml").write_text(json.dumps({"claims": [item, item]}))
    with pytest.raises(ClaimsError, match=r"^claims error: .*c.yaml: claim 'a': id = 'a': is the id of an earlier claim too$"):
        load_claims(tmp_path / "c.yaml")


def test_every_claim_gets_a_row_per_variant(tmp_path):
    claims = load_claims()
    write_claim_values({"derived": {"R0": {"value": 0.0912}}}, tmp_path / "v.json")
    values = read_claim_values([tmp_path / "v.json"])
    results = evaluate_claims(claims, values, [], ["derived", "printed"], "stated")
    assert len(results) == 2 * len(claims)
    r0 = {r.variant: r for r in results if r.claim.id == "R0"}
    assert r0["derived"].verdict == "reproduced" and r0["printed"].verdict == "not_checkable"
    write_claims_csv(results, tmp_path / "claims.csv")
    header = (tmp_path / "claims.csv").read_text().splitlines()[0]
    assert header.startswith("claim,section,source,quantity,paper_value,computed_value,tolerance,verdict")


def test_a_claim_computed_by_two_stages_is_an_error(tmp_path):
    for name in ("a.json", "b.json"):
        write_claim_values({"derived": {"R0": {"value": 1.0}}}, tmp_path / name)
    with pytest.raises(ValueError, match="computed by two stages"):
        read_claim_values([tmp_path / "a.json", tmp_path / "b.json"])


SEED = Path(__file__).resolve().parents[2] / "shared" / "seed" / "000_2e6ce223d56d50ab.txt"
# An equation's label as the paper's text prints it: \tag{N}, "(N)" alone on a line, or
# "(N)" (after \quad) at the end of a display.
_LABEL = re.compile(r"\\tag\{(\d+)\}|^\s*\((\d+)\)\s*$|\\quad\s*\((\d+)\)|\((\d+)\)\s*\$\$\s*$|\$\$\s*\((\d+)\)\s*$")


def _paper_sections():
    """Where each equation label first appears, by the paper's section numbers."""
    lines = SEED.read_text().splitlines()
    starts = [(i, int(m.group(1))) for i, line in enumerate(lines) for m in [re.match(r"^(\d)\. [A-Z]", line)] if m]
    where = {}
    for i, line in enumerate(lines):
        for m in _LABEL.finditer(line):
            n = int(next(g for g in m.groups() if g))
            where.setdefault(n, max([s for j, s in starts if j <= i], default=1))
    return where


@pytest.mark.skipif(not SEED.exists(), reason=f"the paper's text is not at {SEED}")
def test_each_claim_sits_in_the_section_its_source_names():
    """A claim's section is where its equation is first labelled in the paper, or the
    section its source names ("sec. N")."""
    where = _paper_sections()
    checked = 0
    for c in load_claims():
        sec = re.match(r"sec\. (\d)", c.source)
        eqs = [int(n) for n in re.findall(r"eqs? \((\d+)\)", c.source)]
        if sec:
            assert c.section == int(sec.group(1)), (c.id, c.source, c.section)
            checked += 1
        elif eqs and eqs[0] in where:
            assert c.section == where[eqs[0]], (c.id, c.source, c.section, where[eqs[0]])
            checked += 1
    # The check covers most claims: it cannot pass by finding no labels.
    assert checked >= 50, checked
    assert where[18] == 3 and where[27] == 4


def test_the_remark_reaches_claims_csv(tmp_path):
    claims = [c for c in load_claims() if c.id == "fig11_12_order"]
    values = {"derived": {"fig11_12_order": {"value": True, "note": "n"}}}
    results = evaluate_claims(claims, values, [], ["derived"], "s")
    write_claims_csv(results, tmp_path / "c.csv")
    text = (tmp_path / "c.csv").read_text()
    assert "K_n = 0.05" in text and "remark" in text.splitlines()[0]
