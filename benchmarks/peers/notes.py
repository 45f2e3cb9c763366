"""The fixed prose of the Peers section: what is compared and the caveats."""


ROUNDING = (
    "floating-point evaluation order: pyfuzzy's FIS is the bilinear fast path of docs/design.md section 3, "
    "the numpy one evaluates all 30 rules; arm_dyn solves M qddot = r in closed form, the "
    "numpy loop with np.linalg.solve; the distance formulas are the same closed forms "
    "written in a different order"
)


def text(sim_agree):
    if sim_agree["max_dq"] < 1e-9:
        why = (
            "The two loops agree to rounding over the whole run (max |q difference| "
            f"{sim_agree['max_dq']:.1e} rad): both sense the same nearest obstacles and sides "
            "at every tick, so no discrete decision flips. The last bits differ because of "
            + ROUNDING + "."
        )
    else:
        first = sim_agree["first_above"]
        why = (
            "The two loops agree to rounding until a tiny difference flips a discrete "
            "decision (which obstacle is nearest, its side, a clearance crossing d_a); after "
            "that they drift apart as any two integrations of a closed loop whose torque "
            "jumps when the nearest obstacle changes side do (|q difference| first above "
            f"1e-9 rad at t = {first[1e-9]} s, above 1e-3 rad at t = {first[1e-3]} s). The "
            "tiny differences come from " + ROUNDING + "."
        )
    return "\n".join([
        "### Notes\n",
        "- **d = 0 is excluded from the FIS grids.** The paper's CL and CR sets both peak at "
        "zero clearance and pyfuzzy lets the sign bit decide (d = -0.0 is left, +0.0 right); "
        "no peer can express that (at d = 0 they fire both and average). The numpy reference "
        "reads the sign bit too and is also compared at d = +-0.0.",
        "- **scikit-fuzzy is Mamdani** (min implication, max aggregation, centroid on a "
        "sampled output universe): it cannot express a Takagi-Sugeno rule base, so it runs the "
        "nearest Mamdani equivalent (same input sets, product AND, each Table 2 singleton "
        "replaced by a narrow triangle of half-width 0.1). Its difference from pyfuzzy is by "
        "design, not an error, and its timings are for that system.",
        "- **Extrapolated** rows (simpful, scikit-fuzzy batch) time N evaluations and scale to "
        "1M: simpful has no batch API; scikit-fuzzy accepts arrays but defuzzifies them one "
        "element at a time in Python.",
        "- **Threads:** pyfuzzy's array calls (from 65,536 elements: the 1M FIS batch and the "
        "100,000-state dynamics batches) and ferrifuzz's `compute_batch` split the work over "
        "all cores (the count is given above); the numpy FIS's one (6 x 5) @ (5 x N) product may "
        "use OpenBLAS's threads, the rest of numpy, pyfuzzylite, simpful, scikit-fuzzy, "
        "Pinocchio's loops, both simulations and every scalar call run on one thread.",
        "- **Scalar calls** are timed in a Python loop over 1,000 distinct (e, d) pairs (20 "
        "for the ms-per-call peers), `for e, d in pairs: f(e, d)`: the loop's own ~30 ns per "
        "iteration is included in every row. Dynamics calls take (2,) float64 arrays and "
        "return new arrays, for pyfuzzy and Pinocchio alike.",
        "- **pyfuzzylite 8.0.6** declares `numpy<2`; it runs here on numpy 2.x (installed "
        "with `--no-deps`) and agrees with pyfuzzy to rounding on the grid. Its output "
        "aggregation is `None` (a plain sum): with `Maximum`, v8 would merge rules that share "
        "a consequent and stop being eq. (20).",
        "- **Pinocchio** has no batch API for one model from Python: its batched rows loop in "
        "Python and copy each result into a preallocated array. Its Coriolis matrix is "
        "compared entry by entry (both use the Christoffel-symbol C for which Mdot - 2C is "
        "skew) and through C qdot.",
        "- **Case 2 trajectories.** " + why,
    ]) + "\n"
