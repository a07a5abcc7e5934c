"""Regenerate ``auto_picture_printed_Kn0.json``: AUTO-07p's picture of the printed controlled model
at the eig_T35 parameters, Kc = 1.5, Kn = 0, over R in [0.01, 0.2] (as the default run's cross-check
computes it), with the columns the cross-check reads and every second ordinary point.

    python tests/data/make_auto_picture.py
"""

import json
from pathlib import Path

from cutterdyn.bifurcation.auto.runner import AutoRunner
from cutterdyn.bifurcation.auto_drive import auto_picture
from cutterdyn.bifurcation.picture import equilibrium_picture
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.derivation.results import derive_all
from cutterdyn.nonlinear.lyapunov import MultilinearForms
from cutterdyn.parameters import parameter_vector

EIG_T35 = dict(R=0.09, L=2.3e-3, H=6.2e-5, K=3975.291472887015, J1=198.47518558082447, J2=198.75574364782648,
               psi_f=3.8, C=-9.872109240793861, kappa=0.0, gamma=-261.99045013603154, chi=10.0, T_L=0.0, u_d=0.0,
               u_q=0.0, Kc=1.5, Kn=0.0)
KEEP = ("PAR(1)", "PAR(20)", "PAR(21)", "PERIOD", "U(1)", "U(2)", "U(3)", "U(4)")


def _points(branch) -> list[dict]:
    out = []
    for k, q in enumerate(branch.points):
        if q.type == 0 and k % 2 and k != len(branch.points) - 1:
            continue
        out.append({"branch": q.branch, "point": q.point, "type": q.type, "label": q.label, "stable": q.stable,
                    "values": {c: q.values[c] for c in KEEP if c in q.values}})
    return out


def main() -> None:
    m = derive_all().models[("printed", "controlled")]
    p = parameter_vector(EIG_T35)
    eqs = equilibrium_picture(LinearModel(m), p, (0.01, 0.2), MultilinearForms(m))
    auto = auto_picture(AutoRunner(), m, p, eqs, (0.01, 0.2))
    data = {"parameters": EIG_T35, "R_range": [0.01, 0.2],
            "equilibria": [_points(b) for b in auto.equilibria],
            "cycles": []}
    stored: list = []  # a branch met from two Hopf points is stored once
    for hb, b in auto.cycles:
        same = next((c for c, o in stored if o is b), None)
        if same is not None:
            same["R"].append(hb.R)
        else:
            stored.append(({"R": [hb.R], "points": _points(b)}, b))
            data["cycles"].append(stored[-1][0])
    out = Path(__file__).with_name("auto_picture_printed_Kn0.json")
    out.write_text(json.dumps(data, separators=(",", ":")) + "\n")
    print(out, out.stat().st_size, "bytes")


if __name__ == "__main__":
    main()
