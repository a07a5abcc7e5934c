# AUTO-07p's answers on eleven of its own demos (github auto-07p/auto-07p, demos/), the reference of the
# gallery tests (tests/test_gallery.py) and of benchmarks/bench_gallery.py.
#
# How they were made: AUTO-07p 0.9.2 (Debian) on each demo's own .f90 and c.* files, its equilibrium
# run as the demo's script makes it, then the cycles from every Hopf point with folds reported
# (ILP = 1), ISP = 2, ITMX = 20, UZSTOP at the config's range and the mesh resolved (NTST = 300: on the
# demos' own 10 to 35 intervals the long periods are not resolved, and their points move with NTST;
# on tor, AUTO's folds past T = 40 at NTST = 25 are at other periods than at 100 and 300, which agree).
# Where AUTO's location at the demo's tolerance (EPSS 1e-4 to 1e-5) is off by more than 1e-6, the
# value is AUTO's at EPSL = EPSU = 1e-9, EPSS = 1e-7, checked by the real part of the critical
# eigenvalue (|Re| < 1e-9 at the value given); the note says so.
#
# Left out as AUTO's own spurious points (each checked against the multipliers along the branch):
# the folds and branch points of cycles it reports beside a Hopf point, where the cycle is of zero
# size and a multiplier is 1 by itself (abc, plp, ppp, pp3: e.g. pp3's BPC 0.4589819, 0.5037418,
# 0.5035468, 0.2294057, abc's BPC 0.2041884, 0.2598706, LPC 0.3462085 at HB 0.3462084); ppp's BPCs
# between 0.18 and 0.29 (no multiplier but the one that tends to 1 at both Hopf points comes near 1).
#
# Per demo: the equilibria's special points (type, value of the continuation parameter); the cycle
# families, each by the Hopf point it starts from (either end, where it joins two), with its
# special points (type, value, period) and its end (`range`: a bound of the config's range;
# `hopf`: the Hopf point at value; `homoclinic`: the limit value); `switched`: a family switched onto
# at a special point of one, with its points (its end not compared); `period_max`: cycle points are
# compared up to this period, beyond it they are not: tor's and chu's wiggles toward a saddle-focus
# homoclinic orbit, an infinite sequence of folds (with branch points or period doublings beside
# them) of which AUTO reports a subset that changes with NTST (tor: up to its demo run's last
# period; chu: up to 6, past which AUTO at NTST 100 and 300 disagree on which folds there are).
# A point the engine reports within period_max that AUTO does not is kept only where single shooting
# confirms it (a multiplier at -1, or at +1 for a fold or a branch point).
ab:
  equilibria: [{type: HB, value: 0.1650420453}]
  cycles:
    - {hopf: 0.1650420453, points: [{type: LPC, value: 0.1616961289, period: 7.1137548}],
       end: {type: range, value: 0.25}}
abc:
  equilibria:
    - {type: HB, value: 0.2041845244}
    - {type: HB, value: 0.2298390376, note: "AUTO at EPSS = 1e-5: 0.229835833 (Re = 5.3e-5 there)"}
    - {type: HB, value: 0.2599569722}
    - {type: HB, value: 0.3462083961}
  cycles:
    - hopf: 0.2041845244
      points: [{type: LPC, value: 0.2136973573, period: 7.6110402}, {type: LPC, value: 0.2119032667, period: 8.2891388}]
      end: {type: hopf, value: 0.3462083961}
    - hopf: 0.2298390376
      points: [{type: LPC, value: 0.224962059, period: 6.5255104}]
      end: {type: hopf, value: 0.2599569722}
fhn:
  equilibria: [{type: HB, value: 0.4228176209, note: "AUTO with ISP = 2, ITMX = 20; 0.4227723242 at the demo's own settings"}]
  cycles:
    - {hopf: 0.4228176209, points: [{type: LPC, value: 0.4305182367, period: 16.626758}],
       end: {type: range, value: 0.0}}
lrz:
  equilibria:
    - {type: BP, value: 0.99999994}
    - {type: HB, value: 24.73684368}
    - {type: HB, value: 24.73684368}
  cycles:
    - {hopf: 24.73684368, points: [], end: {type: homoclinic, value: 13.92655741}}
    - {hopf: 24.73684368, points: [], end: {type: homoclinic, value: 13.92655741}}
plp:
  equilibria: [{type: HB, value: 3.499953012}, {type: HB, value: 4.650459052}]
  cycles:
    - hopf: 3.499953012
      points: [{type: LPC, value: 2.759687223, period: 10.006394}, {type: LPC, value: 5.007840397, period: 5.6765779}]
      end: {type: hopf, value: 4.650459052}
