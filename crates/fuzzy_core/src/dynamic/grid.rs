//! [`DynSugenoGrid`]: a [`SugenoGrid`] whose set counts are chosen at run time.

use super::evaluation::DynEvaluation;
use crate::error::FuzzyError;
use crate::grid::SugenoGrid;
use crate::membership::Membership;
use alloc::boxed::Box;
use core::fmt;
use num_traits::Float;

/// Largest number of sets per input that [`DynSugenoGrid::new`] accepts (9 x 9 = 81
/// rules; every size `1..=9` x `1..=9` is compiled in).
pub const GRID_MAX_SETS: usize = 9;

/// The size-erased interface of `SugenoGrid<T, A, B>`: one method per operation,
/// each a direct call of the engine's own.
trait GridEngine<T>: fmt::Debug + Send + Sync {
    fn shape(&self) -> (usize, usize);
    fn sets_a(&self) -> &[Membership<T>];
    fn sets_b(&self) -> &[Membership<T>];
    fn table(&self) -> &[T];
    fn fallback(&self) -> T;
    fn set_fallback(&mut self, fallback: T) -> Result<(), FuzzyError>;
    fn has_fast_path(&self) -> bool;
    fn eval(&self, a: T, b: T) -> T;
    fn eval_checked(&self, a: T, b: T) -> Option<T>;
    fn eval_full(&self, a: T, b: T) -> T;
    fn eval_with_weights(&self, a: T, b: T) -> DynEvaluation<T>;
    fn eval_slice(&self, a: &[T], b: &[T], out: &mut [T]) -> Result<(), FuzzyError>;
    fn boxed_clone(&self) -> Box<dyn GridEngine<T>>;
}

impl<T, const A: usize, const B: usize> GridEngine<T> for SugenoGrid<T, A, B>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    fn shape(&self) -> (usize, usize) {
        (A, B)
    }
    fn sets_a(&self) -> &[Membership<T>] {
        SugenoGrid::sets_a(self)
    }
    fn sets_b(&self) -> &[Membership<T>] {
        SugenoGrid::sets_b(self)
    }
    fn table(&self) -> &[T] {
        SugenoGrid::table(self).as_flattened()
    }
    fn fallback(&self) -> T {
        SugenoGrid::fallback(self)
    }
    fn set_fallback(&mut self, fallback: T) -> Result<(), FuzzyError> {
        *self = SugenoGrid::with_fallback(*self, fallback)?;
        Ok(())
    }
    fn has_fast_path(&self) -> bool {
        SugenoGrid::has_fast_path(self)
    }
    fn eval(&self, a: T, b: T) -> T {
        SugenoGrid::eval(self, a, b)
    }
    fn eval_checked(&self, a: T, b: T) -> Option<T> {
        SugenoGrid::eval_checked(self, a, b)
    }
    fn eval_full(&self, a: T, b: T) -> T {
        SugenoGrid::eval_full(self, a, b)
    }
    fn eval_with_weights(&self, a: T, b: T) -> DynEvaluation<T> {
        let e = SugenoGrid::eval_with_weights(self, a, b);
        DynEvaluation {
            output: e.output,
            weights: e.weights.as_flattened().to_vec(),
            weight_sum: e.weight_sum,
            fired: e.fired,
        }
    }
    fn eval_slice(&self, a: &[T], b: &[T], out: &mut [T]) -> Result<(), FuzzyError> {
        SugenoGrid::eval_slice(self, a, b, out)
    }
    fn boxed_clone(&self) -> Box<dyn GridEngine<T>> {
        Box::new(*self)
    }
}

