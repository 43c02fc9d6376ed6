#!/usr/bin/env python3
"""Roll-damping components of an independent implementation of Ikeda's method, the PyPI
package rolldecay-estimators 0.6.0 (Martin Alexandersson, MIT licence), on the hull forms
heelwave cuts from its meshes, for the comparison test `tests/roll_damping.rs`.

Input:  tests/data/ikeda/forms.json (written by the ignored test `dump_forms`:
        `cargo test --profile ci --test roll_damping -- --ignored dump_forms`).
Output: tests/data/ikeda/rolldecay_estimators.json (committed; the main test command reads
        it and never runs Python).

The package's `ikeda_speed` imports only with numpy<2, scipy<1.14, pandas<2.3, so run it in a
venv of its own:

    python3 -m venv target/venv-ikeda
    target/venv-ikeda/bin/pip install "numpy<2" "scipy<1.14" "pandas<2.3" rolldecay-estimators==0.6.0
    target/venv-ikeda/bin/python scripts/ikeda_rolldecay.py

What is called, per component (the package's functions, on heelwave's form numbers):
- B_F: ikeda_speed.frictional (Kato + Ikeda's turbulent factor + speed factor), with the
  mesh's wetted surface as Sf;
- B_W: simplified_ikeda.calculate_B_W0 (Kawahara et al. 2011 regression, nondimensional)
  made dimensional, times ikeda_speed.B_W_speed_correction_factor_ikeda;
- B_E0: ikeda_speed.eddy_sections per section times the strip width (heelwave's sections are
  strip midpoints, so the sum is the same midpoint rule heelwave uses), the bilge radius of
  each section by the package's Ikeda.calculate_R_b formula on the section's own draught;
  B_E: times the speed reduction of Ikeda.calculate_B_E, (0.04 ωL/U)²/(1 + (0.04 ωL/U)²);
- B_L: ikeda_speed.hull_lift;
- B_BKN, B_BKH: ikeda_speed.bilge_keel (per metre) times the keel length.
"""
import json
import os
import sys

import numpy as np
from rolldecayestimators import ikeda_speed, simplified_ikeda

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FORMS = os.path.join(ROOT, "tests", "data", "ikeda", "forms.json")
OUT = os.path.join(ROOT, "tests", "data", "ikeda", "rolldecay_estimators.json")

RHO = 1025.0
G = 9.81
NU = 1.1883e-6  # sea water at 15 degC, ITTC 7.5-02-01-03 (heelwave's roll_damping::SEA_WATER_NU)
OMEGAS = [0.4, 0.6, 0.8]  # rad/s
SPEEDS = [0.0, 5.0]  # m/s
PHI_A = np.deg2rad(10.0)
KEEL_LENGTH_SHARE = 0.3  # keels over 30 % of Lpp
KEEL_BREADTH_SHARE = 0.02  # keel breadth 2 % of the beam (Kawahara's range 0.01-0.06)


def bilge_radius(beam, draft, sigma):
    """The package's Ikeda.calculate_R_b formula, on one section."""
    h = beam / (2 * draft)
    sigma = min(sigma, 0.99)
    r = 2 * draft * np.sqrt(max(h * (sigma - 1) / (np.pi - 4), 0.0))
    if h >= 1 and r / draft > 1:
        r = draft
    if h < 1 and r / draft > h:
        r = beam / 2
    return r


def components(f, w, u):
    lpp, beam, d, cb, cm = f["lpp_m"], f["beam_m"], f["draft_m"], f["cb"], f["cm"]
    og, vol, sf = f["og_m"], f["volume_m3"], f["wetted_area_m2"]
    b_f = ikeda_speed.frictional(w=w, fi_a=PHI_A, V=u, B=beam, d=d, OG=og, ra=RHO, Cb=cb,
                                 L=lpp, visc=NU, Sf=sf)
    w_hat = w * np.sqrt(beam / (2 * G))
    bw0_hat = simplified_ikeda.calculate_B_W0(BD=beam / d, CB=cb, CMID=cm, OGD=og / d,
                                             OMEGAHAT=w_hat)
    b_w0 = bw0_hat * RHO * vol * beam ** 2 / np.sqrt(beam / (2 * G))
    b_w = b_w0 * ikeda_speed.B_W_speed_correction_factor_ikeda(w=w, V=u, d=d, g=G)
    secs = np.array(f["sections"])
    amax = secs[:, 3].max()
    keep = (secs[:, 3] > 1e-3 * amax) & (secs[:, 1] > 0) & (secs[:, 2] > 0)
    dx, bs, ts, ss = secs[keep].T
    _, a1, a3, sigma, h = ikeda_speed.calculate_sectional_lewis(B_s=bs, T_s=ts, S_s=ss)
    b_e0 = 0.0
    for i in range(len(bs)):
        r = bilge_radius(bs[i], ts[i], sigma[i])
        per_m = ikeda_speed.eddy_sections(bwl=np.array([bs[i]]), a_1=np.array([a1[i]]),
                                          a_3=np.array([a3[i]]), sigma=np.array([sigma[i]]),
                                          H0=np.array([h[i]]), Ts=np.array([ts[i]]), OG=og,
                                          R=r, wE=w, fi_a=PHI_A, ra=RHO)
        b_e0 += float(np.ravel(per_m)[0]) * dx[i]
    if u > 0:
        k = (0.04 * w * lpp / u) ** 2
        b_e = b_e0 * k / (1 + k)
    else:
        b_e = b_e0
    b_l = ikeda_speed.hull_lift(V=u, B=beam, d=d, OG=og, L=lpp, A=cm * beam * d, ra=RHO)
    lbk, bbk = KEEL_LENGTH_SHARE * lpp, KEEL_BREADTH_SHARE * beam
    r_mid = bilge_radius(beam, d, cm)
    bkn, bkh, bkl, _ = ikeda_speed.bilge_keel(w=w, fi_a=PHI_A, V=u, B=beam, d=d,
                                               A=cm * beam * d, bBK=bbk, R=r_mid, g=G, OG=og,
                                               Ho=beam / (2 * d), ra=RHO)
    return {
        "B_F": float(b_f), "B_W0": float(b_w0), "B_W": float(b_w), "B_E0": float(b_e0),
        "B_E": float(b_e), "B_L": float(b_l), "B_BKN": float(bkn * lbk),
        "B_BKH": float(bkh * lbk), "B_BK_lift": float(bkl),
    }, {"length_m": lbk, "breadth_m": bbk}


def main():
    with open(FORMS) as fh:
        forms = json.load(fh)
    cases = []
    for name, f in forms.items():
        for w in OMEGAS:
            for u in SPEEDS:
                comps, keels = components(f, w, u)
                cases.append({"hull": name, "omega_rad_s": w, "speed_m_s": u,
                              "phi_a_rad": float(PHI_A), "keels": keels,
                              "rolldecay": comps})
    import rolldecayestimators
    out = {
        "provenance": "rolldecay-estimators 0.6.0 (PyPI, MIT licence, M. Alexandersson), "
                      "computed by scripts/ikeda_rolldecay.py on the forms of forms.json "
                      "(heelwave's sections at the equilibrium); numpy " + np.__version__,
        "package_file": rolldecayestimators.__file__.split("site-packages/")[-1],
        "rho": RHO, "g": G, "nu": NU,
        "forms": forms,
        "cases": cases,
    }
    with open(OUT, "w") as fh:
        json.dump(out, fh, indent=1)
    print(f"wrote {OUT}: {len(cases)} cases", file=sys.stderr)


if __name__ == "__main__":
    main()