pp2:
  equilibria:
    - {type: BP, value: 0.599999998}
    - {type: BP, value: 0.8219043496}
    - {type: LP, value: 0.8329293222}
    - {type: HB, value: 0.6715938472}
  cycles:
    - {hopf: 0.6715938472, points: [], end: {type: homoclinic, value: 0.7080728075}}
ppp:
  equilibria:
    - {type: BP, value: 0.549999999}
    - {type: LP, value: 0.5645959091}
    - {type: BP, value: 0.3684695317, note: "AUTO at EPSS = 1e-7; 0.3684518677 at the demo's EPSS"}
    - {type: HB, value: 0.2923570168, note: "AUTO at EPSS = 1e-7; 0.2923313563 at the demo's EPSS (Re = 4.1e-6 there)"}
    - {type: HB, value: 0.1790234453, note: "AUTO at EPSS = 1e-7; 0.1790234356 at the demo's EPSS"}
  cycles:
    - {hopf: 0.2923570168, points: [], end: {type: hopf, value: 0.1790234453}}
pp3:
  equilibria:
    - {type: BP, value: 0.749999999}
    - {type: HB, value: 0.4596001108}
    - {type: BP, value: 0.3193402608}
    - {type: HB, value: 0.1064150612}
    - {type: HB, value: 0.5038349652}
    - {type: HB, value: 0.2293569728}
  cycles:
    - {hopf: 0.4596001108, points: [{type: BPC, value: 0.301234884, period: 8.2762312}],
       end: {type: hopf, value: 0.1064150612}}
    - {hopf: 0.5038349652, points: [{type: BPC, value: 0.3012348964, period: 8.2762313}],
       end: {type: hopf, value: 0.2293569728}}
phs:
  equilibria: [{type: HB, value: 0.0, note: "AUTO at the demo's settings: -3.0e-9 (EPSS = 1e-4); exactly 0, where the trace -p vanishes"}]
  cycles:
    # c.phs.2 (ILP = 0): the family at p = 0 (|p| < 6e-9 at every point) up to period 1.02e8,
    # max u1 -> 1, the saddle; the vertical family of a conservative system, so no folds.
    - {hopf: 0.0, points: [], end: {type: homoclinic, value: 0.0}}
tor:
  equilibria: [{type: HB, value: -0.589336508}, {type: BP, value: -0.5000000001}]
  period_max: 42.66
  cycles:
    - hopf: -0.589336508
      points:
        - {type: LPC, value: -0.5843347973, period: 8.4264728}
        - {type: BPC, value: -0.587029027, period: 8.6896711}
        - {type: LPC, value: -0.832514166, period: 19.41582}
        - {type: BPC, value: -0.8324380308, period: 19.63653}
        - {type: BPC, value: -0.7875928206, period: 29.311133}
        - {type: LPC, value: -0.7875903342, period: 29.373619}
        - {type: LPC, value: -0.7998991959, period: 39.366368}
        - {type: BPC, value: -0.7998991658, period: 39.381242}
      end: {type: homoclinic, value: -0.7975, note: "the Shilnikov wiggles settle near -0.79752 (AUTO at NTST 100 and 300)"}
  switched:
    # The family through the first branch point of cycles (the demo's r3, ISW = -1 from BP1), which
    # breaks the symmetry x -> -x, with its torus bifurcation.
    - from: {type: BPC, value: -0.587029027}
      points:
        - {type: NS, value: -0.59165022, period: 8.7942}
        - {type: PD, value: -0.61495526, period: 9.2663}
        - {type: LPC, value: -0.76040694, period: 13.9122}
        - {type: LPC, value: -0.71884211, period: 18.9071}
        - {type: LPC, value: -0.73163586, period: 23.9169}
        - {type: LPC, value: -0.7281538, period: 28.9256}
        - {type: LPC, value: -0.72916328, period: 33.9335}
        - {type: LPC, value: -0.72887749, period: 38.9418}
chu:
  equilibria:
    - {type: BP, value: 0.0}
    - {type: BP, value: 0.0}
    - {type: HB, value: 6.80434006, note: "AUTO with ISP = 2, ITMX = 20; 6.804433745 at the demo's settings (Re = 9.0e-6 there)"}
  period_max: 6.0
  cycles:
    - hopf: 6.80434006
      points:
        - {type: PD, value: 8.195991922, period: 2.283547}
        - {type: LPC, value: 11.67268311, period: 3.473326}
        - {type: LPC, value: 10.90219777, period: 4.6315939}
        - {type: LPC, value: 11.12083608, period: 5.8615626}
      end: {type: homoclinic, value: 11.0784}
