//! Dragging a point of S³ in a projected view: the point shown where the pointer is.

use glam::{DQuat, DVec3};

use super::projection::Projection;
use super::quat::{from_wxyz, try_normalize};
use super::sampling::Projector;

/// For the w = 0 view: the radius ρ = √(1 − h²) of the sphere of R³ on which the unit q is
/// dragged, h its hidden component (z after the rotation); `None` for the stereographic
/// projections (which are onto R³).
pub fn hidden_radius(projector: &Projector, q: DQuat) -> Option<f64> {
    if projector.projection != Projection::DropFourth {
        return None;
    }
    let h = projector.rotation.apply(q).z.clamp(-1.0, 1.0);
    Some((1.0 - h * h).max(0.0).sqrt())
}

/// The point of S³ shown at `p` when the current image of `current` is being moved there:
/// the inverse of the stereographic projections (defined on all of R³); for `w0`, the point
/// keeps its hidden (fourth, after rotation) component h — p is put on the sphere of radius
/// √(1 − h²) — so that dragging moves it within its slice (for the thesis's data, h = 0: the
/// unit sphere). `None` for non-finite p.
pub fn unproject_drag(projector: &Projector, current: DQuat, p: DVec3) -> Option<DQuat> {
    if !p.is_finite() {
        return None;
    }
    let rotated = match projector.projection {
        Projection::DropFourth => {
            let cur = projector.rotation.apply(current);
            let h = cur.z.clamp(-1.0, 1.0);
            let rho = (1.0 - h * h).max(0.0).sqrt();
            let r = p.length();
            if rho > 1e-3 {
                let dir = if r > 0.0 {
                    p / r
                } else {
                    DVec3::new(cur.w, cur.x, cur.y).normalize_or(DVec3::X)
                };
                let v = dir * rho;
                from_wxyz([v.x, v.y, v.z, h])
            } else {
                // A point at the hidden pole: leave its slice, staying on the side of h.
                let v = if r > 1.0 { p / r } else { p };
                let z = (1.0 - v.length_squared()).max(0.0).sqrt();
                from_wxyz([v.x, v.y, v.z, if h < 0.0 { -z } else { z }])
            }
        }
        _ => projector.projection.unproject(p)?,
    };
    try_normalize(projector.rotation.inverse().apply(rotated))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::projection::{rotation_from_angles, Rotation4};
    use crate::sphere::sampling::SampleOptions;

    /// Stereographic: dropping a point where it is shown gives it back, and anywhere is on S³;
    /// w0 with a rotation: the hidden component is kept and the point lands on its sphere
    /// of radius ρ in the dragged direction.
    #[test]
    fn dragging_stays_on_s3_and_in_its_slice() {
        let mut pr = Projector {
            projection: Projection::default(),
            rotation: Rotation4::IDENTITY,
            options: SampleOptions::default(),
        };
        let q = try_normalize(from_wxyz([0.3, -0.5, 0.7, 0.2])).unwrap();
        let p = pr.view(q).unwrap();
        assert!((unproject_drag(&pr, q, p).unwrap() - q).length() < 1e-12);
        let far = unproject_drag(&pr, q, DVec3::new(3.0, -2.0, 7.0)).unwrap();
        assert!((far.length() - 1.0).abs() < 1e-15);
        assert!(unproject_drag(&pr, q, DVec3::new(f64::NAN, 0.0, 0.0)).is_none());
        assert_eq!(hidden_radius(&pr, q), None);
        pr.projection = Projection::DropFourth;
        pr.rotation = rotation_from_angles(&[0.2, 0.0, 0.4, 0.0, 0.3, 0.0]).unwrap();
        let h0 = pr.rotation.apply(q).z;
        let rho = hidden_radius(&pr, q).unwrap();
        assert!((rho - (1.0 - h0 * h0).sqrt()).abs() < 1e-15);
        let target = DVec3::new(0.1, 2.0, -0.3);
        let moved = unproject_drag(&pr, q, target).unwrap();
        assert!((pr.rotation.apply(moved).z - h0).abs() < 1e-12);
        let shown = Projection::DropFourth
            .project(pr.rotation.apply(moved))
            .unwrap();
        assert!((shown.length() - rho).abs() < 1e-12);
        assert!((shown.normalize() - target.normalize()).length() < 1e-12);
    }
}
