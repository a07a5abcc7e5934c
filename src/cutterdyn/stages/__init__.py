"""One thin front end per pipeline rule: read its settings, call the subject code, write its files.

Each module serves one rule (its name), and its imports are the rule's code inputs: the
workflow lists them by following the imports (:mod:`cutterdyn.pipeline.sources`), so changing
the code a rule runs reruns that rule alone. A Snakemake adapter in ``workflow/scripts/`` calls
one function here; so does anyone running a stage from Python.
"""
