//! The space-time search's grid (module docs of [`super`]): its cells, the labels that
//! name a course's first step, [`Labels`] (one layer's reached cells and their labels) and
//! the rule by which a cell inherits its label from the layer before.

/// Cells either side of the arm's joint angles, and the most layers.
pub const SEARCH_HALF_WIDTH: usize = 24;

/// [`SEARCH_HALF_WIDTH`].
pub(super) const W: usize = SEARCH_HALF_WIDTH;
/// Cells per joint.
pub(super) const N: usize = 2 * W + 1;
/// A cell's label: 0 unreached, `1 + 3 (di + 1) + (dj + 1)` the first step `(di, dj)`.
pub(super) const START: u8 = 10;
/// Predecessor offsets, in the order of the module docs.
pub(super) const STEPS: [(i64, i64); 9] = [
    (0, 0),
    (0, -1),
    (0, 1),
    (-1, 0),
    (-1, -1),
    (-1, 1),
    (1, 0),
    (1, -1),
    (1, 1),
];

/// The label of the first step `(di, dj)` (each in -1..=1): `1 + 3 (di + 1) + (dj + 1)`.
fn label_of(di: i64, dj: i64) -> u8 {
    (1 + 3 * (di + 1) + (dj + 1)) as u8
}

/// The first step `(di, dj)` a label (1..=9) names; [`label_of`]'s inverse.
pub(super) fn step_of(label: u8) -> (i64, i64) {
    let l = i64::from(label) - 1;
    (l / 3 - 1, l % 3 - 1)
}

/// The cell's offset (cells) from the arm's.
pub(super) fn offset(i: usize) -> f64 {
    i as f64 - W as f64
}

/// Side of the stored grid: the search's `N` cells and a border of unreached cells on
/// each side, so that reading a predecessor needs no bounds check.
const SIDE: usize = N + 2;

/// [`STEPS`] as `(row, column)` of a cell's 3 x 3 neighbourhood, the cell at `(1, 1)`.
const PREDECESSORS: [(usize, usize); 9] = {
    let mut p = [(0, 0); 9];
    let mut n = 0;
    while n < 9 {
        p[n] = ((1 + STEPS[n].0) as usize, (1 + STEPS[n].1) as usize);
        n += 1;
    }
    p
};

/// Each label's first step `(di, dj)` as floats ([`step_of`], exact); index 0 and
/// [`START`] are not steps and never read.
const STEP_OF: [[f64; 2]; 10] = {
    let mut t = [[0.0; 2]; 10];
    let mut l = 1;
    while l < 10 {
        let m = l as i64 - 1;
        t[l] = [(m / 3 - 1) as f64, (m % 3 - 1) as f64];
        l += 1;
    }
    t
};

/// One layer's labels: 0 unreached, [`START`] the arm's own cell before the first layer,
/// else `1 + 3 (di + 1) + (dj + 1)` for the first step `(di, dj)` of a course to the cell.
/// Cell `(i, j)` (`0 <= i, j < N`) is stored at `[i + 1][j + 1]`. 2.6 KB.
#[derive(Clone)]
pub(super) struct Labels([[u8; SIDE]; SIDE]);

impl Labels {
    /// No cell reached.
    pub(super) const EMPTY: Self = Self([[0; SIDE]; SIDE]);

    /// Sets cell `(i, j)`'s label.
    #[inline(always)]
    pub(super) fn set(&mut self, i: usize, j: usize, label: u8) {
        self.0[i + 1][j + 1] = label;
    }

    /// The label cell `(i, j)` of layer `k` inherits from its predecessors reached in this
    /// layer (0: none): of their first steps, the one nearest (squared distance, first in
    /// [`STEPS`] order on ties) to the mean step `(i - W, j - W) / k` that reaches the cell
    /// from the start; `mean` is layer `k`'s [`Means`]. Predecessors off the grid read the
    /// unreached border. A label met again is skipped: its distance is the one it had, which
    /// is not below the best (the comparison is strict), so skipping it changes nothing.
    #[inline(always)]
    pub(super) fn inherited(&self, i: usize, j: usize, mean: &Means) -> u8 {
        // The 3 x 3 predecessors in STEPS order: rows i..=i + 2 and columns j..=j + 2 of
        // the stored grid, (i, j) itself at [1][1].
        let row = |r: usize| -> [u8; 3] { [self.0[r][j], self.0[r][j + 1], self.0[r][j + 2]] };
        let rows = [row(i), row(i + 1), row(i + 2)];
        let labels: [u8; 9] = PREDECESSORS.map(|(a, b)| rows[a][b]);
        // None reached (most cells outside the reached set): no label. One label shared by
        // all nine (most cells inside it): that label, the only candidate.
        let first = labels[0];
        if labels.iter().all(|&l| l == first) && first != START {
            return first;
        }
        let (mi, mj) = (mean.0[i], mean.0[j]);
        let mut best: Option<(f64, u8)> = None;
        // Bit l set: label l already met.
        let mut seen = 0u16;
        for label in labels {
            let label = match label {
                0 => continue,
                // A first step: the label names the step from the start to this cell.
                START => label_of(i as i64 - W as i64, j as i64 - W as i64),
                l => l,
            };
            if seen & (1 << label) != 0 {
                continue;
            }
            seen |= 1 << label;
            let [si, sj] = STEP_OF[label as usize];
            let (si, sj) = (si - mi, sj - mj);
            let d = si * si + sj * sj;
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, label));
            }
        }
        best.map_or(0, |(_, l)| l)
    }
}

/// Layer `k`'s mean steps per grid index: `offset(i) / k`, for both joints (computed once
/// per layer rather than twice per cell, the same quotients).
pub(super) struct Means([f64; N]);

impl Means {
    /// Layer `k`'s.
    pub(super) fn of_layer(k: usize) -> Self {
        Self(core::array::from_fn(|i| offset(i) / k as f64))
    }
}
