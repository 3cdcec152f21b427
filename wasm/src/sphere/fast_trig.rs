//! Fast sine, cosine and great-circle angle for the slerp kernels, written once over
//! [`Lanes`] (one value, or two per wasm `simd128` register), branch-free.
//!
//! - [`sin_cos_double`] for 2h ∈ [0, π] (slerp's tθ): y = h − π/4 ∈ [−π/4, π/4], fdlibm's
//!   kernels (`k_sin.c`, `k_cos.c`) sin y = y + y³(S1 + y²S2 + … + y¹⁰S6),
//!   cos y = 1 − y²/2 + y⁴(C1 + y²C2 + … + y¹⁰C6), then the double angle (no quadrant logic).
//!   (One term fewer in cos is 4 % faster but puts 1e-14 on the norm of degree-8 curves:
//!   measured, not taken.)
//! - [`chord_angle`]: the angle θ ∈ [0, π] between unit vectors a, b from the chord lengths
//!   S = |b − a| and C = |b + a|: θ = 2·atan2(S, C) (tan(θ/2) = S/C), which is well
//!   conditioned at both ends (unlike acos of the dot product near 0 and π). atan2 for
//!   S, C ≥ 0: with m = min, M = max, atan(m/M) ∈ [0, π/4]; above tan(π/8) it is
//!   π/4 + atan((m − M)/(m + M)), so the polynomial only sees |w| ≤ tan(π/8) < 7/16, where
//!   the form of fdlibm's `s_atan.c` kernel atan w = w − w·(w²(aT0 + w²aT1 + … + w¹⁶aT8))
//!   (two terms fewer than fdlibm's, refitted) holds; and atan2(S, C) = π/2 − atan(m/M) when
//!   S > C. Error ≤ 4e-15 against libm's 2·atan2 (tested; 3.1e-15 measured).
//!
//! The shorter atan polynomial trades accuracy the sampling path does not need (its budget is
//! 1e-12 against the exact slerp; it stays at ≈ 3e-15) for speed: 63 → 62 ns per point of
//! Algorithm 1 (docs/PERFORMANCE.md).
//!
//! These replace libm's `sin_cos`/`atan2` (≈ 20–30 ns each compiled to wasm, one value at a
//! time) on the S³ sampling path (issue 6), where 10 slerps per point each need one of each.

use super::lanes::Lanes;

// Coefficients. sin and cos: fdlibm's, by their bit patterns. atan: a near-minimax fit
// (Chebyshev, in 40-digit arithmetic with mpmath's `chebyfit`) of fdlibm's form with two
// terms fewer than fdlibm's (which reaches 1e-17): the error budget of the sampling path is
// 1e-12 and every term costs two operations per slerp (issue 6). Absolute error of the form:
// 1.7e-15 on |w| ≤ tan(π/8) (the tests below measure the kernels against libm).
/// sin y = y + y·z·(S1 + z·S2 + … + z⁵·S6), z = y²: fdlibm's `k_sin.c` coefficients.
const S: [f64; 6] = [
    f64::from_bits(0xBFC5555555555549), // -1.66666666666666324348e-01
    f64::from_bits(0x3F8111111110F8A6), // 8.33333333332248946124e-03
    f64::from_bits(0xBF2A01A019C161D5), // -1.98412698298579493134e-04
    f64::from_bits(0x3EC71DE357B1FE7D), // 2.75573137070700676789e-06
    f64::from_bits(0xBE5AE5E68A2B9CEB), // -2.50507602534068634195e-08
    f64::from_bits(0x3DE5D93A5ACFD57C), // 1.58969099521155010221e-10
];
/// cos y = 1 − z/2 + z²·(C1 + z·C2 + … + z⁵·C6): fdlibm's `k_cos.c` coefficients.
const C: [f64; 6] = [
    f64::from_bits(0x3FA555555555554C), // 4.16666666666666019037e-02
    f64::from_bits(0xBF56C16C16C15177), // -1.38888888888741095749e-03
    f64::from_bits(0x3EFA01A019CB1590), // 2.48015872894767294178e-05
    f64::from_bits(0xBE927E4F809C52AD), // -2.75573143513906633035e-07
    f64::from_bits(0x3E21EE9EBDB4B1C4), // 2.08757232129817482790e-09
    f64::from_bits(0xBDA8FAE9BE8838D4), // -1.13596475577881948265e-11
];
/// atan w = w − w·z·(aT0 + z·aT1 + … + z⁸·aT8), z = w².
const AT: [f64; 9] = [
    0.3333333333333093,
    -0.19999999997724888,
    0.14285713930378566,
    -0.11111089649211055,
    0.09090255952690657,
    -0.07681045202742948,
    0.0655090730756309,
    -0.05168834935919362,
    0.02723288406057488,
];

