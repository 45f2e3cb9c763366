//! Partition-of-unity detection: the fast path of [`crate::SugenoGrid`].
//!
//! # The shape detected
//!
//! The sets of one input form a *triangular partition of unity* when, with peaks
//! `p_0 <= p_1 <= ... <= p_{n-1}` (`n >= 2`):
//!
//! * every interior set `i` is a triangle `(p_{i-1}, p_i, p_{i+1})` (a trapezoid
//!   with `b == c` counts as a triangle);
//! * set 0 is a left shoulder `(p_0, p_1)` or a triangle `(l, p_0, p_1)` with any
//!   `l <= p_0`, set `n-1` a right shoulder `(p_{n-2}, p_{n-1})` or a triangle
//!   `(p_{n-2}, p_{n-1}, r)`;
//! * consecutive peaks are distinct, except for at most one pair `p_k == p_{k+1} == 0`:
//!   a *split* at zero, where set `k` ends in a vertical right edge and set `k+1`
//!   starts with a vertical left edge (the paper's CL / CR pair). By the signed zero
//!   rule `-0.0` belongs to set `k` only and `+0.0` to set `k+1` only.
//!
//! Then at most two sets are non-zero at any `x`, adjacent ones, with memberships
//! `1 - f` and `f` for `x = p_i + f (p_{i+1} - p_i)`. A two-input grid over two such
//! partitions fires at most 4 rules whose weights sum to 1, and eq. 20 reduces to
//! bilinear interpolation of the consequent table over the peak grid.
//!
//! Outside `[p_0, p_{n-1}]` a shoulder saturates (membership 1); a triangular end
//! set is still the only non-zero set there, so the output equals the value at the
//! end peak while its membership is positive, and no rule fires once it is 0.
//!
//! # Cost
//!
//! [`Partition::locate`] makes `n` comparisons (branch-free count for the interior)
//! and one multiplication by a precomputed inverse width; no division.

use crate::membership::Membership;
use num_traits::Float;

/// A detected triangular partition of unity over one input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Partition<T, const N: usize> {
    peaks: [T; N],
    /// `1 / (p_{i+1} - p_i)`; 0 for the split interval and the last slot.
    inv_width: [T; N],
    split: Option<usize>,
    first: Membership<T>,
    last: Membership<T>,
}

/// Where an input falls in a [`Partition`]: set `index` has membership
/// `1 - frac`, set `index + 1` has `frac` (`frac == 0` whenever `index` is the last
/// set, at a peak, or outside the peaks).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location<T> {
    /// The lower of the (at most) two active sets.
    pub index: usize,
    /// Membership of set `index + 1`, in `[0, 1]`.
    pub frac: T,
}

/// Left foot, peak, right foot of a set usable in a partition.
fn feet<T: Float>(m: &Membership<T>) -> Option<(T, T, T)> {
    match *m {
        Membership::Triangle { a, b, c } => Some((a, b, c)),
        Membership::Trapezoid { a, b, c, d } if b == c => Some((a, b, d)),
        Membership::LeftShoulder { a, b } => Some((T::neg_infinity(), a, b)),
        Membership::RightShoulder { a, b } => Some((a, b, T::infinity())),
        _ => None,
    }
}

impl<T: Float, const N: usize> Partition<T, N> {
    /// Detects whether `sets` (in this order) form a triangular partition of unity
    /// as described in the [module docs](self); `None` if not (the engine then
    /// evaluates all rules). The sets are assumed valid.
    pub fn detect(sets: &[Membership<T>; N]) -> Option<Self> {
        if N < 2 {
            return None;
        }
        let mut peaks = [T::zero(); N];
        let mut lefts = [T::zero(); N];
        let mut rights = [T::zero(); N];
        for (i, m) in sets.iter().enumerate() {
            let (l, p, r) = feet(m)?;
            lefts[i] = l;
            peaks[i] = p;
            rights[i] = r;
        }
        // The foot conditions also exclude shoulders facing the wrong way (or in
        // the interior): their infinite foot never equals a (finite) peak.
        let mut split = None;
        let mut inv_width = [T::zero(); N];
        for i in 0..N - 1 {
            // Right foot of set i is the next peak; left foot of set i+1 is this peak.
            if rights[i] != peaks[i + 1] || lefts[i + 1] != peaks[i] {
                return None;
            }
            if peaks[i + 1] == peaks[i] {
                if peaks[i] != T::zero() || split.is_some() {
                    return None;
                }
                split = Some(i);
            } else {
                let inv = T::one() / (peaks[i + 1] - peaks[i]);
                if !(inv.is_finite() && inv > T::zero()) {
                    return None;
                }
                inv_width[i] = inv;
            }
        }
        Some(Partition {
            peaks,
            inv_width,
            split,
            first: sets[0],
            last: sets[N - 1],
        })
    }

