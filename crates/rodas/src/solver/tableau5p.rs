//! The Rodas5P coefficients: G. Steinebach, "Construction of Rosenbrock-Wanner method
//! Rodas5P and numerical benchmarks within the Julia Differential Equations package",
//! BIT Numerical Mathematics 63, 27 (2023); the decimal values as published with the
//! method (the `Rodas5PTableau` of Julia's OrdinaryDiffEq), not trusted as transcribed:
//! `crates/rodas/tests/order_conditions.rs` rebuilds the method's standard form from them
//! and checks every order condition up to order 5 (and 4 for the embedded solution) to
//! 1e-12, the dense output's to order 3 to 1e-12 and order 4 to 2e-8 (the published `H`
//! satisfy those to about 8 digits), and `tests/solver/rodas5p.rs` measures order 5.
//!
//! 8 stages, order 5 with an embedded order-4 estimate, stiffly accurate, L-stable
//! (Rosenbrock, exact Jacobian). Transformed form, as [`super::tableau`] (Rodas4), with
//! `W = I/(gamma h) - J`:
//!
//! ```text
//! W k_i = f(t + c_i h, Y_i) + h d_i f_t + sum_{j<i} (C_ij / h) k_j,  Y_i = y + sum_{j<i} A_ij k_j
//! Y_7 = Y_6 + k_6,  Y_8 = Y_7 + k_7,  y_new = Y_8 + k_8,  err = k_8
//! ```
//!
//! (`c_6 = c_7 = c_8 = 1`, `d_6 = d_7 = d_8 = 0`; the embedded solution is `Y_8`.)
//! Dense output (4th order up to that defect, `s = (t - t_old)/h`, `s1 = 1 - s`):
//! `y(s) = s1 y_old + s (y_new + s1 (w_1 + s (w_2 + s w_3)))`, `w_r = sum_j H[r][j] k_j`.

/// Stages.
pub const STAGES: usize = 8;

/// `gamma`, the diagonal of the method.
pub const GAMMA: f64 = 0.211_937_563_194_290_14;

/// Stage abscissae `c_1 .. c_8`.
pub const C: [f64; STAGES] = [
    0.0,
    0.635_812_689_582_870_4,
    0.409_579_839_339_753_5,
    0.976_930_672_506_071_6,
    0.428_840_360_955_866_4,
    1.0,
    1.0,
    1.0,
];

/// `d_i = sum_j gamma_ij`, multiplying `h f_t`.
pub const D: [f64; STAGES] = [
    0.211_937_563_194_290_14,
    -0.423_875_126_388_580_27,
    -0.338_462_712_623_592_4,
    1.804_645_287_288_273_4,
    2.325_825_639_765_069,
    0.0,
    0.0,
    0.0,
];

const A61: f64 = -7.502_846_399_306_121;
const A62: f64 = 2.561_846_144_803_919;
const A63: f64 = -11.627_539_656_261_098;
const A64: f64 = -0.182_687_676_599_422_56;
const A65: f64 = 0.030_198_172_008_377_946;

/// Stage coefficients `A_ij` (transformed variables, strictly lower; rows 7 and 8 are
/// row 6 plus ones: `Y_7 = Y_6 + k_6`, `Y_8 = Y_7 + k_7`).
pub const A: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        2.849_394_379_747_939,
        0.458_422_422_044_639_23,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -6.954_028_509_809_101,
        2.489_845_061_869_568,
        -10.358_996_098_473_584,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.802_998_627_562_896_4,
        0.507_246_473_622_820_6,
        -0.398_831_254_177_052_4,
        -0.047_211_872_304_046_41,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [A61, A62, A63, A64, A65, 0.0, 0.0, 0.0],
    [A61, A62, A63, A64, A65, 1.0, 0.0, 0.0],
    [A61, A62, A63, A64, A65, 1.0, 1.0, 0.0],
];

/// The weights of `y_new = y + sum_j M_j k_j` (stiffly accurate: row 8 of `A` plus `k_8`).
pub const M: [f64; STAGES] = [A61, A62, A63, A64, A65, 1.0, 1.0, 1.0];

/// Coupling coefficients `C_ij` (strictly lower, divided by `h` in the stage equations).
pub const CC: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [-14.155_112_264_123_755, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        -17.972_960_358_859_52,
        -2.859_693_295_451_294,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        147.121_502_757_117_16,
        -1.412_214_027_182_13,
        71.689_402_513_023_58,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        165.435_170_248_716_76,
        -0.459_282_345_649_112_6,
        42.909_383_369_586_03,
        -5.961_986_721_573_306,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        24.854_864_614_690_072,
        -3.000_922_700_283_218_6,
        47.493_111_002_076_8,
        5.581_419_782_155_812_5,
        -0.661_069_182_524_947_1,
        0.0,
        0.0,
        0.0,
    ],
    [
        30.912_732_140_285_99,
        -3.120_824_334_993_797_4,
        77.799_546_460_708_92,
        34.286_460_282_947_83,
        -19.097_331_116_725_623,
        -28.087_943_162_872_662,
        0.0,
        0.0,
    ],
    [
        37.802_771_233_905_63,
        -3.257_196_902_907_227_6,
        112.269_188_494_963_27,
        66.934_723_124_404_7,
        -40.066_189_370_910_02,
        -54.667_802_628_779_68,
        -9.488_616_523_096_27,
        0.0,
    ],
];

/// Dense-output coefficients `H[r][j]` (`w_r = sum_j H[r][j] k_j`).
pub const H: [[f64; STAGES]; 3] = [
    [
        25.948_786_856_663_858,
        -2.557_972_484_584_623_5,
        10.433_815_404_888_879,
        -2.367_925_102_268_520_4,
        0.524_948_541_321_073,
        1.124_108_831_045_040_4,
        0.427_287_619_443_187_4,
        -0.172_022_210_701_554_93,
    ],
    [
        -9.915_688_506_951_71,
        -0.968_994_459_411_515_4,
        3.043_803_724_297_845_3,
        -24.495_224_566_215_796,
        20.176_138_334_709_044,
        15.980_663_614_246_51,
        -6.789_040_303_419_874,
        -6.710_236_069_923_372,
    ],
    [
        11.419_903_575_922_262,
        2.887_964_514_613_699_4,
        72.921_379_959_960_29,
        80.125_118_346_226_43,
        -52.072_871_366_152_654,
        -59.789_936_252_667_29,
        -0.155_825_842_827_519_13,
        4.883_087_185_713_722,
    ],
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Literal check of a sample against the published decimal strings (guards the
    /// digit grouping of the constants above; the order conditions check them all).
    #[test]
    fn coefficients_match_published_digits() {
        let pairs: [(f64, &str); 12] = [
            (GAMMA, "0.21193756319429014"),
            (A[3][2], "-10.358996098473584"),
            (A[4][0], "2.8029986275628964"),
            (A61, "-7.502846399306121"),
            (A65, "0.030198172008377946"),
            (CC[3][0], "147.12150275711716"),
            (CC[7][6], "-9.48861652309627"),
            (C[1], "0.6358126895828704"),
            (D[4], "2.325825639765069"),
            (H[0][0], "25.948786856663858"),
            (H[2][7], "4.883087185713722"),
            (H[1][4], "20.176138334709044"),
        ];
        for (v, s) in pairs {
            assert_eq!(v, s.parse::<f64>().unwrap(), "{s}");
        }
    }
}
