"""Snakemake adapter: derive the models, write the steps, the models and the audit."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.audit import audit_printed_equations, write_audit_csv
from cutterdyn.derivation import derive_all, write_steps_json, write_steps_tex
from cutterdyn.model import save_model
from cutterdyn.adapters import one_line_errors

with one_line_errors():
    derivation = derive_all()
    write_steps_json(derivation.steps, snakemake.output.steps)
    write_steps_tex(derivation.steps, snakemake.output.tex)
    for (variant, system), model in derivation.models.items():
        save_model(model, snakemake.params.model_pattern.format(variant=variant, system=system))
    write_audit_csv(audit_printed_equations(derivation.abc, derivation.models), snakemake.output.audit)
