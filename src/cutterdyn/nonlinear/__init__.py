"""Nonlinear analysis at the Hopf points, eqs (24)–(63) of the paper.

Modules
-------
lyapunov
    Multilinear forms, Kuznetsov's l1 and the paper's Ψ of eq (24), l1 as a polynomial in Kn and χ.
second_lyapunov
    The second Lyapunov coefficient l2 at a Bautin point.
normal_form
    The third-order normal form by multiple scales and harmonic balance, eqs (33)–(63).
steps
    The multiple-scales steps as LaTeX.
analysis
    The nonlinear analysis of one scenario: ``lyapunov.csv`` and ``normal_form.json``.
"""
