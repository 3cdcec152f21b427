//! The slerp kernels of the S³ sampling fast path, over [`Lanes`] (one parameter, or two per
//! `simd128` register), with the trigonometry of [`super::fast_trig`].
//!
//! Slerp of unit 4-vectors a, b at angle θ, in the form that needs one sine/cosine pair:
//!
//! ```text
//! slerp(a, b; t) = a·sin((1−t)θ)/sin θ + b·sin(tθ)/sin θ = a·(cos tθ − cos θ·k) + b·k,
//! k = sin tθ / sin θ,
//! ```
//!
//! with θ = 2·atan2(S, C), S = |b − a|, C = |b + a| ([`chord_angle`]), sin θ = S·C/2 and
//! cos θ = (C² − S²)/4 — all from the two chords, so accurate at both ends. Below
//! θ ≈ [`SMALL_CHORD`] the chord is used (a + t(b − a), within θ²/8 < 2e-19 of the arc,
//! no normalisation needed): [`FixedArc`] by a case of its own, [`slerp`] by clamping σ to
//! [`SIGMA_MIN`], which evaluates that chord without a per-lane select; within
//! [`ANTIPODAL_TOLERANCE`] of antipodal the great circle is undefined and the lane is
//! reported (the exact path's [`crate::error::CurveError::Antipodal`]).

use super::fast_trig::{
    atan_reduced, chord_angle, sin_cos_double, Consts, K_ONE, K_QUARTER, K_TAN_PI_8, K_USER,
};
use super::lanes::Lanes;
use super::ANTIPODAL_TOLERANCE;

/// Chord length |b − a| below which the arc is replaced by its chord.
pub const SMALL_CHORD: f64 = 1e-9;

const K_ANTIPODAL_SQ: usize = K_USER;
/// Lower clamp of σ = |b − a|·|b + a| in [`slerp`]: σ at a chord of [`SMALL_CHORD`].
pub const SIGMA_MIN: f64 = 2.0 * SMALL_CHORD;
const K_SIGMA_MIN: usize = K_USER + 1;

/// The constants of the slerp kernels (make once per sampling call, outside the t loop).
#[inline(always)]
pub fn constants<L: Lanes>() -> Consts<L> {
    Consts::new([ANTIPODAL_TOLERANCE * ANTIPODAL_TOLERANCE, SIGMA_MIN])
}

/// A point of S³ as four lanes of its w, x, y, z components.
pub type Q4<L> = [L; 4];

/// An arc with fixed end points, its constants hoisted out of the t loop (as lanes): in the
/// orthonormal frame a, u = (b − a cos θ)/sin θ of its plane, q(t) = a cos tθ + u sin tθ;
/// below [`SMALL_CHORD`] the chord, q(t) = a + t(b − a).
#[derive(Clone, Copy, Debug)]
pub struct FixedArc<L> {
    a: Q4<L>,
    u: Q4<L>,
    /// θ/2.
    half_theta: L,
    chord: bool,
}

impl<L: Lanes> FixedArc<L> {
    /// The arc from a to b (unit, wxyz); `None` when they are antipodal.
    pub fn new(a: [f64; 4], b: [f64; 4]) -> Option<FixedArc<L>> {
        let k = constants::<f64>();
        let sq = |v: [f64; 4]| v.iter().map(|x| x * x).sum::<f64>();
        let (dm, dp) = (
            sq(core::array::from_fn(|i| b[i] - a[i])),
            sq(core::array::from_fn(|i| b[i] + a[i])),
        );
        let (s, c) = (dm.sqrt(), dp.sqrt());
        if c < ANTIPODAL_TOLERANCE {
            return None;
        }
        let chord = s < SMALL_CHORD;
        let (cos_theta, sin_theta) = ((dp - dm) * 0.25, s * c * 0.5);
        let u = core::array::from_fn(|i| {
            if chord {
                b[i] - a[i]
            } else {
                (b[i] - a[i] * cos_theta) / sin_theta
            }
        });
        Some(FixedArc {
            a: a.map(L::splat),
            u: u.map(L::splat),
            half_theta: L::splat(0.5 * chord_angle(s, c, &k)),
            chord,
        })
    }

    /// The arc's point at t (per lane).
    #[inline(always)]
    pub fn point(&self, t: L, k: &Consts<L>) -> Q4<L> {
        self.at(self.phase(t, k))
    }

    /// The phase (g, f) at t: (sin tθ, cos tθ), or (t, 1) on a chord.
    #[inline(always)]
    pub fn phase(&self, t: L, k: &Consts<L>) -> (L, L) {
        if self.chord {
            (t, k.k(K_ONE))
        } else {
            sin_cos_double(t * self.half_theta, k)
        }
    }

    /// The point a f + u g of phase (g, f).
    #[inline(always)]
    pub fn at(&self, (g, f): (L, L)) -> Q4<L> {
        core::array::from_fn(|i| self.a[i] * f + self.u[i] * g)
    }

    /// The map taking the phase at t to the phase at t + dt, (g, f) ↦ (m0 g + m1 f,
    /// m2 g + m3 f): the rotation by dt·θ, or the shear g += dt on a chord (f = 1).
    pub fn advance_by(&self, dt: f64) -> [L; 4] {
        let m = if self.chord {
            [1.0, dt, 0.0, 1.0]
        } else {
            let (s, c) = (2.0 * dt * self.half_theta.lane(0)).sin_cos();
            [c, s, -s, c]
        };
        m.map(L::splat)
    }
}

