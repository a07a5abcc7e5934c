"""The bifurcation picture in R: equilibrium branches with their Hopf, fold and branch points, the
cycle branches born at every Hopf point with their folds, period doublings, torus and branch
points, the controller design chart over two parameters, and the AUTO-07p cross-check.

Modules
-------
points
    Special points, and the root finder that locates them along a branch.
continuation
    The one pseudo-arclength engine every branch is followed by.
equilibrium_curve, equilibria
    An equilibrium branch's defining system; the branch in R, its points located, branch switching.
collocation, condensation, floquet
    Periodic orbits by orthogonal collocation, the condensed Jacobian, the Floquet multipliers.
orbit_state, orbit_continuation, orbit_ends, cycle_switching
    Cycle branches by collocation: their points and tests, the continuation, the ends, the
    switches at branch points and period doublings.
shooting, cycles, cycle_ends
    Periodic orbits by single shooting, the second route, and their branches and ends.
hopf_cycles, first_fold, large_cycle
    The cycles born at a Hopf point; the first fold located cheaply; whether a large cycle is stable.
picture
    The whole one-parameter picture of one system.
branch_crossings
    Every crossing on every equilibrium branch the continuation reaches (``cutterdyn hopf``).
codim2
    The Hopf curve in two parameters, l1 along it, Bautin points.
chart, chart_study
    The controller design chart: fold-of-cycles curve, regions, checks by simulation; over any axes.
auto, auto_drive
    AUTO-07p, driven through its Fortran core; run on a model as our continuation ran it.
crosscheck
    Every point against AUTO-07p's.
"""
