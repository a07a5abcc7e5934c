REPORT_TEMPLATES = Path(workflow.basedir) / "report"


rule typeset:
    """Typeset the report's equations ahead of it, beside the simulations and continuation."""
    input:
        derivation=rules.derive.output,
        steps=f"results/nonlinear/{claims_scenario(CONFIG)}/normal_form_steps.json",
        code=rule_sources("typeset"),
    output:
        "results/report/equations.json",
    params:
        focus=claims_scenario(CONFIG),
        variants=VARIANTS,
    priority: PRIORITY["typeset"]
    log:
        "logs/typeset.log",
    benchmark:
        "results/benchmarks/typeset.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/typeset.py"


rule report:
    """Render the report (HTML and PDF, one template set) from the results."""
    input:
        unpack(report_inputs),
        equations=rules.typeset.output[0],
        templates=sorted(str(p) for p in REPORT_TEMPLATES.glob("*.j2")) + [str(REPORT_TEMPLATES / "style.css")],
        code=rule_sources("report"),
    output:
        html=report("results/report/report.html", caption="../../report/report_html.rst", category="Report"),
        pdf=report("results/report/report.pdf", caption="../../report/report_pdf.rst", category="Report"),
    params:
        config=CONFIG,
    log:
        "logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/report.py"
