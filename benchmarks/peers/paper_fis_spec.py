"""The paper's 5 x 6 zero-order Takagi-Sugeno rule base (docs/design.md section 3), as data.

Every implementation in this benchmark (pyfuzzy, the numpy reference and each peer)
is built from these constants, so they all describe the same controller:

* e sets BN SN Z SP BP: a triangular partition of unity with peaks -E, -E/2, 0, E/2, E;
  BN and BP are shoulders (membership 1 beyond -E / +E).
* d sets FL L CL CR R FR: FL a left shoulder (1 for d <= -Df, 0 from -Dm),
  L = tri(-Df, -Dm, 0), CL = tri(-Dm, 0, 0), CR = tri(0, 0, Dm), R = tri(0, Dm, Df),
  FR a right shoulder (0 up to Dm, 1 from Df). CL and CR both peak at d = 0; pyfuzzy
  lets the sign bit decide there (-0.0 is left). No peer can express that, so every
  comparison grid avoids d = 0 exactly (see ``grids.py``).
* Product AND, weighted average (eq. 20). Consequents: Table 2, rows BN..BP,
  columns FL..FR.
"""

# Joint 1's ranges (docs/design.md section 3): E rad, Dm and Df m.
E = 1.5
DM = 0.05
DF = 0.15

E_LABELS = ("BN", "SN", "Z", "SP", "BP")
D_LABELS = ("FL", "L", "CL", "CR", "R", "FR")

# Output singletons (Table 1 labels) and Table 2 as printed.
SINGLETONS = {
    "LVB": 0.5, "LB": 0.3, "LS": 0.1, "LVS": 0.001, "Z": 0.0,
    "RVS": -0.001, "RS": -0.1, "RB": -0.3, "RVB": -0.5,
}
TABLE_LABELS = (
    ("LS", "RB", "RVB", "LVB", "LB", "LB"),   # BN
    ("LS", "RVS", "RB", "LB", "LB", "LS"),    # SN
    ("Z", "Z", "RS", "LS", "Z", "Z"),         # Z
    ("RS", "RB", "RB", "LB", "LVS", "RS"),    # SP
    ("RB", "RB", "RVB", "LVB", "LB", "RS"),   # BP
)
TABLE = tuple(tuple(SINGLETONS[label] for label in row) for row in TABLE_LABELS)


def e_breakpoints(e_max=E):
    """Each e set as (kind, params): 'left' (0 at b, 1 at/below a), 'tri' (a, b, c),
    'right' (0 at a, 1 at/above b)."""
    h = e_max / 2.0
    return (
        ("left", (-e_max, -h)),
        ("tri", (-e_max, -h, 0.0)),
        ("tri", (-h, 0.0, h)),
        ("tri", (0.0, h, e_max)),
        ("right", (h, e_max)),
    )


def d_breakpoints(d_m=DM, d_f=DF):
    """Each d set as (kind, params), same conventions as :func:`e_breakpoints`."""
    return (
        ("left", (-d_f, -d_m)),
        ("tri", (-d_f, -d_m, 0.0)),
        ("tri", (-d_m, 0.0, 0.0)),
        ("tri", (0.0, 0.0, d_m)),
        ("tri", (0.0, d_m, d_f)),
        ("right", (d_m, d_f)),
    )
