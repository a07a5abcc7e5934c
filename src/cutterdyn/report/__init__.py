"""The report: collect the results, typeset the equations, render the jinja2 templates in
``report/`` to HTML and PDF.

Modules
-------
collect
    Every result the report shows, gathered into one mapping.
equations
    LaTeX to SVG (ziamath), ahead of the report.
findings, verdict, erratum
    The report's sentences, computed from the results.
provenance
    Commit, versions, config, and the time of every job.
files
    Figures as data URIs, at their print width.
render
    HTML and PDF from the templates.
"""
