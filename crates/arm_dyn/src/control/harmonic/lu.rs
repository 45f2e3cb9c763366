//! The Kim-Khosla density solve's LU factorisation, bit-identical to nalgebra's and faster.
//!
//! [`solve`] gives exactly the bits of `a.clone().lu().solve(rhs)` (nalgebra 0.34's
//! `LU::new`: partial pivoting on the first largest `|a_ri|`, a column without a non-zero
//! entry skipped, the pivot column scaled by `1 / a_ii`, then the rank-one update
//! `a_rk <- a_rk + (-a_ik) a_ri` of the trailing block), because it performs the same
//! floating-point operations on every element in the same order; only the loop structure
//! differs. nalgebra updates one strided column view at a time through its generic
//! `axpy`; here the matrix is one column-major slice and each trailing column's update is
//! a contiguous slice loop the compiler vectorises. The triangular solves are nalgebra's
//! own, on the factor matrix.
//!
//! Rust never contracts `x + a * y` into a fused multiply-add, so the products and sums
//! round exactly as nalgebra's do. The cross-check against nalgebra is in the tests below
//! (random, pivoting-heavy, rank-deficient and zero-column matrices, bit for bit).
//!
//! Cost: `2 n^3 / 3` flops, as before; allocates the factor matrix (`n^2` floats).

use nalgebra::{DMatrix, DVector};

/// The LU factors of a square matrix in nalgebra's layout: unit-lower `L` below the
/// diagonal and `U` on and above it, column-major, and the row swaps `(i, piv)` in the
/// order they were made.
pub(crate) struct Factors {
    lu: DMatrix<f64>,
    swaps: Vec<(usize, usize)>,
}

/// Factors `a` (square) exactly as `nalgebra::LU::new(a.clone())` does (module docs).
pub(crate) fn factor(a: &DMatrix<f64>) -> Factors {
    let n = a.nrows();
    debug_assert_eq!(n, a.ncols());
    let mut m: Vec<f64> = a.as_slice().to_vec();
    let mut swaps = Vec::new();
    for i in 0..n {
        // icamax over rows i.. of column i: the first largest |a_ri|.
        let col = &m[i * n..(i + 1) * n];
        let mut piv = i;
        let mut best = col[i].abs();
        for (r, v) in col.iter().enumerate().skip(i + 1) {
            let v = v.abs();
            if v > best {
                best = v;
                piv = r;
            }
        }
        let diag = col[piv];
        if diag == 0.0 {
            continue;
        }
        if piv != i {
            swaps.push((i, piv));
            for k in 0..n {
                m.swap(k * n + i, k * n + piv);
            }
        }
        let inv_diag = 1.0 / diag;
        for v in &mut m[i * n + i + 1..(i + 1) * n] {
            *v *= inv_diag;
        }
        // Trailing update, column by column: a_rk = (-a_ik) * a_ri + a_rk for r > i.
        let (head, tail) = m.split_at_mut((i + 1) * n);
        let coeffs = &head[i * n + i + 1..(i + 1) * n];
        for col_k in tail.chunks_exact_mut(n) {
            let a = -col_k[i];
            for (y, &x) in col_k[i + 1..].iter_mut().zip(coeffs) {
                *y += a * x;
            }
        }
    }
    Factors {
        lu: DMatrix::from_vec(n, n, m),
        swaps,
    }
}

impl Factors {
    /// `A^-1 b` as `nalgebra::LU::solve` computes it (row swaps, unit-lower then upper
    /// triangular solve); `None` when `U` has a zero on its diagonal.
    pub(crate) fn solve(&self, b: &DVector<f64>) -> Option<DVector<f64>> {
        let mut x = b.clone();
        for &(i, piv) in &self.swaps {
            x.swap_rows(i, piv);
        }
        let _ = self.lu.solve_lower_triangular_with_diag_mut(&mut x, 1.0);
        self.lu.solve_upper_triangular_mut(&mut x).then_some(x)
    }
}

/// `a.clone().lu().solve(b)`, bit for bit (module docs).
pub(crate) fn solve(a: &DMatrix<f64>, b: &DVector<f64>) -> Option<DVector<f64>> {
    factor(a).solve(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small xorshift generator: values uniform in [0, 1).
    struct Rng(u64);
    impl Rng {
        fn next_f64(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    fn check(a: &DMatrix<f64>, b: &DVector<f64>) {
        let theirs = a.clone().lu();
        let ours = factor(a);
        let n = a.nrows();
        // The factor matrix itself: L below the diagonal, U on and above it.
        let (l, u) = (theirs.l(), theirs.u());
        for c in 0..n {
            for r in 0..n {
                let want = if r > c { l[(r, c)] } else { u[(r, c)] };
                assert_eq!(
                    ours.lu[(r, c)].to_bits(),
                    want.to_bits(),
                    "entry ({r}, {c}) of {n}x{n}"
                );
            }
        }
        match (theirs.solve(b), ours.solve(b)) {
            (Some(x), Some(y)) => assert_eq!(bits(x.as_slice()), bits(y.as_slice())),
            (None, None) => {}
            (x, y) => panic!(
                "solvability differs: nalgebra {:?}, ours {:?}",
                x.is_some(),
                y.is_some()
            ),
        }
    }

    #[test]
    fn factors_and_solutions_are_nalgebras_bit_for_bit() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for n in [1, 2, 3, 5, 8, 17, 64, 131] {
            for kind in 0..4 {
                let mut a = DMatrix::from_fn(n, n, |_, _| rng.next_f64() * 2.0 - 1.0);
                match kind {
                    // Diagonally dominant like the panel matrix (pi on the diagonal).
                    0 => a.fill_diagonal(core::f64::consts::PI),
                    // Tiny diagonal: a swap at nearly every step.
                    1 => a.fill_diagonal(1e-3),
                    // Rank deficient: a repeated row and a zero column.
                    2 if n > 2 => {
                        let row = a.row(0).clone_owned();
                        a.set_row(n - 1, &row);
                        a.column_mut(1).fill(0.0);
                    }
                    // Ties in |a_ri|: the first largest must win.
                    _ => a.apply(|x| *x = (*x * 4.0).round() / 4.0),
                }
                let b = DVector::from_fn(n, |_, _| rng.next_f64() - 0.5);
                check(&a, &b);
            }
        }
    }
}
