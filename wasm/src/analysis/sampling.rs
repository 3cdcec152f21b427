//! Curvature, torsion and rotation-minimizing frames of a whole [`Piecewise`] curve at equally
//! spaced samples, written into caller-provided buffers (no allocation), for plotting κ and τ
//! against the parameter or against arc length.
//!
//! *Parameter spacing*: the global parameter u ∈ [0, U], U = Σ Δ_i, u_j = U·j/(n−1);
//! segment i covers [u_i, u_i + Δ_i] and local t = (u − u_i)/Δ_i. A sample exactly at a joint
//! belongs to the outgoing segment (the last sample to the last segment at t = 1). Spans that
//! are not finite and positive count as 0 (the segment gets no interior samples); if none is
//! valid, every segment counts as span 1.
//!
//! *Arc-length spacing*: s ∈ [0, L], L = Σ L_i, s_j = L·j/(n−1); the local t of each sample is
//! found by [`super::arclength`](mod@super::arclength)'s safeguarded Newton iteration, bracketed by the previous
//! sample, to |s(t) − s_j| ≤ [`SAMPLING_REL_TOL`]·L_i. A curve of zero (or non-finite) length
//! falls back to parameter locations, with abscissa 0 (or NaN).
//!
//! *Per-segment spacing* ([`sample_segments`], the viewer's): every segment at its own
//! t_i = i/(m−1), i = 0..m−1, both ends included (a joint is sampled by both its segments),
//! with the curvature vector, torsion and the length of the polyline through the samples.
//!
//! κ and τ are invariants of the curve, so they are computed from each segment's local
//! derivatives ([`ParamCurve3::curvature`], [`ParamCurve3::torsion`]).

use glam::DVec3;

use super::arclength::{arclength, solve_in_bracket};
use super::curvature_vector;
use super::frames::{Frame, RotationMinimizingFrames};
use super::ParamCurve3;
use crate::curve::{BasisBezier, Piecewise};

/// Relative accuracy of arc lengths and of the arc-length inversion in the sampler.
pub const SAMPLING_REL_TOL: f64 = 1e-11;

/// How samples are spaced along the curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spacing {
    /// Equally spaced in the global parameter u (abscissa = u).
    Parameter,
    /// Equally spaced in arc length (abscissa = s).
    ArcLength,
}

/// Where a sample lies: segment index and local parameter t ∈ [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampleLocation {
    /// Segment index.
    pub segment: usize,
    /// Local parameter of the segment.
    pub t: f64,
}

/// What [`sample_curvature_torsion`] wrote.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CurvatureSummary {
    /// Number of samples written.
    pub count: usize,
    /// Samples where κ is undefined (written as NaN).
    pub undefined_curvature: usize,
    /// Samples where τ is undefined (written as NaN).
    pub undefined_torsion: usize,
    /// Largest defined κ (0 if none).
    pub max_curvature: f64,
    /// Largest defined |τ| (0 if none).
    pub max_abs_torsion: f64,
    /// The abscissa range: U (parameter spacing) or L (arc-length spacing).
    pub extent: f64,
}

fn valid_span(d: f64) -> bool {
    d.is_finite() && d > 0.0
}

/// Calls `f(j, abscissa, location)` for the `n` samples in order; returns the extent (U or L).
fn walk(
    curve: &Piecewise,
    spacing: Spacing,
    n: usize,
    mut f: impl FnMut(usize, f64, SampleLocation),
) -> f64 {
    let segs = curve.segments.len();
    if segs == 0 || n == 0 {
        return 0.0;
    }
    let frac = |j: usize| {
        if n > 1 {
            j as f64 / (n - 1) as f64
        } else {
            0.0
        }
    };
    if spacing == Spacing::ArcLength {
        let total: f64 = curve
            .segments
            .iter()
            .map(|s| arclength(s, 0.0, 1.0, SAMPLING_REL_TOL))
            .sum();
        if total.is_finite() && total > 0.0 {
            walk_arclength(curve, total, n, frac, &mut f);
            return total;
        }
        walk_parameter(curve, n, frac, |j, _, loc| f(j, total * frac(j), loc));
        return total;
    }
    walk_parameter(curve, n, frac, f)
}

