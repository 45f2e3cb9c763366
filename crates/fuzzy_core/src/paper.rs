//! The paper's fuzzy controller (section IV.C, Tables 1 and 2): one 5 x 6
//! zero-order Takagi-Sugeno rule base per joint.
//!
//! # Inputs
//!
//! * `e` (rad): the joint's tracking error, five sets BN SN Z SP BP: triangles with
//!   peaks `-E, -E/2, 0, E/2, E` forming a partition of unity; BN and BP are
//!   shoulders (membership 1 beyond `-E` / `E`).
//! * `d` (m): the signed obstacle distance `d = side * clearance`, `d < 0` when the
//!   nearest obstacle is on the *left* of the link (the counter-clockwise side, the
//!   way a positive torque moves it), `d > 0` on the right. Six sets
//!   FL L CL CR R FR: FL a left shoulder (1 for `d <= -Df`, 0 from `-Dm`),
//!   L = triangle(-Df, -Dm, 0), CL = triangle(-Dm, 0, 0) (one-sided, left),
//!   CR = triangle(0, 0, Dm), R = triangle(0, Dm, Df), FR a right shoulder (0 up to
//!   `Dm`, 1 from `Df`). Each side is a partition of unity. At zero clearance the
//!   sign bit of `d` decides (the signed zero rule of [`crate::membership`]): `-0.0`
//!   fires CL only, `+0.0` fires CR only, never the average of the two.
//!
//! # Output
//!
//! The torque command in units of consequent (multiply by the joint's gain K,
//! N m per unit); positive moves the link to the left (counter-clockwise).
//!
//! [`paper_rule_base_with_table`] keeps these inputs and sets and takes another
//! consequent table (a fitted one, say).
//!
//! # Erratum: feed `e_f = q - q_d`
//!
//! With the paper's error `e = q_d - q` (eq. 12) the table as printed drives every
//! joint *away* from its goal: the far-field columns FL and FR output a torque of
//! the sign of `-e`. The table is consistent with its obstacle columns (CL: move
//! right, CR: move left) only if the error input is `e_f = q - q_d`. This module
//! implements Table 2 exactly as printed; callers must feed `e_f = q - q_d`. The
//! table is antisymmetric, `t(-e, -d) = -t(e, d)`, so "flip e" and "flip the output
//! and the side" give identical motion.
//!
//! # Evaluation
//!
//! Product AND and the weighted average (eq. 20). Because both inputs are
//! partitions of unity (split at `d = 0`), at most 4 rules fire with weights
//! summing to 1 and the output is bilinear interpolation of Table 2 over the peak
//! grid. [`PaperFis::eval`] does exactly that: the sign bits of `e` and `d` pick a
//! 3 x 3 quadrant of the table (for `d`: columns FL L CL or CR R FR), the
//! magnitudes locate the cell with one comparison and one multiplication each.
//! [`PaperFis::eval_full`] evaluates all 30 rules; both agree to rounding and are
//! exact at the peaks. Inputs beyond `+-E` and `+-Df` saturate (shoulders), `+-inf`
//! included; a NaN input gives the fallback (default 0).

use crate::error::FuzzyError;
use crate::evaluation::GridEvaluation;
use crate::float::{abs, cast, check_finite, lerp, reaching_inverse, to_f64};
use crate::grid::{check_lengths, SugenoGrid};
use crate::membership::Membership;
use num_traits::Float;

/// Output singleton "left very big".
pub const LVB: f64 = 0.5;
/// Output singleton "left big".
pub const LB: f64 = 0.3;
/// Output singleton "left small".
pub const LS: f64 = 0.1;
/// Output singleton "left very small".
pub const LVS: f64 = 0.001;
/// Output singleton "zero".
pub const Z: f64 = 0.0;
/// Output singleton "right very small".
pub const RVS: f64 = -0.001;
/// Output singleton "right small".
pub const RS: f64 = -0.1;
/// Output singleton "right big".
pub const RB: f64 = -0.3;
/// Output singleton "right very big".
pub const RVB: f64 = -0.5;

