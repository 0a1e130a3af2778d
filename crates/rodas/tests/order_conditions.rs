//! The order conditions of the Rosenbrock methods, from their coefficients as the solver
//! uses them (`cargo test -p rodas --test order_conditions`).
//!
//! The transformed coefficients (`A`, `C`, `gamma`, weights `M`) are turned back into the
//! standard form of Hairer & Wanner II (IV.7.4)-(7.25):
//! `k_i = h f(y + sum_j alpha_ij k_j) + h J sum_{j<=i} gamma_ij k_j`, `y1 = y + sum b_i k_i`,
//! with `Gamma^-1 = diag(1/gamma) - C`, `alpha = A Gamma`, `b^T = M^T Gamma`. Its B-series
//! (exact Jacobian `J = f'(y)`): the stage weights of a rooted tree `T = [t_1, .., t_m]`
//! are `w_i(T) = prod_l sum_j alpha_ij w_j(t_l) + [m = 1] sum_{j<=i} gamma_ij w_j(t_1)`,
//! `w_i(leaf) = 1`, and the method has order p when `sum_i b_i w_i(T) = 1 / T!` (the tree
//! factorial) for every tree of up to p nodes (1, 1, 2, 4, 9 trees of order 1 to 5). The
//! dense output `y(s) = y + sum_i b_i(s) k_i` has order q when
//! `sum_i b_i(s) w_i(T) = s^|T| / T!` up to q nodes (Rodas5P's: 3 to 1e-12, 4 to 2e-8). The non-autonomous terms need
//! `c_i = sum_j alpha_ij` and `d_i = sum_j gamma_ij`. The test of the test: Rodas4's
//! published coefficients give exactly orders 4 and 3 (5 fails), and one perturbed
//! Rodas5P coefficient fails order 5.

use rodas::solver::{tableau as r4, tableau5p as r5};
use std::collections::BTreeSet;

/// A rooted tree: its children, sorted (canonical form).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Tree(Vec<Tree>);

impl Tree {
    fn order(&self) -> usize {
        1 + self.0.iter().map(Tree::order).sum::<usize>()
    }
    fn factorial(&self) -> f64 {
        self.order() as f64 * self.0.iter().map(Tree::factorial).product::<f64>()
    }
    /// Every tree with one more node (a leaf added anywhere).
    fn grown(&self) -> Vec<Tree> {
        let mut out = Vec::new();
        let mut c = self.0.clone();
        c.push(Tree(vec![]));
        c.sort();
        out.push(Tree(c));
        for i in 0..self.0.len() {
            for g in self.0[i].grown() {
                let mut c = self.0.clone();
                c[i] = g;
                c.sort();
                out.push(Tree(c));
            }
        }
        out
    }
}

/// All rooted trees of `n` nodes.
fn trees(n: usize) -> Vec<Tree> {
    if n == 1 {
        return vec![Tree(vec![])];
    }
    let set: BTreeSet<Tree> = trees(n - 1).iter().flat_map(Tree::grown).collect();
    set.into_iter().collect()
}

/// A method in standard form.
struct Standard {
    alpha: Vec<Vec<f64>>,
    gamma: Vec<Vec<f64>>,
}

/// A method in transformed form.
struct Transformed {
    gamma: f64,
    a: Vec<Vec<f64>>,
    c: Vec<Vec<f64>>,
}

/// `L^-1` of a lower triangular `L`.
#[allow(clippy::needless_range_loop)]
fn lower_inverse(l: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let s = l.len();
    let mut inv = vec![vec![0.0; s]; s];
    for col in 0..s {
        for i in col..s {
            let mut r = if i == col { 1.0 } else { 0.0 };
            for j in col..i {
                r -= l[i][j] * inv[j][col];
            }
            inv[i][col] = r / l[i][i];
        }
    }
    inv
}

fn mat_mul(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let s = a.len();
    (0..s)
        .map(|i| {
            (0..s)
                .map(|j| (0..s).map(|k| a[i][k] * b[k][j]).sum())
                .collect()
        })
        .collect()
}

/// `m^T Gamma`.
fn weights_of(m: &[f64], gamma: &[Vec<f64>]) -> Vec<f64> {
    let s = m.len();
    (0..s)
        .map(|j| (0..s).map(|i| m[i] * gamma[i][j]).sum())
        .collect()
}