/// A complete two-input zero-order Takagi-Sugeno rule base, [`SugenoGrid`], with
/// `1..=GRID_MAX_SETS` sets per input chosen at run time.
///
/// Rule `(i, j)` reads "if `a` is `sets_a[i]` and `b` is `sets_b[j]` then
/// `y = table[i * cols + j]`"; product AND and the weighted average of eq. 20, with
/// the bilinear fast path when both inputs' sets are triangular partitions of unity.
/// Every evaluation is one virtual call into the `SugenoGrid<T, A, B>` of the
/// matching size, so results are bit for bit those of that engine (same fallback
/// when no rule fires, never NaN).
///
/// ```
/// use fuzzy_core::{DynSugenoGrid, Membership};
/// let sets = [
///     Membership::left_shoulder(-1.0, 0.0)?,
///     Membership::triangle(-1.0, 0.0, 1.0)?,
///     Membership::right_shoulder(0.0, 1.0)?,
/// ];
/// let table: Vec<f64> = (0..9).map(f64::from).collect(); // y = 3 i + j
/// let g = DynSugenoGrid::new(&sets, &sets, &table)?;
/// assert_eq!(g.shape(), (3, 3));
/// assert!(g.has_fast_path());
/// assert_eq!(g.eval(0.5, -0.5), 5.0);
/// # Ok::<(), fuzzy_core::FuzzyError>(())
/// ```
pub struct DynSugenoGrid<T> {
    engine: Box<dyn GridEngine<T>>,
}

/// The `SugenoGrid<T, A, B>` for `A = sets_a.len()`, `B = sets_b.len()` (both checked
/// by the caller against the literal sizes of [`dispatch`]).
fn build<T, const A: usize, const B: usize>(
    sets_a: &[Membership<T>],
    sets_b: &[Membership<T>],
    table: &[T],
) -> Result<Box<dyn GridEngine<T>>, FuzzyError>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    let sa: [Membership<T>; A] = core::array::from_fn(|i| sets_a[i]);
    let sb: [Membership<T>; B] = core::array::from_fn(|j| sets_b[j]);
    let t: [[T; B]; A] = core::array::from_fn(|i| core::array::from_fn(|j| table[i * B + j]));
    Ok(Box::new(SugenoGrid::new(sa, sb, t)?))
}

/// `match` on the number of columns for a fixed number of rows `$a`.
macro_rules! columns {
    ($a:literal, $nb:expr, $args:tt; $($b:literal)*) => {
        match $nb {
            $($b => build::<T, $a, $b> $args,)*
            len => Err(FuzzyError::Capacity { param: "sets_b", len, capacity: GRID_MAX_SETS }),
        }
    };
}

/// `match` on the number of rows, then on the columns: all 81 sizes.
macro_rules! dispatch {
    ($na:expr, $nb:expr, $args:tt; $($a:literal)*) => {
        match $na {
            $($a => columns!($a, $nb, $args; 1 2 3 4 5 6 7 8 9),)*
            len => Err(FuzzyError::Capacity { param: "sets_a", len, capacity: GRID_MAX_SETS }),
        }
    };
}