/// Labels of the sets of `e`, in row order of [`TABLE_2`].
pub const E_LABELS: [&str; 5] = ["BN", "SN", "Z", "SP", "BP"];
/// Labels of the sets of `d`, in column order of [`TABLE_2`].
pub const D_LABELS: [&str; 6] = ["FL", "L", "CL", "CR", "R", "FR"];

/// Table 2 (= Table 1 in output labels): rows BN..BP of `e`, columns FL..FR of `d`.
pub const TABLE_2: [[f64; 6]; 5] = [
    [LS, RB, RVB, LVB, LB, LB], // BN
    [LS, RVS, RB, LB, LB, LS],  // SN
    [Z, Z, RS, LS, Z, Z],       // Z
    [RS, RB, RB, LB, LVS, RS],  // SP
    [RB, RB, RVB, LVB, LB, RS], // BP
];

/// The paper's rule base for one joint; build it with [`paper_rule_base`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperFis<T> {
    grid: SugenoGrid<T, 5, 6>,
    e_max: T,
    /// Location of `|e|` among its peaks `0, E/2, E`.
    e_axis: Axis<T>,
    d_m: T,
    d_f: T,
    /// Location of `|d|` among its peaks `0, Dm, Df`.
    d_axis: Axis<T>,
    /// `[2 * (e < 0) + (d < 0)][|e| peak 0, E/2, E][|d| peak 0, Dm, Df]`.
    folded: [[[T; 3]; 3]; 4],
    /// Mean of the FL and FR columns, `[(e < 0)][|e| peak 0, E/2, E]`.
    unsensed: [[T; 3]; 2],
}

/// Builds the paper's rule base with error range `E` (rad, the peak of BP), near
/// distance `Dm` (m, the peak of R) and far distance `Df` (m, where FR reaches 1).
///
/// # Errors
/// `NonFinite` / `NotPositive` naming `"E"` or `"Dm"`; `NonFinite { param: "Df" }`;
/// `Unordered { param: "Df", bound_param: "Dm" }` unless `Df > Dm`;
/// `NonFinite` naming `"2/E"`, `"1/Dm"` or `"1/(Df - Dm)"` if a width is too small
/// for its inverse to be finite.
pub fn paper_rule_base<T: Float>(e_max: T, d_m: T, d_f: T) -> Result<PaperFis<T>, FuzzyError> {
    PaperFis::new(e_max, d_m, d_f)
}

/// The paper's partitions (as [`paper_rule_base`]) with another consequent table:
/// `table[i][j]` is the output of rule (row `i` of `e`: BN SN Z SP BP, column `j` of `d`:
/// FL L CL CR R FR), dimensionless like Table 2 (a controller scales it by its gain K).
/// `paper_rule_base_with_table(E, Dm, Df, TABLE_2)` is [`paper_rule_base`] bit for bit.
///
/// # Errors
/// Those of [`paper_rule_base`]; `NonFinite { param: "table" }` for a NaN or infinite entry.
pub fn paper_rule_base_with_table<T: Float>(
    e_max: T,
    d_m: T,
    d_f: T,
    table: [[T; 6]; 5],
) -> Result<PaperFis<T>, FuzzyError> {
    PaperFis::with_table(e_max, d_m, d_f, table)
}

/// Row of Table 2 for the `k`-th peak of `|e|` on the side `negative`.
fn row(negative: bool, k: usize) -> usize {
    if negative {
        2 - k
    } else {
        2 + k
    }
}

/// Column of Table 2 for the `k`-th peak of `|d|` on the side `negative`.
fn col(negative: bool, k: usize) -> usize {
    if negative {
        2 - k
    } else {
        3 + k
    }
}

/// Peaks `0, mid, end` of a magnitude `|x|`, with the start and reciprocal width
/// of each of the two intervals (arrays, so that locating is address arithmetic
/// rather than a select the compiler might turn into a jump).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Axis<T> {
    mid: T,
    base: [T; 2],
    inv: [T; 2],
}

impl<T: Float> Axis<T> {
    /// `inv[1]` is a [`reaching_inverse`] of `end - mid`, so that the fraction
    /// reaches exactly 1 at `end` and saturates beyond it without another test.
    fn new(mid: T, inv_lo: T, inv_hi: T) -> Self {
        Axis {
            mid,
            base: [T::zero(), mid],
            inv: [inv_lo, inv_hi],
        }
    }

