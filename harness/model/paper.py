"""The paper's stated numbers (Goel, Wadley, Deshpande; text of sections 3.1-3.2), with where
they stand. Only what the text states: values read off its plots are not used.

Each entry: (figure, quantity, grain, alpha, mu_T) -> (value, quote).
"""
from __future__ import annotations

import math

PHI = {"sphere": 1, "rod2": 2, "rod3": 3, "rod4": 4, "cube8": 1}   # the paper's aspect ratio

STATED = [
    # normal target: "I_T/I0 ~ 1 in all cases" (Fig. 6a)
    {"figure": "fig6", "quantity": "IT_over_I0", "grain": g, "alpha": 90.0, "mu_T": None,
     "value": 1.0, "kind": "approx", "quote": "I_T/I0 ~ 1 in all cases (section 3.1, Fig. 6a)"}
    for g in ("sphere", "rod2", "rod3", "rod4")
] + [
    {"figure": "fig6", "quantity": "JT_y_over_I0", "grain": g, "alpha": 90.0, "mu_T": 0.0,
     "value": 0.0, "kind": "exact", "quote": "mu_T = 0: J_T^y = 0 for all aspect ratios (Fig. 6b)"}
    for g in ("sphere", "rod2", "rod3", "rod4")
] + [
    # inclined 45 deg, frictionless: eq. (3.4)
    {"figure": "fig8", "quantity": q, "grain": g, "alpha": 45.0, "mu_T": 0.0,
     "value": v, "kind": "exact", "quote": "eq. (3.4), alpha = 45 deg, mu_T = 0"}
    for g in ("sphere", "rod2", "rod3", "rod4", "cube8")
    for q, v in (("IT_z_over_I0", 0.5), ("IT_y_over_I0", 0.5), ("IT_over_I0", 1 / math.sqrt(2)))
] + [
    {"figure": "fig8", "quantity": "IT_over_I0", "grain": "sphere", "alpha": 45.0, "mu_T": 1.0,
     "value": 0.76, "kind": "stated", "quote": "I_T/I0 = 0.76 for spherical grains (mu_T = 1)"},
    {"figure": "fig8", "quantity": "IT_over_I0", "grain": "rod4", "alpha": 45.0, "mu_T": 1.0,
     "value": 0.80, "kind": "stated", "quote": "to 0.80 for rod-shaped grains with Phi = 4"},
]

# relations the text states without a number for each side
CUBE_OVER_SPHERE_FRICTION = (1.42, "(I_T^z - I_T^y)/I0 of cubes (n = 8) is 42% above that of "
                                   "spheres at mu_T = 1 (section 3.2, Fig. 8b)")
TRENDS = [
    "normal: J_T^y rises with mu_T and with Phi, mostly between Phi = 1 and 2, flat beyond",
    "45 deg, mu_T = 1: I_T^z > I_T^y for every Phi; I_T^z rises and I_T^y falls with Phi",
    "45 deg: (I_T^z - I_T^y) rises with mu_T and with Phi, little change beyond Phi = 2",
]


def frictionless_split(alpha_deg: float) -> dict:
    """eq. (3.4): with no friction the target takes only the normal momentum,
    I_T = I0 sin(alpha), split I_T^z = I0 sin^2(alpha), I_T^y = I0 sin(alpha) cos(alpha)."""
    a = math.radians(alpha_deg)
    return {"IT_z_over_I0": math.sin(a) ** 2, "IT_y_over_I0": math.sin(a) * math.cos(a),
            "IT_over_I0": math.sin(a)}


def stated(figure: str):
    return [s for s in STATED if s["figure"] == figure]


# section 4.2, what the text says of Figs. 9, 11 and 12 (no number is read off the plots);
# keyed by (grain shape, quantity) as the fracture figures draw them
FRACTURE_STATEMENTS = {
    ("rod3", "IT_over_I0"): (
        "paper: I_T/I0 ~ independent of eps_f below 10%, about 10% below rigid grains;",
        "rises to the rigid value at large eps_f for the two lower vbar0, only ~1.5% at 0.226"),
    ("rod3", "psi"): (
        "paper: psi sigmoidal, ~100% at low eps_f; ~0 above 100% for the two lower vbar0;",
        "still ~30% at eps_f = 200% for vbar0 = 0.226"),
    ("cube8", "IT_over_I0"): ("paper: I_T/I0 decreases slightly as eps_f grows",),
    ("cube8", "psi"): ("paper: psi decreases strongly as eps_f grows",),
    ("rod3", "IT_z_minus_y_over_I0"): (
        "paper: responds to fragmentation more strongly than I_T/I0; decreases with it (rods)",),
    ("cube8", "IT_z_minus_y_over_I0"): (
        "paper: responds to fragmentation more strongly than I_T/I0; increases with it (cubes)",),
}
# the fracture statements that are numbers, marked on the panels: (shape, quantity, vbar0
# (None: every one), eps_f, value, what the text says)
FRACTURE_MARKS = [
    ("rod3", "psi", 0.226, 2.0, 0.30, "paper: psi ~30% at eps_f = 200%, vbar0 = 0.226"),
    ("rod3", "psi", None, 1e-3, 1.0, "paper: psi ~100% at low eps_f (every vbar0)"),
]
RIGID_LIMIT_A1 = ("appendix: the rigid asymptote is reached for d_p/d_b = 1 and Kb_bar = 10; "
                  "(I_T^z - I_T^y)/I0 rises with Kb_bar and falls with d_p/d_b")
