"""Claims data and verdicts."""

import json

import pytest

from cutterdyn.audit import AuditRow
from cutterdyn.claims import (Claim, evaluate_claims, judge_claim, load_claims, read_claim_values,
                              write_claim_values, write_claims_csv)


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
    with pytest.raises(ValueError, match="duplicate id 'a'"):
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
