//! LU decomposition with partial pivoting of a fixed-size matrix, on the stack.
//!
//! Hand-written instead of `nalgebra::LU` so that the loops have compile-time
//! bounds (fully unrolled for small `N`), the reciprocal pivots are stored for the
//! solves, and a zero or non-finite pivot is reported as singular.

use nalgebra::SMatrix;
#[cfg(test)]
use nalgebra::SVector;

/// `P A = L U` of an `N x N` matrix, stored column-major as plain arrays so that
/// the compile-time-bounded loops carry no bounds checks.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Lu<const N: usize> {
    /// `lu[j][i]`: `L_ij` (unit diagonal not stored) for `i > j`, `U_ij / U_jj` for
    /// `i < j` (the diagonal entry is left as `U_jj`, unused by the solves).
    lu: [[f64; N]; N],
    /// `1 / U_kk`.
    inv_diag: [f64; N],
    /// Row `i` of `P b` is row `perm[i]` of `b`.
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factor `m`; `None` when a pivot is zero or not finite (singular matrix).
    #[cfg(test)]
    pub(crate) fn factor(m: SMatrix<f64, N, N>) -> Option<Self> {
        Self::factor_shifted(&(-m), 0.0)
    }

    /// Factor `W = shift I - jac`; `None` when a pivot is zero or not finite.
    #[inline]
    #[allow(clippy::needless_range_loop)] // index loops with compile-time bounds, on purpose
    pub(crate) fn factor_shifted(jac: &SMatrix<f64, N, N>, shift: f64) -> Option<Self> {
        let mut a: [[f64; N]; N] = jac.data.0;
        for (j, col) in a.iter_mut().enumerate() {
            for v in col.iter_mut() {
                *v = -*v;
            }
            col[j] += shift;
        }
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        let mut inv_diag = [0.0f64; N];
        for k in 0..N {
            let mut p = k;
            let mut pmax = a[k][k].abs();
            for i in k + 1..N {
                let v = a[k][i].abs();
                if v > pmax {
                    pmax = v;
                    p = i;
                }
            }
            // `!(pmax > 0)` also catches NaN.
            if !(pmax > 0.0 && pmax.is_finite()) {
                return None;
            }
            if p != k {
                perm.swap(k, p);
                for col in a.iter_mut() {
                    col.swap(k, p);
                }
            }
            let inv = 1.0 / a[k][k];
            inv_diag[k] = inv;
            // multipliers, zero at and above the diagonal: the column updates are
            // then fixed-length loops (unrolled, vectorised) that leave rows <= k alone
            let mut lk = [0.0f64; N];
            for i in k + 1..N {
                lk[i] = a[k][i] * inv;
                a[k][i] = lk[i];
            }
            for col in a.iter_mut().skip(k + 1) {
                let akj = col[k];
                for i in 0..N {
                    col[i] -= lk[i] * akj;
                }
            }
        }
        // Pre-scale the strict upper triangle by the reciprocal pivots (column `j`
        // of `U` times `1 / U_jj`): the back substitution then updates with the
        // unscaled `x_j`, one multiplication fewer on its serial dependency chain.
        for (j, col) in a.iter_mut().enumerate() {
            let d = inv_diag[j];
            for i in 0..j {
                col[i] *= d;
            }
        }
        Some(Self {
            lu: a,
            inv_diag,
            perm,
        })
    }

    /// `A^-1 b` on plain arrays.
    #[inline(always)]
    pub(crate) fn solve_array(&self, rhs: &[f64; N]) -> [f64; N] {
        let mut x: [f64; N] = std::array::from_fn(|i| rhs[self.perm[i]]);
        for j in 0..N {
            let xj = x[j];
            let col = &self.lu[j];
            for i in j + 1..N {
                x[i] -= col[i] * xj;
            }
        }
        for j in (0..N).rev() {
            let xj = x[j];
            let col = &self.lu[j];
            for i in 0..j {
                x[i] -= col[i] * xj;
            }
        }
        for j in 0..N {
            x[j] *= self.inv_diag[j];
        }
        x
    }

    /// `A^-1 b`.
    #[cfg(test)]
    pub(crate) fn solve(&self, b: SVector<f64, N>) -> SVector<f64, N> {
        SVector::from(self.solve_array(&b.data.0[0]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix4, Vector4};

    #[test]
    fn solves_like_nalgebra_and_needs_pivoting() {
        // a[0][0] = 0 forces a row interchange.
        let a = Matrix4::new(
            0.0, 2.0, -1.0, 3.0, //
            4.0, 1.0, 0.5, -2.0, //
            -1.0, 3.0, 7.0, 0.0, //
            2.0, -5.0, 1.0, 9.0,
        );
        let b = Vector4::new(1.0, -2.0, 0.5, 3.0);
        let x = Lu::factor(a).expect("regular").solve(b);
        let x_ref = a.lu().solve(&b).expect("regular");
        assert!((x - x_ref).norm() < 1e-14, "{x} vs {x_ref}");
        assert!((a * x - b).norm() < 1e-13);
    }

    #[test]
    fn singular_and_nan_are_reported() {
        let a = Matrix4::new(
            1.0, 2.0, 3.0, 4.0, //
            2.0, 4.0, 6.0, 8.0, //
            0.0, 1.0, 0.0, 1.0, //
            1.0, 0.0, 0.0, 0.0,
        );
        assert!(Lu::factor(a).is_none());
        assert!(Lu::factor(Matrix4::<f64>::zeros()).is_none());
        let mut n = Matrix4::<f64>::identity();
        n[(0, 0)] = f64::NAN;
        assert!(Lu::factor(n).is_none());
    }
}