/// slerp(a, b; t) for end points that vary per lane; lanes whose points are antipodal set
/// their bit in `antipodal` (their output is then meaningless: the caller must not use it).
///
/// One square root and one division: with d₋ = |b − a|², d₊ = |b + a|² and
/// σ = √(d₋d₊) = S·C = 2 sin θ, the atan argument of [`chord_angle`] is
/// m/M = σ/max(d₋, d₊), or reduced (m − M)/(m + M) = (min − max)/(d₋ + d₊ + 2σ); one
/// reciprocal ρ = 1/(den·σ) gives both num/den = num·σ·ρ and 1/σ = den·ρ.
///
/// Short chords need no case of their own: σ is clamped to [`SIGMA_MIN`], the σ of a chord of
/// [`SMALL_CHORD`]. Below it the kernel evaluates the slerp of a fictitious angle θ′ ≈ 1e-9
/// with the true cos θ, which is a(1 − t) + bt to O(θ′²) ≈ 1e-18 — the chord, as wanted; above
/// it, the absolute error ε of sin tθ enters the point only as |b − a cos θ|·ε/σ ≤ ε.
#[inline(always)]
pub fn slerp<L: Lanes>(
    a: &Q4<L>,
    b: &Q4<L>,
    t: L,
    antipodal: &mut L::Mask,
    k: &Consts<L>,
) -> Q4<L> {
    let sq = |v: L| v * v;
    let (m, p) = (|i: usize| b[i] - a[i], |i: usize| b[i] + a[i]);
    let dm = (sq(m(0)) + sq(m(1))) + (sq(m(2)) + sq(m(3)));
    let dp = (sq(p(0)) + sq(p(1))) + (sq(p(2)) + sq(p(3)));
    *antipodal = L::or(*antipodal, dp.lt(k.k(K_ANTIPODAL_SQ)));
    let sigma = (dm * dp).sqrt().max(k.k(K_SIGMA_MIN));
    let (lo, hi) = (dm.min(dp), dm.max(dp));
    let reduce = (hi * k.k(K_TAN_PI_8)).lt(sigma);
    let num = L::select(reduce, lo - hi, sigma);
    let den = L::select(reduce, (lo + hi) + (sigma + sigma), hi);
    let rho = k.k(K_ONE) / (den * sigma);
    let half = atan_reduced(num * sigma * rho, reduce, dp.lt(dm), k);
    let (st, ct) = sin_cos_double(t * half, k);
    let kb = (st + st) * den * rho;
    let ka = ct - (dp - dm) * k.k(K_QUARTER) * kb;
    core::array::from_fn(|i| a[i] * ka + b[i] * kb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sphere::quat::from_wxyz;
    use crate::sphere::slerp::slerp_points;

    fn unit(v: [f64; 4]) -> [f64; 4] {
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.map(|x| x / n)
    }

    #[test]
    fn both_kernels_match_the_reference_slerp_to_its_conditioning_at_every_angle() {
        let a = unit([0.3, -0.5, 0.7, 0.1]);
        // b at angle θ from a along a fixed orthogonal direction u.
        let u0 = [0.2, 0.9, 0.1, -0.4];
        let dot: f64 = (0..4).map(|i| u0[i] * a[i]).sum();
        let u = unit(core::array::from_fn(|i| u0[i] - dot * a[i]));
        let mut worst = 0.0_f64;
        for th in [
            0.0,
            1e-12,
            5e-10,
            1e-9,
            1.5e-9,
            2e-9,
            1e-6,
            0.1,
            1.0,
            2.0,
            3.0,
            3.1,
            std::f64::consts::PI - 1e-7,
        ] {
            let b: [f64; 4] = core::array::from_fn(|i| a[i] * th.cos() + u[i] * th.sin());
            let arc = FixedArc::<f64>::new(a, b).unwrap();
            let k = constants::<f64>();
            for i in 0..=64 {
                let t = i as f64 / 64.0;
                let r = slerp_points(from_wxyz(a), from_wxyz(b), t).unwrap();
                let r = [r.w, r.x, r.y, r.z];
                let mut bad = false;
                let m = slerp(&a, &b, t, &mut bad, &k);
                let f = arc.point(t, &k);
                assert!(!bad);
                // The great circle through a and b is determined by them to ε/sin θ: that
                // is the accuracy to ask for near π; elsewhere a few ulps.
                let bound = if th > 1.6 { 2e-15 / th.sin() } else { 2e-15 };
                for c in 0..4 {
                    let e = (m[c] - r[c]).abs().max((f[c] - r[c]).abs());
                    worst = worst.max(e / bound);
                }
            }
        }
        assert!(worst <= 1.0, "worst |Δ| / bound = {worst}");
    }

    #[test]
    fn antipodal_points_are_reported() {
        let a = unit([0.3, -0.5, 0.7, 0.1]);
        let b = a.map(|x| -x);
        assert!(FixedArc::<f64>::new(a, b).is_none());
        let mut bad = false;
        let _ = slerp(&a, &b, 0.5, &mut bad, &constants());
        assert!(bad);
    }
}