fn walk_parameter(
    curve: &Piecewise,
    n: usize,
    frac: impl Fn(usize) -> f64,
    mut f: impl FnMut(usize, f64, SampleLocation),
) -> f64 {
    let segs = curve.segments.len();
    let any_valid = curve.spans.iter().take(segs).any(|d| valid_span(*d));
    let span = |i: usize| match curve.spans.get(i) {
        Some(d) if valid_span(*d) => *d,
        _ if any_valid => 0.0,
        _ => 1.0,
    };
    let total: f64 = (0..segs).map(span).sum();
    let (mut i, mut start) = (0usize, 0.0f64);
    for j in 0..n {
        let u = total * frac(j);
        while i + 1 < segs && u >= start + span(i) {
            start += span(i);
            i += 1;
        }
        let d = span(i);
        let t = if d > 0.0 {
            ((u - start) / d).clamp(0.0, 1.0)
        } else {
            0.0
        };
        f(j, u, SampleLocation { segment: i, t });
    }
    total
}

fn walk_arclength(
    curve: &Piecewise,
    total: f64,
    n: usize,
    frac: impl Fn(usize) -> f64,
    f: &mut impl FnMut(usize, f64, SampleLocation),
) {
    let segs = curve.segments.len();
    let seg_len = |i: usize| arclength(&curve.segments[i], 0.0, 1.0, SAMPLING_REL_TOL);
    let (mut i, mut start, mut len) = (0usize, 0.0f64, seg_len(0));
    // The previous sample in the current segment: (t, local arc length), the lower bracket.
    let mut prev = (0.0f64, 0.0f64);
    for j in 0..n {
        let s = total * frac(j);
        while i + 1 < segs && s >= start + len {
            start += len;
            i += 1;
            len = seg_len(i);
            prev = (0.0, 0.0);
        }
        let local = (s - start).clamp(0.0, len);
        let t = if j + 1 == n && i + 1 == segs {
            1.0
        } else {
            solve_in_bracket(
                &curve.segments[i],
                prev,
                (1.0, len),
                local,
                SAMPLING_REL_TOL,
            )
        };
        prev = (t, local);
        f(j, s, SampleLocation { segment: i, t });
    }
}

/// The locations and abscissae of `n = min(abscissa_out.len(), locations_out.len())` samples
/// (see the module doc); returns `n` (0 for a curve without segments).
pub fn sample_locations(
    curve: &Piecewise,
    spacing: Spacing,
    abscissa_out: &mut [f64],
    locations_out: &mut [SampleLocation],
) -> usize {
    let n = abscissa_out.len().min(locations_out.len());
    if curve.segments.is_empty() {
        return 0;
    }
    walk(curve, spacing, n, |j, a, loc| {
        abscissa_out[j] = a;
        locations_out[j] = loc;
    });
    n
}

/// κ and τ at `n = min` of the three buffer lengths equally spaced samples (see the module
/// doc): `abscissa_out[j]` gets u_j or s_j, `curvature_out[j]` κ, `torsion_out[j]` τ, with NaN
/// where the value is undefined (a cusp for κ; an inflection or straight part for τ), which
/// plotting code draws as a gap. Nothing is allocated.
pub fn sample_curvature_torsion(
    curve: &Piecewise,
    spacing: Spacing,
    abscissa_out: &mut [f64],
    curvature_out: &mut [f64],
    torsion_out: &mut [f64],
) -> CurvatureSummary {
    let n = abscissa_out
        .len()
        .min(curvature_out.len())
        .min(torsion_out.len());
    let mut sum = CurvatureSummary::default();
    if curve.segments.is_empty() {
        return sum;
    }
    sum.count = n;
    sum.extent = walk(curve, spacing, n, |j, a, loc| {
        let seg = &curve.segments[loc.segment];
        abscissa_out[j] = a;
        match seg.curvature(loc.t) {
            Some(k) => {
                curvature_out[j] = k;
                sum.max_curvature = sum.max_curvature.max(k);
            }
            None => {
                curvature_out[j] = f64::NAN;
                sum.undefined_curvature += 1;
            }
        }
        match seg.torsion(loc.t) {
            Some(tau) => {
                torsion_out[j] = tau;
                sum.max_abs_torsion = sum.max_abs_torsion.max(tau.abs());
            }
            None => {
                torsion_out[j] = f64::NAN;
                sum.undefined_torsion += 1;
            }
        }
    });
    sum
}