    /// Locates a magnitude `x >= 0`: the lower peak's index (0 or 1) and the
    /// fraction towards the next peak, exactly 0 at a peak and exactly 1 from
    /// `end` on. Branch-free: a comparison, two indexed loads, a `min`.
    #[inline(always)]
    fn locate(&self, x: T) -> (usize, T) {
        let i = usize::from(x >= self.mid);
        let t = ((x - self.base[i]) * self.inv[i]).min(T::one());
        (i, t)
    }
}

fn positive<T: Float>(param: &'static str, value: T) -> Result<(), FuzzyError> {
    check_finite(param, value)?;
    if value > T::zero() {
        Ok(())
    } else {
        Err(FuzzyError::NotPositive {
            param,
            value: to_f64(value),
        })
    }
}

fn finite_inverse<T: Float>(param: &'static str, width: T) -> Result<T, FuzzyError> {
    let inv = reaching_inverse(width);
    check_finite(param, inv)?;
    Ok(inv)
}

impl<T: Float> PaperFis<T> {
    /// Same as [`paper_rule_base`].
    ///
    /// # Errors
    /// See [`paper_rule_base`].
    pub fn new(e_max: T, d_m: T, d_f: T) -> Result<Self, FuzzyError> {
        Self::with_table(e_max, d_m, d_f, TABLE_2.map(|r| r.map(cast::<T>)))
    }

    /// Same as [`paper_rule_base_with_table`].
    ///
    /// # Errors
    /// See [`paper_rule_base_with_table`].
    pub fn with_table(e_max: T, d_m: T, d_f: T, table: [[T; 6]; 5]) -> Result<Self, FuzzyError> {
        positive("E", e_max)?;
        positive("Dm", d_m)?;
        check_finite("Df", d_f)?;
        if d_f <= d_m {
            return Err(FuzzyError::Unordered {
                param: "Df",
                value: to_f64(d_f),
                bound_param: "Dm",
                bound: to_f64(d_m),
            });
        }
        let two = T::one() + T::one();
        let half_e = e_max / two;
        let inv_half_e = finite_inverse("2/E", half_e)?;
        let inv_d_m = finite_inverse("1/Dm", d_m)?;
        let inv_d_fm = finite_inverse("1/(Df - Dm)", d_f - d_m)?;
        let zero = T::zero();
        let e_sets = [
            Membership::left_shoulder(-e_max, -half_e)?,
            Membership::triangle(-e_max, -half_e, zero)?,
            Membership::triangle(-half_e, zero, half_e)?,
            Membership::triangle(zero, half_e, e_max)?,
            Membership::right_shoulder(half_e, e_max)?,
        ];
        let d_sets = [
            Membership::left_shoulder(-d_f, -d_m)?,
            Membership::triangle(-d_f, -d_m, zero)?,
            Membership::triangle(-d_m, zero, zero)?,
            Membership::triangle(zero, zero, d_m)?,
            Membership::triangle(zero, d_m, d_f)?,
            Membership::right_shoulder(d_m, d_f)?,
        ];
        let grid = SugenoGrid::new(e_sets, d_sets, table)?;
        let mut folded = [[[zero; 3]; 3]; 4];
        for (q, quadrant) in folded.iter_mut().enumerate() {
            let (en, dn) = (q >= 2, q % 2 == 1);
            for (i, r) in quadrant.iter_mut().enumerate() {
                for (j, v) in r.iter_mut().enumerate() {
                    *v = table[row(en, i)][col(dn, j)];
                }
            }
        }
        let mut unsensed = [[zero; 3]; 2];
        for (s, side) in unsensed.iter_mut().enumerate() {
            for (k, v) in side.iter_mut().enumerate() {
                let r = &table[row(s == 1, k)];
                *v = (r[0] + r[5]) / two;
            }
        }
        Ok(PaperFis {
            grid,
            e_max,
            e_axis: Axis::new(half_e, inv_half_e, inv_half_e),
            d_m,
            d_f,
            d_axis: Axis::new(d_m, inv_d_m, inv_d_fm),
            folded,
            unsensed,
        })
    }

