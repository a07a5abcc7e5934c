REPORT_TEMPLATES = Path(workflow.basedir) / "report"


rule report:
    """Render the report (HTML and PDF, one template set) from the results."""
    input:
        unpack(report_inputs),
        templates=sorted(str(p) for p in REPORT_TEMPLATES.glob("*.j2")) + [str(REPORT_TEMPLATES / "style.css")],
        code=package_sources("report", "io.py", "claims.py"),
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
