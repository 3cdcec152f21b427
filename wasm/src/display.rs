//! f64 → f32 for the viewer's display buffers (what the GPU draws), written once for R³ and
//! S³. Mathematics stays in f64; these buffers are for drawing only.

use glam::DVec3;

/// f64 → f32, saturating at ±f32::MAX: a finite f64 beyond the f32 range must not become ∞
/// in a GPU buffer (NaN stays NaN; callers never pass one).
pub fn f32s(x: f64) -> f32 {
    x.clamp(-(f32::MAX as f64), f32::MAX as f64) as f32
}

/// A point as three saturated f32.
pub fn f32s3(p: DVec3) -> [f32; 3] {
    [f32s(p.x), f32s(p.y), f32s(p.z)]
}

/// Appends one line segment a → b (six f32). A segment whose f32 end points coincide
/// (consecutive samples at a cusp, a zero-length comb tooth, a curve point at the projection
/// pole) gets its end moved by one ulp: the line shader normalises the segment's direction,
/// and a zero direction gives NaN vertices that software rasterizers (SwiftShader) can turn
/// into screen-filling triangles — seconds per frame.
pub fn push_segment(out: &mut Vec<f32>, a: DVec3, b: DVec3) {
    out.extend_from_slice(&segment_f32(a, b));
}

/// [`push_segment`]'s six f32, written into `out` (six values) in place: a local edit
/// rewrites its segments' slots of a buffer.
pub fn put_segment(out: &mut [f32], a: DVec3, b: DVec3) {
    out.copy_from_slice(&segment_f32(a, b));
}

fn segment_f32(a: DVec3, b: DVec3) -> [f32; 6] {
    let a = f32s3(a);
    let mut b = f32s3(b);
    if a == b {
        b[0] = if b[0] < f32::MAX {
            b[0].next_up()
        } else {
            b[0].next_down()
        };
    }
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturates_instead_of_overflowing() {
        assert_eq!(f32s(1e300), f32::MAX);
        assert_eq!(f32s(-1e300), -f32::MAX);
        assert_eq!(f32s(0.5), 0.5);
    }

    #[test]
    fn a_segment_is_never_of_zero_length() {
        for (a, b) in [
            (DVec3::ZERO, DVec3::ZERO),
            (DVec3::splat(1.0), DVec3::splat(1.0 + 1e-12)),
            (DVec3::splat(1e300), DVec3::splat(2e300)),
            (DVec3::new(-1e300, 0.0, 0.0), DVec3::new(-1e300, 0.0, 0.0)),
        ] {
            let mut out = Vec::new();
            push_segment(&mut out, a, b);
            assert_eq!(out.len(), 6);
            assert!(out.iter().all(|x| x.is_finite()));
            assert_ne!(out[..3], out[3..], "{a} → {b}");
        }
    }
}