    /// The peaks `p_0 ..= p_{n-1}`.
    pub fn peaks(&self) -> &[T; N] {
        &self.peaks
    }

    /// `Some(k)` if sets `k` and `k + 1` split at zero (`p_k == p_{k+1} == 0`).
    pub fn split(&self) -> Option<usize> {
        self.split
    }

    /// Locates `x`; `None` if no set of this input is active (NaN, or beyond a
    /// triangular end set).
    #[inline]
    pub fn locate(&self, x: T) -> Option<Location<T>> {
        let zero = T::zero();
        if let Some(k) = self.split {
            if x == zero {
                // Signed zero rule: -0.0 is the left limit (set k), +0.0 the right.
                let index = if x.is_sign_negative() { k } else { k + 1 };
                return Some(Location { index, frac: zero });
            }
        }
        if x <= self.peaks[0] || x.is_nan() {
            // At or left of the first peak, or NaN: only set 0 can be active. The
            // threshold matches the engines' "fired" test (a normal weight sum).
            return (self.first.eval(x) >= T::min_positive_value()).then_some(Location {
                index: 0,
                frac: zero,
            });
        }
        if x >= self.peaks[N - 1] {
            return (self.last.eval(x) >= T::min_positive_value()).then_some(Location {
                index: N - 1,
                frac: zero,
            });
        }
        // p_0 < x < p_{n-1}: index = number of interior peaks <= x.
        let mut index = 0;
        for p in &self.peaks[1..N - 1] {
            index += usize::from(x >= *p);
        }
        // x >= peaks[index] by construction, so frac >= 0; rounding may reach 1.
        let frac = ((x - self.peaks[index]) * self.inv_width[index]).min(T::one());
        Some(Location { index, frac })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(a: f64, b: f64, c: f64) -> Membership<f64> {
        Membership::triangle(a, b, c).unwrap()
    }

    #[test]
    fn detects_shoulder_ended_partition() {
        let sets = [
            Membership::left_shoulder(-1.0, 0.0).unwrap(),
            tri(-1.0, 0.0, 2.0),
            Membership::right_shoulder(0.0, 2.0).unwrap(),
        ];
        let p = Partition::detect(&sets).unwrap();
        assert_eq!(p.peaks(), &[-1.0, 0.0, 2.0]);
        assert_eq!(p.split(), None);
        assert_eq!(
            p.locate(1.0),
            Some(Location {
                index: 1,
                frac: 0.5
            })
        );
        assert_eq!(
            p.locate(-5.0),
            Some(Location {
                index: 0,
                frac: 0.0
            })
        );
        assert_eq!(
            p.locate(5.0),
            Some(Location {
                index: 2,
                frac: 0.0
            })
        );
        assert_eq!(p.locate(f64::NAN), None);
    }

    #[test]
    fn rejects_overlapping_triangles() {
        let sets = [
            tri(-2.0, -1.0, 0.5),
            tri(-1.0, 0.0, 1.0),
            tri(0.0, 1.0, 2.0),
        ];
        assert!(Partition::detect(&sets).is_none());
    }

    #[test]
    fn rejects_gaussians_and_nonzero_splits() {
        let g = [
            Membership::gaussian(0.0, 1.0).unwrap(),
            Membership::gaussian(1.0, 1.0).unwrap(),
        ];
        assert!(Partition::detect(&g).is_none());
        let s = [tri(0.0, 1.0, 1.0), tri(1.0, 1.0, 2.0)];
        assert!(Partition::detect(&s).is_none());
    }

    #[test]
    fn split_at_zero_follows_sign() {
        let sets = [tri(-1.0, 0.0, 0.0), tri(0.0, 0.0, 1.0)];
        let p = Partition::detect(&sets).unwrap();
        assert_eq!(p.split(), Some(0));
        assert_eq!(p.locate(-0.0).unwrap().index, 0);
        assert_eq!(p.locate(0.0).unwrap().index, 1);
        // Beyond the triangular ends nothing is active.
        assert_eq!(p.locate(-1.0), None);
        assert_eq!(p.locate(1.5), None);
        assert_eq!(
            p.locate(-0.5),
            Some(Location {
                index: 0,
                frac: 0.0
            })
        );
    }
}