/// tan(π/8) = √2 − 1: above it atan is reduced about π/4.
const TAN_PI_8: f64 = core::f64::consts::SQRT_2 - 1.0;

// Indices into [`Consts`].
const K_S: usize = 0; // S1..S6
const K_C: usize = K_S + S.len(); // C1..C5
const K_AT: usize = K_C + C.len(); // aT0..aT8
/// Index of tan(π/8) in [`Consts`].
pub const K_TAN_PI_8: usize = K_AT + AT.len();
const K_PI_4: usize = K_TAN_PI_8 + 1;
const K_PI_2: usize = K_TAN_PI_8 + 2;
/// Index of the smallest normal f64 in [`Consts`].
pub const K_MIN_POSITIVE: usize = K_TAN_PI_8 + 3;
/// Index of 0 in [`Consts`].
pub const K_ZERO: usize = K_TAN_PI_8 + 4;
/// Index of 1 in [`Consts`].
pub const K_ONE: usize = K_TAN_PI_8 + 5;
const K_HALF: usize = K_TAN_PI_8 + 6;
/// Index of 1/4 in [`Consts`].
pub const K_QUARTER: usize = K_TAN_PI_8 + 7;
const K_MINUS_TWO: usize = K_TAN_PI_8 + 8;
/// First index free for the callers' own constants.
pub const K_USER: usize = K_TAN_PI_8 + 9;
/// Number of constants.
const COUNT: usize = K_USER + 2;

/// Every constant of the kernels, as lanes, made once per sampling call. The values pass
/// through [`core::hint::black_box`] so that the compiler keeps them in registers (wasm
/// locals) instead of re-materialising a 16-byte `v128.const` at every use inside the loop,
/// which V8 turns into several instructions each (measured: ≈ 280 per point pair).
#[derive(Clone, Copy, Debug)]
pub struct Consts<L> {
    v: [L; COUNT],
}

impl<L: Lanes> Consts<L> {
    /// The kernels' constants, with `user` (two values of the caller's) at [`K_USER`].
    #[inline(always)]
    pub fn new(user: [f64; 2]) -> Self {
        let mut v = [0.0; COUNT];
        v[K_S..K_C].copy_from_slice(&S);
        v[K_C..K_AT].copy_from_slice(&C);
        v[K_AT..K_TAN_PI_8].copy_from_slice(&AT);
        v[K_TAN_PI_8] = TAN_PI_8;
        v[K_PI_4] = core::f64::consts::FRAC_PI_4;
        v[K_PI_2] = core::f64::consts::FRAC_PI_2;
        v[K_MIN_POSITIVE] = f64::MIN_POSITIVE;
        v[K_ONE] = 1.0;
        v[K_HALF] = 0.5;
        v[K_QUARTER] = 0.25;
        v[K_MINUS_TWO] = -2.0;
        v[K_USER..].copy_from_slice(&user);
        Consts { v: v.map(L::splat) }
    }

    /// Constant `i`.
    #[inline(always)]
    pub fn k(&self, i: usize) -> L {
        self.v[i]
    }
}

/// (sin 2h, cos 2h) for h ∈ [0, π/2] — the arguments tθ = 2·(tθ/2) of slerp, t ∈ [0, 1],
/// θ ∈ [0, π] — by the double angle of y = h − π/4 ∈ [−π/4, π/4], where fdlibm's kernels
/// give s = sin y, c = cos y: sin 2h = cos 2y = (c − s)(c + s), cos 2h = −sin 2y = −2cs. No
/// quadrant logic; absolute error ≤ 4.5e-16 (2 ulp of 1) against libm for 2h on [0, π] (and
/// on a margin of 10⁻³ either side, tested). Not relative: sin 2h near 0 is accurate to 1e-16
/// absolutely, which is what the slerp combinations need.
#[inline(always)]
pub fn sin_cos_double<L: Lanes>(h: L, k: &Consts<L>) -> (L, L) {
    let c = |i| k.k(i);
    let y = h - c(K_PI_4);
    let z = y * y;
    let s = |i| c(K_S + i);
    let sy = y + (y * z) * (s(0) + z * (s(1) + z * (s(2) + z * (s(3) + z * (s(4) + z * s(5))))));
    let p = |i| c(K_C + i);
    let cy = (c(K_ONE) - c(K_HALF) * z)
        + (z * z) * (p(0) + z * (p(1) + z * (p(2) + z * (p(3) + z * (p(4) + z * p(5))))));
    // −2cs as (−2c)·s: the same value as −(2c·s), without a negation (three instructions
    // for an f64x2 in V8: the sign mask is built, then xored).
    ((cy - sy) * (cy + sy), (cy * c(K_MINUS_TWO)) * sy)
}