impl<T> DynSugenoGrid<T>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    /// Builds the grid: `sets_a` (rows) and `sets_b` (columns) with
    /// `1..=GRID_MAX_SETS` sets each, `table` the consequents row-major,
    /// `table[i * sets_b.len() + j]` for rule (set `i` of `a`, set `j` of `b`). The
    /// fallback is 0. Cost: one heap allocation of the sized engine, plus what
    /// [`SugenoGrid::new`] does (validation, partition detection).
    ///
    /// # Errors
    /// Checked in this order: `Empty { param: "sets_a" | "sets_b" }`,
    /// `Capacity { param: "sets_a" | "sets_b", capacity: GRID_MAX_SETS }`,
    /// `LengthMismatch { param: "table", expected: rows * cols }`, then the errors of
    /// [`SugenoGrid::new`] (an invalid set, `NonFinite { param: "table" }`).
    pub fn new(
        sets_a: &[Membership<T>],
        sets_b: &[Membership<T>],
        table: &[T],
    ) -> Result<Self, FuzzyError> {
        let (na, nb) = (sets_a.len(), sets_b.len());
        if na == 0 {
            return Err(FuzzyError::Empty { param: "sets_a" });
        }
        if nb == 0 {
            return Err(FuzzyError::Empty { param: "sets_b" });
        }
        for (param, len) in [("sets_a", na), ("sets_b", nb)] {
            if len > GRID_MAX_SETS {
                return Err(FuzzyError::Capacity {
                    param,
                    len,
                    capacity: GRID_MAX_SETS,
                });
            }
        }
        if table.len() != na * nb {
            return Err(FuzzyError::LengthMismatch {
                param: "table",
                len: table.len(),
                expected: na * nb,
            });
        }
        let engine = dispatch!(na, nb, (sets_a, sets_b, table); 1 2 3 4 5 6 7 8 9)?;
        Ok(DynSugenoGrid { engine })
    }

    /// Sets the value returned when no rule fires.
    ///
    /// # Errors
    /// `NonFinite { param: "fallback" }`.
    pub fn with_fallback(mut self, fallback: T) -> Result<Self, FuzzyError> {
        self.engine.set_fallback(fallback)?;
        Ok(self)
    }

    /// The value returned when no rule fires.
    pub fn fallback(&self) -> T {
        self.engine.fallback()
    }

    /// `(rows, cols)`: the number of sets of the first and of the second input.
    pub fn shape(&self) -> (usize, usize) {
        self.engine.shape()
    }

    /// Sets of the first input (the table's rows).
    pub fn sets_a(&self) -> &[Membership<T>] {
        self.engine.sets_a()
    }

    /// Sets of the second input (the table's columns).
    pub fn sets_b(&self) -> &[Membership<T>] {
        self.engine.sets_b()
    }

    /// The consequents row-major: `table()[i * cols + j]` for rule `(i, j)`.
    pub fn table(&self) -> &[T] {
        self.engine.table()
    }

    /// `true` if [`eval`](Self::eval) uses the bilinear fast path (both inputs'
    /// sets are triangular partitions of unity, detected at construction).
    pub fn has_fast_path(&self) -> bool {
        self.engine.has_fast_path()
    }

    /// Output for inputs `(a, b)`, as [`SugenoGrid::eval`]: the fast path if
    /// available, else all `rows * cols` rules. The fallback if no rule fires;
    /// never NaN. Cost: one virtual call on top of the engine's.
    #[inline]
    pub fn eval(&self, a: T, b: T) -> T {
        self.engine.eval(a, b)
    }

    /// Like [`eval`](Self::eval), but `None` when no rule fires.
    #[inline]
    pub fn eval_checked(&self, a: T, b: T) -> Option<T> {
        self.engine.eval_checked(a, b)
    }

    /// Output from all rules (eq. 20 in full, no fast path), as
    /// [`SugenoGrid::eval_full`]. The fallback if no rule fires.
    #[inline]
    pub fn eval_full(&self, a: T, b: T) -> T {
        self.engine.eval_full(a, b)
    }

    /// Output, every rule's firing strength `weights[i * cols + j] =
    /// mu_Ai(a) mu_Bj(b)` (full evaluation) and their sum. Allocates the weights.
    pub fn eval_with_weights(&self, a: T, b: T) -> DynEvaluation<T> {
        self.engine.eval_with_weights(a, b)
    }

    /// Element-wise `out[k] = eval(a[k], b[k])`, one virtual call for the whole
    /// batch.
    ///
    /// # Errors
    /// `LengthMismatch` (param `"b"` or `"out"`) unless all three slices have the
    /// length of `a`.
    pub fn eval_slice(&self, a: &[T], b: &[T], out: &mut [T]) -> Result<(), FuzzyError> {
        self.engine.eval_slice(a, b, out)
    }
}

impl<T, const A: usize, const B: usize> From<SugenoGrid<T, A, B>> for DynSugenoGrid<T>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    /// Boxes a grid of any size (also above [`GRID_MAX_SETS`], which only bounds
    /// [`DynSugenoGrid::new`]).
    fn from(grid: SugenoGrid<T, A, B>) -> Self {
        DynSugenoGrid {
            engine: Box::new(grid),
        }
    }
}

impl<T> Clone for DynSugenoGrid<T> {
    fn clone(&self) -> Self {
        DynSugenoGrid {
            engine: self.engine.boxed_clone(),
        }
    }
}

impl<T> fmt::Debug for DynSugenoGrid<T> {
    /// The boxed engine's `Debug`: `SugenoGrid { sets_a: .., table: .., .. }`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&*self.engine, f)
    }
}
