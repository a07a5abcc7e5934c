"""Linear stability of the equilibria, eqs (18)–(32) of the paper.

Modules
-------
hurwitz
    The Hurwitz matrix and determinants, eq (21).
numeric
    The lambdified Jacobian, characteristic polynomial and Newton's method of a model.
equilibria
    Equilibrium search, and the equilibrium followed along R.
crossings
    Hopf and static crossings in R, transversality, the conditions of eqs (22)/(32).
"""
