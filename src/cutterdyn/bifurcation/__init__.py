"""The bifurcation picture in R: equilibrium branches with their Hopf, fold and branch points, the
cycle branches born at every Hopf point with their folds, period doublings, torus and branch
points, the controller design chart over two parameters, and the AUTO-07p cross-check.

Modules
-------
points
    Special points, and the root finder that locates them along a branch.
equilibria
    Equilibrium branches in R, with branch switching.
shooting
    Periodic orbits by single shooting, and their Floquet multipliers.
cycles
    Cycle branches from the Hopf points.
picture
    The whole one-parameter picture of one system.
codim2
    The Hopf curve in two parameters, l1 along it, Bautin points.
chart
    The controller design chart: fold-of-cycles curve, regions, checks by simulation.
crosscheck
    Every point against AUTO-07p's.
auto
    AUTO-07p, driven through its Fortran core.
"""
