//! Curvature of a regular curve from its first two derivatives (MATH.md, "Conventions").

use glam::DVec3;

/// Relative size below which |r′| counts as zero (the curve is not regular there).
const REGULAR_EPS: f64 = 1e-12;

/// κ = |r′ × r″| / |r′|³, or `None` where |r′| vanishes.
pub fn curvature(d1: DVec3, d2: DVec3) -> Option<f64> {
    let speed = d1.length();
    let scale = speed.max(d2.length()).max(1.0);
    if speed.is_nan() || speed <= REGULAR_EPS * scale {
        return None;
    }
    let k = d1.cross(d2).length() / (speed * speed * speed);
    k.is_finite().then_some(k)
}

/// The curvature vector (r″ − (r″·T)T) / |r′|², T = r′/|r′|: it points to the centre of
/// curvature and has length κ. `None` where |r′| vanishes.
pub fn curvature_vector(d1: DVec3, d2: DVec3) -> Option<DVec3> {
    let speed = d1.length();
    let scale = speed.max(d2.length()).max(1.0);
    if speed.is_nan() || speed <= REGULAR_EPS * scale {
        return None;
    }
    let tangent = d1 / speed;
    let v = (d2 - d2.dot(tangent) * tangent) / (speed * speed);
    v.is_finite().then_some(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_of_radius_two() {
        // r(t) = 2(cos t, sin t, 0): κ = 1/2 everywhere, vector towards the origin.
        let t: f64 = 0.7;
        let d1 = DVec3::new(-2.0 * t.sin(), 2.0 * t.cos(), 0.0);
        let d2 = DVec3::new(-2.0 * t.cos(), -2.0 * t.sin(), 0.0);
        assert!((curvature(d1, d2).unwrap() - 0.5).abs() < 1e-15);
        let v = curvature_vector(d1, d2).unwrap();
        assert!((v - DVec3::new(-0.5 * t.cos(), -0.5 * t.sin(), 0.0)).length() < 1e-15);
    }

    #[test]
    fn undefined_where_speed_vanishes() {
        assert_eq!(curvature(DVec3::ZERO, DVec3::X), None);
        assert_eq!(curvature_vector(DVec3::ZERO, DVec3::ZERO), None);
    }

    #[test]
    fn straight_line_is_flat() {
        assert_eq!(curvature(DVec3::X, DVec3::X * 3.0), Some(0.0));
    }
}