/// Rotation-minimizing frames at `n = min(abscissa_out.len(), frames_out.len())` equally
/// spaced samples of the whole curve, from `initial_normal` (projected orthogonally to the
/// first tangent), by double reflection across segment boundaries too; returns `n`. The
/// frame's point is `curve.segments[loc.segment].point(loc.t)` for the locations of
/// [`sample_locations`] with the same spacing. On a closed curve the last frame generally
/// differs from the first by a rotation about T (the holonomy of the RMF, ∮τ ds mod 2π for
/// a curve with an osculating plane throughout); it is not corrected here.
pub fn sample_rmf(
    curve: &Piecewise,
    spacing: Spacing,
    initial_normal: DVec3,
    abscissa_out: &mut [f64],
    frames_out: &mut [Frame],
) -> usize {
    let n = abscissa_out.len().min(frames_out.len());
    if curve.segments.is_empty() {
        return 0;
    }
    let mut rmf = RotationMinimizingFrames::new(initial_normal);
    walk(curve, spacing, n, |j, a, loc| {
        let seg = &curve.segments[loc.segment];
        abscissa_out[j] = a;
        frames_out[j] = rmf.push(seg.point(loc.t), seg.d1(loc.t));
    });
    n
}

/// One sample of [`sample_segments`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentSample {
    /// Segment index.
    pub segment: usize,
    /// Index of the sample in its segment (local t = index/(m−1)).
    pub index: usize,
    /// The point r(t).
    pub point: DVec3,
    /// The curvature vector (r″ − (r″·T)T)/|r′|² ([`curvature_vector`]); `None` where r′
    /// vanishes.
    pub curvature_vector: Option<DVec3>,
    /// κ = |curvature vector|, where it is defined.
    pub curvature: Option<f64>,
    /// τ = (r′×r″)·r‴/|r′×r″|² ([`ParamCurve3::torsion`]), computed only where κ is defined;
    /// `None` there too where r′×r″ vanishes (straight parts, inflections).
    pub torsion: Option<f64>,
    /// Length of the polyline through all samples so far, from the first sample of the curve
    /// (the chord from a segment's last sample to the next one's first included).
    pub polyline_length: f64,
}

/// What [`sample_segments`] visited.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentSummary {
    /// Number of samples.
    pub count: usize,
    /// Samples where κ is undefined.
    pub undefined_curvature: usize,
    /// Largest defined κ (0 if none).
    pub max_curvature: f64,
}

/// Calls `f` for `per_segment` samples of every segment in order, at local t = i/(m−1)
/// (t = 0 alone when m = 1), with the point, curvature vector, κ, τ and the polyline length
/// (see the module doc); allocates nothing. Each segment is [`sample_segment`]'s walk, its
/// polyline length offset by the length so far and the chord from the previous segment's
/// last sample.
pub fn sample_segments(
    curve: &Piecewise,
    per_segment: usize,
    mut f: impl FnMut(&SegmentSample),
) -> SegmentSummary {
    let mut sum = SegmentSummary::default();
    let mut start = 0.0;
    let mut prev: Option<DVec3> = None;
    for (segment, seg) in curve.segments.iter().enumerate() {
        if let Some(q) = prev {
            start += (seg.point(0.0) - q).length();
        }
        let mut last = SegmentSample::default();
        let s = sample_segment(seg, segment, per_segment, |x| {
            last = *x;
            f(&SegmentSample {
                polyline_length: start + x.polyline_length,
                ..*x
            })
        });
        start += last.polyline_length;
        prev = Some(last.point);
        sum.count += s.count;
        sum.undefined_curvature += s.undefined_curvature;
        sum.max_curvature = sum.max_curvature.max(s.max_curvature);
    }
    sum
}

