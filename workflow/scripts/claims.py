"""Snakemake adapter: judge the paper's claims and write claims.csv."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.audit import read_audit_csv
from cutterdyn.claims import evaluate_claims, load_claims, read_claim_values, write_claims_csv

results = evaluate_claims(
    load_claims(),
    read_claim_values(snakemake.params.values),
    read_audit_csv(snakemake.input.audit),
    variants=snakemake.params.variants,
    scenario=snakemake.params.scenario,
)
write_claims_csv(results, snakemake.output[0])
