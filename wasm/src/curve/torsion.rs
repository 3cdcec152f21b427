//! Torsion of a curve from its first three derivatives:
//!
//! ```text
//! τ = (r′ × r″) · r‴ / |r′ × r″|²
//! ```
//!
//! (positive for a right-handed helix (a cos t, a sin t, b t), b > 0: τ = b/(a² + b²)).
//! Invariant under regular reparametrization, so a segment's local parameter may be used.
//! τ is undefined where the osculating plane is, i.e. where r′ × r″ vanishes: inflections,
//! straight parts, cusps (see [`osculating_cross`] for the threshold).

use glam::DVec3;

/// Relative size of |r′ × r″| below which the osculating plane counts as undefined:
/// |r′ × r″| ≤ `OSCULATING_EPS` · |r′| · max(|r′|, |r″|). On a segment whose parameter runs
/// over [0, 1], |r′| is a length of the order of the segment's size, so this says
/// "sin∠(r′, r″) ≤ 10⁻¹⁰, or κ·|r′| ≤ 10⁻¹⁰ (straight to 10⁻¹⁰ of its own size)". Rounding in
/// r′ × r″ is about 10⁻¹⁶ of the same scale, so genuine curvature is never mistaken for zero,
/// and rounding noise on a straight piece (r″ ≈ 0 in an arbitrary direction) is never taken
/// for an osculating plane.
pub const OSCULATING_EPS: f64 = 1e-10;

/// r′ × r″ where it defines an osculating plane (see [`OSCULATING_EPS`]), else `None`
/// (also for non-finite input).
pub fn osculating_cross(d1: DVec3, d2: DVec3) -> Option<DVec3> {
    let c = d1.cross(d2);
    let threshold = OSCULATING_EPS * d1.length() * d1.length().max(d2.length());
    // Written so that NaN compares false and gives None.
    (c.length() > threshold && c.is_finite()).then_some(c)
}

/// τ = (r′ × r″) · r‴ / |r′ × r″|², or `None` where r′ × r″ vanishes (see
/// [`OSCULATING_EPS`]) or the input is not finite.
pub fn torsion(d1: DVec3, d2: DVec3, d3: DVec3) -> Option<f64> {
    let c = osculating_cross(d1, d2)?;
    let tau = c.dot(d3) / c.length_squared();
    tau.is_finite().then_some(tau)
}
