//! LU decomposition with partial pivoting of a fixed-size matrix, on the stack.
//!
//! Hand-written instead of `nalgebra::LU` so that the loops have compile-time
//! bounds (fully unrolled for small `N`), the reciprocal pivots are stored for the
//! solves, and a zero or non-finite pivot is reported as singular.

use nalgebra::{SMatrix, SVector};

/// `P A = L U` of an `N x N` matrix: unit lower `L` below the diagonal, `U` on and
/// above it, row interchanges in `perm`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Lu<const N: usize> {
    lu: SMatrix<f64, N, N>,
    /// At elimination step `k`, row `k` was swapped with row `perm[k] >= k`.
    perm: [usize; N],
    /// `1 / U_kk`.
    inv_diag: [f64; N],
}

impl<const N: usize> Lu<N> {
    /// Factor `a`; `None` when a pivot is zero or not finite (singular matrix).
    #[inline]
    pub(crate) fn factor(mut a: SMatrix<f64, N, N>) -> Option<Self> {
        let mut perm = [0usize; N];
        let mut inv_diag = [0.0f64; N];
        for k in 0..N {
            let mut p = k;
            let mut pmax = a[(k, k)].abs();
            for i in k + 1..N {
                let v = a[(i, k)].abs();
                if v > pmax {
                    pmax = v;
                    p = i;
                }
            }
            // `!(pmax > 0)` also catches NaN.
            if !(pmax > 0.0 && pmax.is_finite()) {
                return None;
            }
            perm[k] = p;
            if p != k {
                for j in 0..N {
                    a.swap((k, j), (p, j));
                }
            }
            let inv = 1.0 / a[(k, k)];
            inv_diag[k] = inv;
            for i in k + 1..N {
                a[(i, k)] *= inv;
            }
            for j in k + 1..N {
                let akj = a[(k, j)];
                for i in k + 1..N {
                    a[(i, j)] -= a[(i, k)] * akj;
                }
            }
        }
        Some(Self { lu: a, perm, inv_diag })
    }

    /// Solve `A x = b`, overwriting `b` with `x`.
    #[inline]
    pub(crate) fn solve_in_place(&self, b: &mut SVector<f64, N>) {
        for k in 0..N {
            let p = self.perm[k];
            if p != k {
                b.swap_rows(k, p);
            }
        }
        for j in 0..N {
            let bj = b[j];
            for i in j + 1..N {
                b[i] -= self.lu[(i, j)] * bj;
            }
        }
        for j in (0..N).rev() {
            let bj = b[j] * self.inv_diag[j];
            b[j] = bj;
            for i in 0..j {
                b[i] -= self.lu[(i, j)] * bj;
            }
        }
    }

    /// `A^-1 b`.
    #[inline]
    #[must_use]
    pub(crate) fn solve(&self, mut b: SVector<f64, N>) -> SVector<f64, N> {
        self.solve_in_place(&mut b);
        b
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