/// One segment's walk of [`sample_segments`]: `per_segment` samples at t = i/(m−1) (t = 0
/// alone when m = 1), `segment` its index, the polyline length counted from the segment's
/// first sample. The viewer resamples an edited segment alone with it (a local edit costs
/// the segments it touches).
pub fn sample_segment(
    seg: &BasisBezier,
    segment: usize,
    per_segment: usize,
    mut f: impl FnMut(&SegmentSample),
) -> SegmentSummary {
    let step = if per_segment > 1 {
        1.0 / (per_segment - 1) as f64
    } else {
        0.0
    };
    let mut sum = SegmentSummary::default();
    let mut length = 0.0;
    let mut prev: Option<DVec3> = None;
    for index in 0..per_segment {
        let t = index as f64 * step;
        let point = seg.point(t);
        let kv = curvature_vector(seg.d1(t), seg.d2(t));
        let curvature = kv.map(|v| v.length());
        match curvature {
            Some(k) => sum.max_curvature = sum.max_curvature.max(k),
            None => sum.undefined_curvature += 1,
        }
        if let Some(q) = prev {
            length += (point - q).length();
        }
        prev = Some(point);
        f(&SegmentSample {
            segment,
            index,
            point,
            curvature_vector: kv,
            curvature,
            torsion: kv.and_then(|_| seg.torsion(t)),
            polyline_length: length,
        });
        sum.count += 1;
    }
    sum
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::analysis::test_curves::{cubic_bezier, space_polygon, uniform_bspline};

    fn spline() -> Piecewise {
        let mut pw = uniform_bspline(&space_polygon(), false);
        pw.spans = vec![0.5, 2.0, 1.0, 0.5];
        pw
    }

    #[test]
    fn parameter_spacing_locations() {
        let pw = spline();
        let n = 101;
        let mut a = vec![0.0; n];
        let mut loc = vec![SampleLocation::default(); n];
        assert_eq!(
            sample_locations(&pw, Spacing::Parameter, &mut a, &mut loc),
            n
        );
        let total = pw.total_span();
        assert_eq!(a[0], 0.0);
        assert!((a[n - 1] - total).abs() < 1e-15);
        let starts = [0.0, 0.5, 2.5, 3.5];
        for j in 0..n {
            let SampleLocation { segment: i, t } = loc[j];
            assert!((starts[i] + t * pw.spans[i] - a[j]).abs() < 1e-14, "{j}");
            assert!((0.0..=1.0).contains(&t));
            if j > 0 {
                assert!(a[j] > a[j - 1]);
            }
        }
        // u = 0.5 is the first joint: it belongs to the outgoing segment.
        let mut a1 = [0.0; 9];
        let mut l1 = [SampleLocation::default(); 9];
        sample_locations(&pw, Spacing::Parameter, &mut a1, &mut l1);
        assert_eq!(l1[1], SampleLocation { segment: 1, t: 0.0 });
        assert_eq!(l1[8], SampleLocation { segment: 3, t: 1.0 });
    }

    #[test]
    fn arclength_spacing_locations() {
        let pw = spline();
        let n = 257;
        let mut a = vec![0.0; n];
        let mut loc = vec![SampleLocation::default(); n];
        sample_locations(&pw, Spacing::ArcLength, &mut a, &mut loc);
        let lens: Vec<f64> = pw
            .segments
            .iter()
            .map(|s| arclength(s, 0.0, 1.0, 1e-13))
            .collect();
        let total: f64 = lens.iter().sum();
        assert!((a[n - 1] - total).abs() < 1e-12 * total);
        let mut worst: f64 = 0.0;
        for j in 0..n {
            let SampleLocation { segment: i, t } = loc[j];
            let s = lens[..i].iter().sum::<f64>() + arclength(&pw.segments[i], 0.0, t, 1e-13);
            worst = worst.max((s - a[j]).abs() / total);
            assert!((a[j] - total * j as f64 / (n - 1) as f64).abs() < 1e-12 * total);
        }
        // Measured: about 1e-15.
        assert!(worst < 1e-10, "worst arc-length error {worst:e}");
    }

    #[test]
    fn curvature_and_torsion_buffers() {
        let pw = spline();
        let n = 200;
        for spacing in [Spacing::Parameter, Spacing::ArcLength] {
            let (mut a, mut k, mut tau) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            let mut loc = vec![SampleLocation::default(); n];
            let sum = sample_curvature_torsion(&pw, spacing, &mut a, &mut k, &mut tau);
            sample_locations(&pw, spacing, &mut vec![0.0; n], &mut loc);
            assert_eq!(sum.count, n);
            for j in 0..n {
                let seg = &pw.segments[loc[j].segment];
                assert_eq!(Some(k[j]), seg.curvature(loc[j].t));
                assert_eq!(Some(tau[j]), seg.torsion(loc[j].t));
            }
            assert_eq!((sum.undefined_curvature, sum.undefined_torsion), (0, 0));
            assert_eq!(sum.max_curvature, k.iter().cloned().fold(0.0, f64::max));
            assert!(sum.max_abs_torsion > 0.0);
        }
    }

    #[test]
    fn planar_spline_has_zero_torsion_everywhere() {
        let d: Vec<DVec3> = space_polygon()
            .iter()
            .map(|p| DVec3::new(p.x, p.y, 0.0))
            .collect();
        let pw = uniform_bspline(&d, true);
        let n = 300;
        let (mut a, mut k, mut tau) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let sum = sample_curvature_torsion(&pw, Spacing::ArcLength, &mut a, &mut k, &mut tau);
        assert_eq!(sum.max_abs_torsion, 0.0);
        assert!(tau.iter().all(|t| t.is_nan() || *t == 0.0));
        assert!(sum.max_curvature > 0.0);
    }

    #[test]
    fn degenerate_curves_write_nan_not_garbage() {
        let empty = Piecewise::uniform(vec![], false);
        let (mut a, mut k, mut tau) = (vec![1.0; 5], vec![1.0; 5], vec![1.0; 5]);
        let sum = sample_curvature_torsion(&empty, Spacing::ArcLength, &mut a, &mut k, &mut tau);
        assert_eq!(sum.count, 0);
        // A point: zero length (up to rounding in Σ P b_i′), κ undefined everywhere.
        let dot = Piecewise::uniform(vec![cubic_bezier([DVec3::ONE; 4])], false);
        let sum = sample_curvature_torsion(&dot, Spacing::ArcLength, &mut a, &mut k, &mut tau);
        assert_eq!((sum.count, sum.undefined_curvature), (5, 5));
        assert!(a.iter().all(|v| (0.0..1e-14).contains(v)), "{a:?}");
        assert!(k.iter().chain(tau.iter()).all(|v| v.is_nan()));
        // A collapsed middle segment is skipped by the arc-length walk.
        let pw = spline();
        let end = pw.segments[0].point(1.0);
        let mut segs = pw.segments.clone();
        segs.insert(1, cubic_bezier([end; 4]));
        let collapsed = Piecewise::uniform(segs, false);
        let mut loc = vec![SampleLocation::default(); 64];
        sample_locations(&collapsed, Spacing::ArcLength, &mut vec![0.0; 64], &mut loc);
        assert!(loc
            .iter()
            .all(|l| l.segment != 1 || l.t == 0.0 || l.t == 1.0));
        // Buffers of different lengths: the shortest wins.
        let (mut a, mut k, mut tau) = (vec![0.0; 7], vec![0.0; 3], vec![0.0; 9]);
        let sum = sample_curvature_torsion(&pw, Spacing::Parameter, &mut a, &mut k, &mut tau);
        assert_eq!(sum.count, 3);
        // Invalid spans: uniform fallback.
        let mut bad = pw.clone();
        bad.spans = vec![f64::NAN; 4];
        let mut loc = vec![SampleLocation::default(); 5];
        sample_locations(&bad, Spacing::Parameter, &mut [0.0; 5], &mut loc);
        assert_eq!(loc[2], SampleLocation { segment: 2, t: 0.0 });
    }

    #[test]
    fn rmf_over_the_whole_curve_is_orthonormal_and_continuous() {
        let pw = uniform_bspline(&space_polygon(), true);
        let n = 2000;
        let mut a = vec![0.0; n];
        let mut frames = vec![Frame::default(); n];
        assert_eq!(
            sample_rmf(&pw, Spacing::ArcLength, DVec3::Z, &mut a, &mut frames),
            n
        );
        for w in frames.windows(2) {
            let f = w[1];
            assert!((f.tangent.cross(f.normal) - f.binormal).length() < 1e-12);
            assert!(f.tangent.dot(f.normal).abs() < 1e-12);
            assert!((f.normal.length() - 1.0).abs() < 1e-12);
            // r′ = −(r·T′)T: the normal turns no more than the tangent, so no jumps at the
            // joints (the curve is C2) and no twist anywhere.
            let (dn, dt) = (
                (w[1].normal - w[0].normal).length(),
                (w[1].tangent - w[0].tangent).length(),
            );
            assert!(dn <= 1.001 * dt + 1e-12, "{dn} > {dt}");
        }
    }

    /// The per-segment walk: both ends of every segment, κ equal to the segment's own, no τ
    /// on a planar curve, and a polyline length that grows, stays below the arc length and
    /// converges to it as the samples get denser (chords of a smooth curve: error O(h²)).
    #[test]
    fn per_segment_samples_and_polyline_length() {
        let pw = uniform_bspline(&space_polygon(), false);
        let true_length: f64 = pw
            .segments
            .iter()
            .map(|s| arclength(s, 0.0, 1.0, 1e-13))
            .sum();
        let mut errors = Vec::new();
        for m in [17, 65, 257] {
            let mut seen = Vec::new();
            let sum = sample_segments(&pw, m, |s| seen.push(*s));
            assert_eq!(sum.count, m * pw.len());
            assert_eq!(seen.len(), sum.count);
            for s in &seen {
                let seg = &pw.segments[s.segment];
                let t = s.index as f64 / (m - 1) as f64;
                assert_eq!(s.point, seg.point(t));
                let k = seg.curvature(t).unwrap();
                assert!((s.curvature.unwrap() - k).abs() <= 1e-12 * (1.0 + k));
                assert_eq!(s.torsion, seg.torsion(t));
            }
            assert!(seen
                .windows(2)
                .all(|w| w[1].polyline_length >= w[0].polyline_length));
            let last = seen.last().unwrap().polyline_length;
            assert!(last <= true_length * (1.0 + 1e-12));
            errors.push(true_length - last);
            let max = seen.iter().filter_map(|s| s.curvature).fold(0.0, f64::max);
            assert_eq!((sum.max_curvature, sum.undefined_curvature), (max, 0));
        }
        // Four times the samples: about a sixteenth of the error.
        assert!(
            errors[1] < errors[0] / 10.0 && errors[2] < errors[1] / 10.0,
            "{errors:?}"
        );
        let flat: Vec<DVec3> = space_polygon()
            .iter()
            .map(|p| DVec3::new(p.x, p.y, 0.0))
            .collect();
        let planar = uniform_bspline(&flat, true);
        sample_segments(&planar, 33, |s| {
            assert!(s.torsion.is_none_or(|t| t == 0.0), "{:?}", s.torsion)
        });
        // A point: κ undefined everywhere, no τ, zero length; one sample per segment at t = 0.
        let dot = Piecewise::uniform(vec![cubic_bezier([DVec3::ONE; 4])], false);
        let sum = sample_segments(&dot, 5, |s| {
            assert_eq!((s.curvature, s.torsion), (None, None));
            assert!(s.polyline_length < 1e-14);
        });
        assert_eq!((sum.count, sum.undefined_curvature), (5, 5));
        let mut ts = Vec::new();
        sample_segments(&pw, 1, |s| ts.push(s.point));
        assert_eq!(
            ts,
            pw.segments.iter().map(|s| s.point(0.0)).collect::<Vec<_>>()
        );
    }
}