impl Transformed {
    fn standard(&self) -> Standard {
        let s = self.a.len();
        let g_inv: Vec<Vec<f64>> = (0..s)
            .map(|i| {
                (0..s)
                    .map(|j| {
                        if i == j {
                            1.0 / self.gamma
                        } else if j < i {
                            -self.c[i][j]
                        } else {
                            0.0
                        }
                    })
                    .collect()
            })
            .collect();
        let gamma = lower_inverse(&g_inv);
        Standard {
            alpha: mat_mul(&self.a, &gamma),
            gamma,
        }
    }
}

impl Standard {
    /// `w_i(t)` for every stage i.
    fn stage_weights(&self, t: &Tree) -> Vec<f64> {
        let s = self.alpha.len();
        let kids: Vec<Vec<f64>> = t.0.iter().map(|c| self.stage_weights(c)).collect();
        (0..s)
            .map(|i| {
                let mut w: f64 = kids
                    .iter()
                    .map(|k| (0..s).map(|j| self.alpha[i][j] * k[j]).sum::<f64>())
                    .product();
                if kids.len() == 1 {
                    w += (0..=i).map(|j| self.gamma[i][j] * kids[0][j]).sum::<f64>();
                }
                w
            })
            .collect()
    }

    /// The largest residual `|sum b_i w_i(T) - s^|T| / T!|` over the trees of `n` nodes.
    fn residual(&self, b: &[f64], n: usize, s: f64) -> f64 {
        trees(n)
            .iter()
            .map(|t| {
                let w = self.stage_weights(t);
                let lhs: f64 = b.iter().zip(&w).map(|(b, w)| b * w).sum();
                (lhs - s.powi(n as i32) / t.factorial()).abs()
            })
            .fold(0.0, f64::max)
    }

    /// The highest order up to 6 whose conditions all hold to `tol`.
    fn order(&self, b: &[f64], tol: f64) -> usize {
        (1..=6)
            .take_while(|&n| self.residual(b, n, 1.0) <= tol)
            .last()
            .unwrap_or(0)
    }
}