/// atan w for |w| ≤ tan(π/8) (fdlibm's form, even and odd powers of z in two chains).
#[inline(always)]
fn atan_kernel<L: Lanes>(w: L, k: &Consts<L>) -> L {
    let a = |i| k.k(K_AT + i);
    let z = w * w;
    let zz = z * z;
    let s1 = z * (a(0) + zz * (a(2) + zz * (a(4) + zz * (a(6) + zz * a(8)))));
    let s2 = zz * (a(1) + zz * (a(3) + zz * (a(5) + zz * a(7))));
    w - w * (s1 + s2)
}

/// atan2 of the half angle from the reduced argument w of [`chord_angle`]: atan w, plus π/4
/// where `reduced`, reflected to π/2 − · where `steep` (s > c).
#[inline(always)]
pub fn atan_reduced<L: Lanes>(w: L, reduced: L::Mask, steep: L::Mask, k: &Consts<L>) -> L {
    let a = atan_kernel(w, k) + L::keep(reduced, k.k(K_PI_4));
    L::select(steep, k.k(K_PI_2) - a, a)
}

/// θ = 2·atan2(s, c) ∈ [0, π] for s, c ≥ 0 — the angle between unit vectors a, b given
/// s = |b − a| and c = |b + a| (see the module doc). s = c = 0 gives 0.
#[inline(always)]
pub fn chord_angle<L: Lanes>(s: L, c: L, k: &Consts<L>) -> L {
    let (m, big) = (s.min(c), s.max(c));
    let reduce = (big * k.k(K_TAN_PI_8)).lt(m);
    let num = L::select(reduce, m - big, m);
    let den = L::select(reduce, m + big, big).max(k.k(K_MIN_POSITIVE));
    let half = atan_reduced(num / den, reduce, c.lt(s), k);
    half + half
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
    }

    #[test]
    fn sin_cos_double_matches_libm_on_zero_to_pi_absolutely() {
        let k = Consts::new([0.0; 2]);
        let mut worst = 0.0_f64;
        let pi = core::f64::consts::PI;
        let special = [
            0.0,
            1e-300,
            1e-12,
            pi / 4.0,
            pi / 2.0,
            pi.next_down(),
            pi,
            pi.next_up(),
        ];
        for x in grid(-1e-3, pi + 1e-3, 400_000).chain(special) {
            let (s, c) = sin_cos_double(0.5 * x, &k);
            let (ls, lc) = x.sin_cos();
            worst = worst.max((s - ls).abs()).max((c - lc).abs());
        }
        assert!(worst <= 4.5e-16, "worst |Δ| = {worst:e}");
    }

    #[test]
    fn chord_angle_matches_two_atan2_to_4e_15() {
        let k = Consts::new([0.0; 2]);
        let mut worst = 0.0_f64;
        // Chord lengths of unit vectors: s = 2 sin(θ/2), c = 2 cos(θ/2), θ ∈ [0, π].
        let thetas = grid(0.0, core::f64::consts::PI, 200_000).chain([
            1e-300,
            1e-12,
            1e-6,
            core::f64::consts::PI - 1e-9,
        ]);
        for th in thetas {
            let (s, c) = (2.0 * (th / 2.0).sin(), 2.0 * (th / 2.0).cos());
            let e = (chord_angle(s, c, &k) - 2.0 * s.atan2(c)).abs();
            worst = worst.max(e);
        }
        // Arbitrary non-negative pairs, including the reduction boundaries and zeros.
        for i in 0..=2000 {
            let r = i as f64 / 1000.0; // s/c ratio 0..2
            for (s, c) in [(r, 1.0), (1.0, r), (r * TAN_PI_8, 1.0), (1.0, r * TAN_PI_8)] {
                worst = worst.max((chord_angle(s, c, &k) - 2.0 * s.atan2(c)).abs());
            }
        }
        assert!(worst <= 4e-15, "worst |Δ| = {worst:e}");
        assert_eq!(chord_angle(0.0, 0.0, &k), 0.0);
        assert_eq!(chord_angle(0.0, 2.0, &k), 0.0);
        assert_eq!(chord_angle(2.0, 0.0, &k), core::f64::consts::PI);
    }
}
