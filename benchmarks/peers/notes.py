"""The fixed prose of the Peers section: what is compared and the caveats."""


def text(sim_agree):
    why = (
        "They agree to rounding for as long as both take the same branches; they drift "
        "apart where a tiny difference flips a discrete decision (which obstacle is nearest, "
        "the side of the nearest obstacle, a clearance crossing d_a) and, after that, as "
        "any two integrations of a closed loop with a torque that jumps when the nearest "
        "obstacle changes side do. Sources of the tiny differences: floating-point "
        "evaluation order (pyfuzzy's FIS is the bilinear fast path of SPEC 3, the numpy one "
        "evaluates all 30 rules; M^-1 in closed form vs np.linalg.solve), and arm_dyn's "
        "closed-form box distance vs the numpy one."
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
        "- **Threads:** ferrifuzz's `compute_batch` runs on all cores; the core count is given "
        "above. The other rows are single-threaded unless noted.",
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