fn rows<const S: usize>(m: &[[f64; S]; S]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

fn rodas5p() -> Transformed {
    Transformed {
        gamma: r5::GAMMA,
        a: rows(&r5::A),
        c: rows(&r5::CC),
    }
}

/// The embedded solution `Y_8 = y_new - k_8`.
fn embedded5p() -> Vec<f64> {
    let mut m = r5::M.to_vec();
    m[r5::STAGES - 1] -= 1.0;
    m
}

/// The dense output's weights at `s` (transformed): `s M + s (1 - s) (H0 + s H1 + s^2 H2)`.
fn dense_weights(m: &[f64], h: &[Vec<f64>], s: f64) -> Vec<f64> {
    (0..m.len())
        .map(|j| {
            let poly = h.iter().rev().fold(0.0, |acc, row| acc * s + row[j]);
            s * m[j] + s * (1.0 - s) * poly
        })
        .collect()
}

const TOL: f64 = 1e-12;

#[test]
fn the_trees_are_counted_right() {
    let counts: Vec<usize> = (1..=6).map(|n| trees(n).len()).collect();
    assert_eq!(counts, [1, 1, 2, 4, 9, 20]);
    let bushy = Tree(vec![Tree(vec![]); 4]);
    assert_eq!(bushy.factorial(), 5.0);
    let tall = Tree(vec![Tree(vec![Tree(vec![Tree(vec![Tree(vec![])])])])]);
    assert_eq!(tall.factorial(), 120.0);
}

#[test]
fn rodas5p_has_order_5_its_embedded_solution_order_4() {
    let st = rodas5p().standard();
    let b = weights_of(&r5::M, &st.gamma);
    for n in 1..=5 {
        let r = st.residual(&b, n, 1.0);
        println!("order {n}: largest residual {r:.2e}");
        assert!(r <= TOL, "order {n}: residual {r:e}");
    }
    assert!(st.residual(&b, 6, 1.0) > 1e-6, "not order 6");
    let bh = weights_of(&embedded5p(), &st.gamma);
    assert_eq!(st.order(&bh, TOL), 4, "embedded");
    // the error estimate k_8 is not a solution
    assert!((bh.iter().sum::<f64>() - 1.0).abs() < TOL);
}

#[test]
fn rodas5p_stage_times_and_f_t_weights_are_the_row_sums() {
    let st = rodas5p().standard();
    for i in 0..r5::STAGES {
        let c: f64 = st.alpha[i].iter().sum();
        let d: f64 = st.gamma[i].iter().sum();
        assert!(
            (c - r5::C[i]).abs() < TOL,
            "c_{}: {c} vs {}",
            i + 1,
            r5::C[i]
        );
        // d_6.. are 0 in the table: sum gamma_6j = 0 (stiffly accurate stages)
        assert!(
            (d - r5::D[i]).abs() < 1e-11,
            "d_{}: {d} vs {}",
            i + 1,
            r5::D[i]
        );
        assert!((st.gamma[i][i] - r5::GAMMA).abs() < 1e-16);
    }
}

#[test]
fn rodas5p_is_stiffly_accurate_and_l_stable_at_infinity() {
    // y_new = Y_8 + k_8 (b = last row of alpha plus gamma): the stability function at
    // infinity is 0. R(z) = 1 + z b^T (I - z B)^-1 1 with B = alpha + Gamma; as z -> inf,
    // R -> 1 - b^T B^-1 1.
    let st = rodas5p().standard();
    let b = weights_of(&r5::M, &st.gamma);
    let s = r5::STAGES;
    let beta: Vec<Vec<f64>> = (0..s)
        .map(|i| (0..s).map(|j| st.alpha[i][j] + st.gamma[i][j]).collect())
        .collect();
    let bi = lower_inverse(&beta);
    let r_inf = 1.0
        - (0..s)
            .map(|i| b[i] * (0..s).map(|j| bi[i][j]).sum::<f64>())
            .sum::<f64>();
    assert!(r_inf.abs() < 1e-12, "R(inf) = {r_inf}");
}

#[test]
fn rodas5p_dense_output_has_order_3_and_order_4_to_8_digits() {
    let st = rodas5p().standard();
    let h: Vec<Vec<f64>> = r5::H.iter().map(|r| r.to_vec()).collect();
    for s in [0.0, 0.17, 0.5, 0.73, 1.0] {
        let b = weights_of(&dense_weights(&r5::M, &h, s), &st.gamma);
        for n in 1..=3 {
            let r = st.residual(&b, n, s);
            assert!(r <= TOL, "s = {s}, order {n}: residual {r:e}");
        }
        // order 4 up to 2e-8 (measured 3.7e-10 to 9.4e-9 inside the step; the order-5
        // residuals are 2e-4 to 3e-3): the published H satisfy the order-4 conditions
        // to about 8 digits, a defect far below the interpolation error of any step
        let r = st.residual(&b, 4, s);
        assert!(r <= 2e-8, "s = {s}, order 4: residual {r:e}");
    }
}

#[test]
fn a_perturbed_coefficient_fails() {
    let mut m = rodas5p();
    m.c[6][2] += 1e-9;
    let st = m.standard();
    let b = weights_of(&r5::M, &st.gamma);
    assert!(st.order(&b, TOL) < 5);
    let mut m = rodas5p();
    m.a[3][1] += 1e-9;
    let st = m.standard();
    let b = weights_of(&r5::M, &st.gamma);
    assert!(st.order(&b, TOL) < 5);
}

/// Rodas4 in the same form (the solver's own table): the machinery finds its orders.
#[test]
fn rodas4_has_order_4_its_embedded_solution_order_3() {
    let z = 0.0;
    let a5 = [r4::A51, r4::A52, r4::A53, r4::A54, z, z];
    let mut a6 = a5;
    a6[4] = 1.0;
    let t = Transformed {
        gamma: r4::GAMMA,
        a: vec![
            vec![z; 6],
            vec![r4::A21, z, z, z, z, z],
            vec![r4::A31, r4::A32, z, z, z, z],
            vec![r4::A41, r4::A42, r4::A43, z, z, z],
            a5.to_vec(),
            a6.to_vec(),
        ],
        c: vec![
            vec![z; 6],
            vec![r4::C21, z, z, z, z, z],
            vec![r4::C31, r4::C32, z, z, z, z],
            vec![r4::C41, r4::C42, r4::C43, z, z, z],
            vec![r4::C51, r4::C52, r4::C53, r4::C54, z, z],
            vec![r4::C61, r4::C62, r4::C63, r4::C64, r4::C65, z],
        ],
    };
    let st = t.standard();
    let mut m = a6;
    m[5] = 1.0;
    let b = weights_of(&m, &st.gamma);
    // Hairer's decimals are given to 16 digits: conditions hold to ~1e-13
    assert_eq!(st.order(&b, 1e-11), 4);
    assert_eq!(st.order(&weights_of(&a6, &st.gamma), 1e-11), 3, "embedded");
    let cs = [0.0, r4::C2, r4::C3, r4::C4, 1.0, 1.0];
    for (row, c) in st.alpha.iter().zip(cs) {
        assert!((row.iter().sum::<f64>() - c).abs() < 1e-12);
    }
}