    /// Sets the value returned for a NaN input (the only case where no rule fires).
    ///
    /// # Errors
    /// `NonFinite { param: "fallback" }`.
    pub fn with_fallback(mut self, fallback: T) -> Result<Self, FuzzyError> {
        self.grid = self.grid.with_fallback(fallback)?;
        Ok(self)
    }

    /// The value returned for a NaN input.
    pub fn fallback(&self) -> T {
        self.grid.fallback()
    }

    /// The underlying 5 x 6 grid (rows [`E_LABELS`], columns [`D_LABELS`]).
    pub fn grid(&self) -> &SugenoGrid<T, 5, 6> {
        &self.grid
    }

    /// The consequent table (rows [`E_LABELS`], columns [`D_LABELS`]): [`TABLE_2`] unless
    /// built with [`paper_rule_base_with_table`].
    pub fn table(&self) -> &[[T; 6]; 5] {
        self.grid.table()
    }

    /// `E` (rad).
    pub fn e_max(&self) -> T {
        self.e_max
    }

    /// `Dm` (m).
    pub fn d_m(&self) -> T {
        self.d_m
    }

    /// `Df` (m).
    pub fn d_f(&self) -> T {
        self.d_f
    }

    /// Controller output for error `e` (rad, `e_f = q - q_d`, see the module's
    /// erratum) and signed distance `d` (m): the fast path (bilinear interpolation
    /// in the quadrant picked by the signs of `e` and `d`). The fallback for NaN.
    /// Cost: two NaN tests, two comparisons and one multiplication per input,
    /// three interpolations.
    #[inline]
    pub fn eval(&self, e: T, d: T) -> T {
        if e.is_nan() || d.is_nan() {
            return self.grid.fallback();
        }
        let (ie, te) = self.e_axis.locate(abs(e));
        let (jd, td) = self.d_axis.locate(abs(d));
        let q =
            &self.folded[usize::from(e.is_sign_negative()) * 2 + usize::from(d.is_sign_negative())];
        let r0 = lerp(q[ie][jd], q[ie][jd + 1], td);
        let r1 = lerp(q[ie + 1][jd], q[ie + 1][jd + 1], td);
        lerp(r0, r1, te)
    }

    /// Like [`eval`](Self::eval), but `None` for a NaN input.
    #[inline]
    pub fn eval_checked(&self, e: T, d: T) -> Option<T> {
        if e.is_nan() || d.is_nan() {
            None
        } else {
            Some(self.eval(e, d))
        }
    }

    /// All 30 rules evaluated (eq. 20 in full, no fast path).
    #[inline]
    pub fn eval_full(&self, e: T, d: T) -> T {
        self.grid.eval_full(e, d)
    }

    /// Memberships' products for all 30 rules, weight sum and output (full).
    pub fn eval_with_weights(&self, e: T, d: T) -> GridEvaluation<T, 5, 6> {
        self.grid.eval_with_weights(e, d)
    }

    /// Output when no obstacle is sensed: the mean of the FL and FR columns,
    /// interpolated over `e`, so neither side is favoured. The fallback for NaN.
    #[inline]
    pub fn eval_unsensed(&self, e: T) -> T {
        if e.is_nan() {
            return self.grid.fallback();
        }
        let (ie, te) = self.e_axis.locate(abs(e));
        let u = &self.unsensed[usize::from(e.is_sign_negative())];
        lerp(u[ie], u[ie + 1], te)
    }

    /// Element-wise [`eval`](Self::eval): `out[k] = eval(e[k], d[k])`.
    ///
    /// # Errors
    /// `LengthMismatch` (param `"b"` for `d`, or `"out"`) unless the slices have
    /// the length of `e`.
    pub fn eval_slice(&self, e: &[T], d: &[T], out: &mut [T]) -> Result<(), FuzzyError> {
        check_lengths(e.len(), d.len(), out.len())?;
        for ((y, &x1), &x2) in out.iter_mut().zip(e).zip(d) {
            *y = self.eval(x1, x2);
        }
        Ok(())
    }
}
