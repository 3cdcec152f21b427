//! The R³ viewer's local updates (issue 15: an edit costs what it touches). The sampler keeps
//! the build its buffers show; after a new build it compares the two segment by segment —
//! control (Bézier) points, knot span and the segment's own shape parameters — and resamples
//! only the segments that differ, into their fixed slots of every buffer. The joints of those
//! segments are analysed again, and the quantities that depend on the whole curve are kept
//! so that they stay cheap:
//! - the largest κ and the count of undefined κ, from per-segment summaries;
//! - the arc length by prefix sums: each segment's polyline length is kept from its own first
//!   sample, and the cumulative length (what a plot over arc length reads) is made on request
//!   ([`ViewSampler::arc_lengths`]);
//! - the comb's tooth cap (the polygon's diagonal): when it changes, only the segments whose
//!   longest tooth exceeds the smaller cap are resampled;
//! - the joints' scale (the polygon size of `continuity::polygon_size`): each joint's ends (the
//!   points and derivatives its analysis reads) are kept, so when the size changes every joint
//!   is re-classified from them by arithmetic alone, and only the edited segments' joints are
//!   measured again.
//!
//! A change of the layout — family, degree, topology, samples per segment, comb scale — or of
//! a global shape parameter resamples everything. A local update's outputs equal a fresh
//! sampler's on the same inputs (tested below for every family).

use glam::DVec3;

use super::continuity::{classify, joint_ends, polygon_size, JointEnds, Residual, Tolerances};
use super::sample_segment;
use super::viewer::{ViewSampler, JOINT_STRIDE, MAX_GLOBAL};
use crate::basis::MAX_FUNCTIONS;
use crate::curve::{BasisBezier, Piecewise};
use crate::display::{f32s, push_segment, put_segment};
use crate::error::CurveError;
use crate::registry::{Construction, Topology};

/// One segment's summary of its last sampling.
#[derive(Clone, Copy, Debug, Default)]
pub struct SegmentStats {
    max_curvature: f64,
    undefined: usize,
    /// Polyline length through the segment's samples.
    length: f64,
    /// Longest comb tooth before the cap.
    longest_tooth: f64,
}

/// The sampler's memory of its last sampling (see the module doc).
#[derive(Debug)]
pub struct LocalState {
    /// The previous build: before a sampling, the build the buffers show.
    pub(crate) spare: Piecewise,
    /// What the buffers were sampled with: samples per segment, comb scale (bits), segments,
    /// closed. `None`: the next sampling rewrites every segment.
    pub(crate) layout: Option<(usize, u64, usize, bool)>,
    global: [f64; MAX_GLOBAL],
    segment: Vec<f64>,
    stats: Vec<SegmentStats>,
    /// Per sample: the polyline length from its segment's first sample.
    pub(crate) arclen: Vec<f32>,
    /// Per segment: the cumulative length at its first sample; then the total.
    pub(crate) starts: Vec<f64>,
    arclen_current: bool,
    max_tooth: f64,
    joint_scale: f64,
    /// Segments `first..end` were resampled by the last update (the range round them all:
    /// an edit of a closed polygon's first points resamples the first and the last ones).
    pub(crate) changed: (usize, usize),
    /// How many segments the last update resampled.
    pub(crate) resampled: usize,
    /// Joints `first..end` were analysed again by the last update (for a closed curve the
    /// closing joint is the last).
    pub(crate) changed_joints: (usize, usize),
    /// The polygon the buffers show.
    points: Vec<DVec3>,
    /// The last sampling rewrote every segment; else `redone` names the segments it did.
    full: bool,
    redone: Vec<bool>,
    /// What each joint's analysis read of its segments (re-classified when the scale changes).
    ends: Vec<JointEnds>,
    /// The last build was local ([`ViewSampler::build_locally`]): `marks` names its segments.
    pub(crate) in_place: bool,
    marks: Vec<bool>,
}

impl Default for LocalState {
    fn default() -> Self {
        LocalState {
            spare: Piecewise::uniform(Vec::new(), false),
            layout: None,
            global: [0.0; MAX_GLOBAL],
            segment: Vec::new(),
            stats: Vec::new(),
            arclen: Vec::new(),
            starts: Vec::new(),
            arclen_current: false,
            max_tooth: 0.0,
            joint_scale: 0.0,
            changed: (0, 0),
            resampled: 0,
            changed_joints: (0, 0),
            points: Vec::new(),
            full: true,
            redone: Vec::new(),
            ends: Vec::new(),
            in_place: false,
            marks: Vec::new(),
        }
    }
}

/// Line segments per curve segment in the comb: a tooth per sample and the envelope between
/// consecutive teeth.
const fn comb_slots(per: usize) -> usize {
    2 * per - 1
}

impl ViewSampler {
    /// The samples r(t), κ(t) = |k(t)| and τ(t) = (r′×r″)·r‴/|r′×r″|² (0 where undefined:
    /// cusps, and for τ straight parts and inflections), the polyline length, the curve's
    /// polyline, and the curvature comb: at each sample a tooth r − s·k (k the curvature
    /// vector (r″ − (r″·T)T)/|r′|², MATH.md; drawn on the convex side, its length capped at
    /// the polygon's bounding-box diagonal) and the envelope through the tooth ends (within a
    /// segment). The thesis's curvature (1.1; continuity of κ at the joints, 2.1–2.2). Only the
    /// segments that changed since the last sampling are sampled again (module doc).
    pub(crate) fn sample_curve(&mut self, per: usize, comb_scale: f64) {
        let n = self.curve.segments.len();
        // Teeth are capped at the polygon's diagonal: near a cusp κ grows without bound, and a
        // tooth thousands of polygons long is unreadable and very slow to rasterize.
        let (lo, hi) = self.scratch[..self.point_count].iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(a, b), p| (a.min(*p), b.max(*p)),
        );
        let max_tooth = (hi - lo).length().max(1e-12);
        let key = (per, comb_scale.to_bits(), n, self.curve.closed);
        let ks = self.counts[1];
        let full = self.local.layout != Some(key)
            || self.local.global[..] != self.global_in[..]
            || (!self.local.in_place && self.local.spare.segments.len() != n);
        if full {
            self.samples.resize(3 * per * n, 0.0);
            self.curvature.resize(per * n, 0.0);
            self.torsion.resize(per * n, 0.0);
            self.local.arclen.resize(per * n, 0.0);
            self.line.resize(6 * (per - 1) * n, 0.0);
            self.comb.resize(6 * comb_slots(per) * n, 0.0);
            self.local.stats.resize(n, SegmentStats::default());
        }
        let cap = self.local.max_tooth.min(max_tooth);
        let cap_moved = self.local.max_tooth.to_bits() != max_tooth.to_bits();
        let (mut first, mut end) = (n, 0);
        self.local.full = full;
        self.local.redone.clear();
        self.local.redone.resize(n, false);
        self.local.resampled = 0;
        for j in 0..n {
            let redo = full
                || (cap_moved && self.local.stats[j].longest_tooth > cap)
                || if self.local.in_place {
                    self.local.marks[j]
                } else {
                    let (a, b) = (&self.curve.segments[j], &self.local.spare.segments[j]);
                    a.points() != b.points()
                        || self.curve.spans[j].to_bits() != self.local.spare.spans[j].to_bits()
                        || self.segment_in[j * ks..(j + 1) * ks]
                            != self.local.segment[j * ks..(j + 1) * ks]
                };
            if redo {
                self.local.redone[j] = true;
                self.sample_one(j, per, comb_scale, max_tooth);
                self.local.resampled += 1;
                first = first.min(j);
                end = j + 1;
            }
        }
        self.local.changed = if first < end { (first, end) } else { (0, 0) };
        self.local.layout = Some(key);
        self.local.max_tooth = max_tooth;
        self.local.global = self.global_in;
        self.local.segment.clear();
        self.local
            .segment
            .extend_from_slice(&self.segment_in[..ks * n]);
        self.summarise(per);
    }

    /// The control polygon (with its closing edge when closed) and every segment's control
    /// net (for the Gamma- and Beta-splines: their Bézier points, 2.1–2.2). After a local
    /// update only the edges of the moved points and the nets of the resampled segments are
    /// written again.
    pub(crate) fn draw_polygons(&mut self) {
        let pts = &self.scratch[..self.point_count];
        let m = pts.len();
        let closing = self.closed && m > 2;
        let edges = m.saturating_sub(1) + usize::from(closing);
        let local =
            !self.local.full && self.polygon.len() == 6 * edges && self.local.points.len() == m;
        if local {
            for p in (0..m).filter(|&p| pts[p] != self.local.points[p]) {
                // Edge e runs from point e to e + 1; the closing edge m − 1 back to point 0.
                let before = if p > 0 {
                    Some(p - 1)
                } else if closing {
                    Some(m - 1)
                } else {
                    None
                };
                let after = (p + 1 < m || closing).then_some(p);
                for e in [before, after].into_iter().flatten() {
                    put_segment(
                        &mut self.polygon[6 * e..6 * e + 6],
                        pts[e],
                        pts[(e + 1) % m],
                    );
                }
            }
        } else {
            self.polygon.clear();
            for w in pts.windows(2) {
                push_segment(&mut self.polygon, w[0], w[1]);
            }
            if closing {
                push_segment(&mut self.polygon, pts[m - 1], pts[0]);
            }
        }
        let segments = &self.curve.segments;
        let k = segments.first().map_or(0, |s| s.points().len());
        let uniform = k >= 1
            && self.net.len() == 6 * (k - 1) * segments.len()
            && segments.iter().all(|s| s.points().len() == k);
        if local && uniform {
            let w = 6 * (k - 1);
            for (j, seg) in segments
                .iter()
                .enumerate()
                .filter(|(j, _)| self.local.redone[*j])
            {
                let out = &mut self.net[w * j..w * (j + 1)];
                for (i, e) in seg.points().windows(2).enumerate() {
                    put_segment(&mut out[6 * i..6 * i + 6], e[0], e[1]);
                }
            }
        } else {
            self.net.clear();
            for seg in segments {
                for e in seg.points().windows(2) {
                    push_segment(&mut self.net, e[0], e[1]);
                }
            }
        }
        self.local.points.clear();
        self.local
            .points
            .extend_from_slice(&self.scratch[..self.point_count]);
    }

    /// The local build: for a B-spline-like family (`Construction::Segments`: segment i is
    /// its own parameters' basis on the window of points i, i + 1, …, mod the count when
    /// closed, 1.2.3–1.2.4), when the layout is the one the buffers show, only the segments
    /// whose window holds a moved point or whose parameters changed are built again, in
    /// place (the inputs validated first: a refused input changes nothing). `None` when it
    /// does not apply: the caller builds every segment.
    pub(crate) fn build_locally(&mut self) -> Option<Result<(), CurveError>> {
        let Construction::Segments(basis) = self.family.construction else {
            return None;
        };
        let Topology::Spline {
            window, step: 1, ..
        } = self.family.topology
        else {
            return None;
        };
        let (n, m) = (self.segments, self.point_count);
        let (_, _, laid, closed) = self.local.layout?;
        if laid != n
            || closed != self.closed
            || self.curve.segments.len() != n
            || self.local.points.len() != m
            || self.local.global[..] != self.global_in[..]
        {
            return None;
        }
        if let Err(e) = self.family.validate_inputs(&self.inputs()) {
            return Some(Err(e));
        }
        let ks = self.counts[1];
        let marks = &mut self.local.marks;
        marks.clear();
        marks.resize(n, false);
        for p in 0..m {
            if self.scratch[p] == self.local.points[p] {
                continue;
            }
            // Segment i reads points i..i + window (mod m when closed).
            for k in 0..window {
                let i = if closed {
                    (p + m - k % m) % m
                } else if p >= k {
                    p - k
                } else {
                    break;
                };
                if i < n {
                    marks[i] = true;
                }
            }
        }
        for (j, mark) in marks.iter_mut().enumerate() {
            let range = j * ks..(j + 1) * ks;
            *mark |= self.segment_in[range.clone()] != self.local.segment[range];
        }
        let mut local = [DVec3::ZERO; MAX_FUNCTIONS];
        for j in (0..n).filter(|&j| self.local.marks[j]) {
            for (k, q) in local.iter_mut().enumerate().take(window) {
                *q = self.scratch[(j + k) % m];
            }
            let b = basis(&self.segment_in[j * ks..(j + 1) * ks]);
            self.curve.segments[j] = BasisBezier::with_shared(b, &local[..window]);
        }
        self.local.in_place = true;
        Some(Ok(()))
    }

    /// Samples segment `j` into its slots (`per` samples: xyz, κ, τ, local length; `per − 1`
    /// polyline pieces; `2·per − 1` comb pieces) and keeps its summary.
    fn sample_one(&mut self, j: usize, per: usize, comb_scale: f64, max_tooth: f64) {
        let seg = &self.curve.segments[j];
        let base = j * per;
        let samples = &mut self.samples[3 * base..3 * (base + per)];
        let curvature = &mut self.curvature[base..base + per];
        let torsion = &mut self.torsion[base..base + per];
        let arclen = &mut self.local.arclen[base..base + per];
        let line = &mut self.line[6 * (per - 1) * j..6 * (per - 1) * (j + 1)];
        let comb = &mut self.comb[6 * comb_slots(per) * j..6 * comb_slots(per) * (j + 1)];
        let (mut prev, mut prev_tip) = (DVec3::ZERO, DVec3::ZERO);
        let (mut length, mut longest) = (0.0, 0.0f64);
        let sum = sample_segment(seg, j, per, |s| {
            let (i, p) = (s.index, s.point);
            samples[3 * i..3 * i + 3].copy_from_slice(&[p.x, p.y, p.z]);
            curvature[i] = f32s(s.curvature.unwrap_or(0.0));
            torsion[i] = f32s(s.torsion.filter(|t| t.is_finite()).unwrap_or(0.0));
            length = s.polyline_length;
            arclen[i] = if length.is_finite() {
                f32s(length)
            } else {
                f32::MAX
            };
            let mut tooth = s.curvature_vector.unwrap_or(DVec3::ZERO) * comb_scale;
            let len = tooth.length();
            longest = longest.max(len);
            if len > max_tooth {
                tooth *= max_tooth / len;
            }
            let tip = p - tooth;
            let slot = (2 * i).saturating_sub(1);
            put_segment(&mut comb[6 * slot..6 * slot + 6], p, tip);
            if i > 0 {
                put_segment(&mut line[6 * (i - 1)..6 * i], prev, p);
                put_segment(&mut comb[12 * i..12 * i + 6], prev_tip, tip);
            }
            (prev, prev_tip) = (p, tip);
        });
        self.local.stats[j] = SegmentStats {
            max_curvature: sum.max_curvature,
            undefined: sum.undefined_curvature,
            length,
            longest_tooth: if longest.is_nan() {
                f64::INFINITY
            } else {
                longest
            },
        };
    }

    /// The whole curve's κ summary and the prefix sums of the arc length (each segment's
    /// start: the lengths before it and the chords from each segment's last sample to the
    /// next one's first), from the per-segment summaries.
    fn summarise(&mut self, per: usize) {
        let stats = &self.local.stats;
        self.max_curvature = stats.iter().map(|s| s.max_curvature).fold(0.0, f64::max);
        self.undefined_curvature = stats.iter().map(|s| s.undefined).sum();
        let starts = &mut self.local.starts;
        starts.clear();
        let mut at = 0.0;
        for (j, st) in stats.iter().enumerate() {
            if j > 0 {
                let a = 3 * (j * per - 1);
                let b = 3 * j * per;
                let (p, q) = (&self.samples[a..a + 3], &self.samples[b..b + 3]);
                at += DVec3::from_slice(q).distance(DVec3::from_slice(p));
            }
            starts.push(at);
            at += st.length;
        }
        starts.push(at);
        self.local.arclen_current = false;
    }

    /// The cumulative polyline length at each sample, from the first sample of the curve
    /// (the chord from a segment's last sample to the next one's first included): made from
    /// the prefix sums when asked for (a plot over arc length, an export), not on every edit.
    pub fn arc_lengths(&mut self) -> &[f32] {
        if !self.local.arclen_current {
            let per = self.local.layout.map_or(1, |l| l.0.max(1));
            self.arclen.clear();
            let starts = &self.local.starts;
            self.arclen
                .extend(self.local.arclen.iter().enumerate().map(|(i, l)| {
                    let s = starts[i / per] + *l as f64;
                    if s.is_finite() {
                        f32s(s)
                    } else {
                        f32::MAX
                    }
                }));
            self.local.arclen_current = true;
        }
        &self.arclen
    }

    /// Per joint ([`joint_with_scale`], default tolerances) [`JOINT_STRIDE`] f64: the joint
    /// point xyz, the position gap (relative), the tangent angle (rad), |ΔS′| and |ΔS″| in the
    /// global parameter and the curvature-vector difference (relative; −1 where undefined),
    /// the C and G levels (−1: not even C0/G0, or undefined), the incoming segment. Only the
    /// joints of resampled segments are analysed again, unless the polygon size changed.
    pub(crate) fn analyse_joints(&mut self) {
        let n = self.curve.segments.len();
        // The joints of `Piecewise::joints`: i → i + 1, and last → first when closed.
        let open = n.saturating_sub(1);
        let count = open + usize::from(self.curve.closed && n > 1);
        let scale = polygon_size(&self.curve);
        let (first, end) = self.local.changed;
        let all = self.local.ends.len() != count || (first, end) == (0, n);
        let rescaled = scale.to_bits() != self.local.joint_scale.to_bits();
        self.local.joint_scale = scale;
        self.joints.resize(JOINT_STRIDE * count, 0.0);
        self.local.ends.resize(count, JointEnds::default());
        // The joints whose ends are measured again: those of the resampled segments.
        let (lo, hi) = if all {
            (0, open)
        } else if first < end {
            (first.saturating_sub(1), end.min(open))
        } else {
            (0, 0)
        };
        let closing = count > open && (all || (first < end && (first == 0 || end == n)));
        for k in lo..hi.max(lo) {
            self.measure_joint(k, k, k + 1);
        }
        if closing {
            self.measure_joint(open, n - 1, 0);
        }
        // A new polygon size re-classifies every joint from its kept ends (arithmetic only).
        let changed = if all || rescaled {
            (0, count)
        } else if closing {
            (if lo < hi { lo } else { open }, count)
        } else {
            (lo, hi.max(lo))
        };
        let tol = Tolerances::default();
        for k in changed.0..changed.1 {
            let e = &self.local.ends[k];
            let j = classify(e, &tol, scale);
            let p = e.p1;
            let level = |l: Option<u8>| l.map_or(-1.0, f64::from);
            let rel = |r: Option<Residual>| r.map_or(-1.0, |r| r.relative);
            self.joints[JOINT_STRIDE * k..JOINT_STRIDE * (k + 1)].copy_from_slice(&[
                p.x,
                p.y,
                p.z,
                j.position.relative,
                j.tangent_angle.unwrap_or(-1.0),
                rel(j.d1),
                rel(j.d2),
                rel(j.curvature_vector),
                level(j.c_level),
                level(j.g_level),
                j.incoming as f64,
            ]);
        }
        self.local.changed_joints = changed;
    }

    /// Measures joint `k`'s ends (segment `incoming`'s at t = 1, `outgoing`'s at t = 0).
    fn measure_joint(&mut self, k: usize, incoming: usize, outgoing: usize) {
        if let Some(e) = joint_ends(&self.curve, incoming, outgoing) {
            self.local.ends[k] = e;
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::super::viewer::{ViewSampler, MAX_SCOPED};
    use crate::registry::{Scope, FAMILIES};

    /// A deterministic generator (no dependency): xorshift.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Every output a figure reads, as one comparable record (the cumulative arc length made).
    fn outputs(s: &mut ViewSampler) -> Vec<Vec<f64>> {
        let f = |v: &[f32]| v.iter().map(|x| *x as f64).collect::<Vec<_>>();
        let arclen = f(s.arc_lengths());
        vec![
            s.samples.clone(),
            f(&s.line),
            f(&s.comb),
            f(&s.curvature),
            f(&s.torsion),
            arclen,
            s.joints.clone(),
            f(&s.polygon),
            f(&s.net),
            vec![s.max_curvature, s.undefined_curvature as f64],
        ]
    }

    /// A sampler of the longest polygon the family takes with 12 segments' worth of points.
    fn sampler(
        id: &str,
        degree: usize,
        points: &[[f64; 3]],
        seg: &[f64],
        global: &[f64],
    ) -> ViewSampler {
        let mut s = ViewSampler::new();
        s.set_family(id, degree as i64).unwrap();
        s.set_topology(points.len(), false).unwrap();
        for (i, p) in points.iter().enumerate() {
            s.set_point(i as u32, *p).unwrap();
        }
        s.segment_in[..seg.len()].copy_from_slice(seg);
        s.global_in[..global.len()].copy_from_slice(global);
        let joint: Vec<f64> = s
            .family
            .scoped(degree, Scope::Joint)
            .iter()
            .map(|p| p.default)
            .collect();
        for j in 0..s.joint_count() {
            s.joint_in[j * joint.len()..(j + 1) * joint.len()].copy_from_slice(&joint);
        }
        s
    }

    /// For every spline family: after one point move or one segment parameter change, the
    /// local update resamples the segments of its window only (a chain: the later ones), and every output equals a fresh sampler's
    /// on the same inputs — value for value.
    #[test]
    fn a_local_edit_equals_a_fresh_sampling_and_touches_few_segments() {
        let mut rng = Rng(0x9e3779b97f4a7c15);
        let mut checked = 0;
        for f in FAMILIES {
            let n = f.default_degree;
            // The fewest points that make at least 12 segments (single curves have one).
            let Some(count) = (0..200)
                .map(|m| f.control_points(n) + m)
                .find(|&m| f.segments(n, m, false).is_ok_and(|k| k >= 12))
            else {
                continue;
            };
            let segments = f.segments(n, count, false).unwrap();
            let mut pts: Vec<[f64; 3]> = (0..count)
                .map(|i| {
                    let a = i as f64 * 0.6;
                    [a.cos() * (3.0 + a), a.sin() * 2.0, 0.4 * a + rng.next()]
                })
                .collect();
            let global: Vec<f64> = f
                .scoped(n, Scope::Global)
                .iter()
                .map(|p| p.default)
                .collect();
            let mut seg: Vec<f64> = Vec::new();
            let sp = f.scoped(n, Scope::Segment);
            for _ in 0..segments {
                seg.extend(sp.iter().map(|p| p.default));
            }
            let mut s = sampler(f.id, n, &pts, &seg, &global);
            s.update(33, 16, 2, 0.7).unwrap();
            for round in 0..6 {
                if round % 2 == 0 || sp.is_empty() {
                    let i = (rng.next() * count as f64) as usize % count;
                    pts[i][1] += 0.3 * (rng.next() - 0.5);
                    s.set_point(i as u32, pts[i]).unwrap();
                } else {
                    let j = (rng.next() * segments as f64) as usize % segments;
                    let k = sp.len();
                    let p = &sp[0];
                    let v = p.default + 0.4 * (rng.next() - 0.5) * (p.max - p.min).min(4.0);
                    seg[j * k] = v;
                    s.set_param(1, j as u32, 0, v).unwrap();
                }
                s.update(33, 16, 2, 0.7).unwrap();
                let (a, b) = s.local.changed;
                // Local support: an edit reaches at most the window's segments. The G²-joined
                // λμ-B chain (2.2.1) is not local: each segment's P4, P5 are fixed by the one
                // before, so an edit reaches every later segment (and none before it).
                if f.id == "lambda_mu_g2" {
                    assert!(b == segments || b - a <= 5, "{}: {a}..{b}", f.id);
                } else {
                    assert!(b - a <= 5, "{}: resampled {a}..{b} of {segments}", f.id);
                }
                let mut fresh = sampler(f.id, n, &pts, &seg, &global);
                fresh.update(33, 16, 2, 0.7).unwrap();
                assert_eq!(
                    outputs(&mut s),
                    outputs(&mut fresh),
                    "{} round {round}",
                    f.id
                );
                checked += 1;
            }
            assert!(MAX_SCOPED >= sp.len());
        }
        assert!(
            checked >= 6 * 4,
            "only {checked} rounds: too few spline families"
        );
    }

    /// A closed B-spline-like polygon (its last segments read the first points again): a
    /// move of point 0 or of the last point is built and resampled locally, wrapping round; a
    /// move that grows the polygon re-classifies every joint; every output equals a fresh
    /// sampler's.
    #[test]
    fn a_closed_polygon_edit_wraps_round_and_equals_a_fresh_sampling() {
        for id in ["xu_wang_cubic", "liu_tan_quartic"] {
            let count = 24;
            let mut pts: Vec<[f64; 3]> = (0..count)
                .map(|i| {
                    let a = i as f64 * std::f64::consts::TAU / count as f64;
                    [4.0 * a.cos(), 3.0 * a.sin(), (3.0 * a).sin()]
                })
                .collect();
            let fresh = |pts: &[[f64; 3]]| {
                let mut s = ViewSampler::new();
                let f = crate::registry::family(id).unwrap();
                s.set_family(id, f.default_degree as i64).unwrap();
                let n = s.degree;
                s.set_topology(pts.len(), true).unwrap();
                for (i, p) in pts.iter().enumerate() {
                    s.set_point(i as u32, *p).unwrap();
                }
                let sp = s.family.scoped(n, Scope::Segment);
                for j in 0..s.segment_count() {
                    for (k, p) in sp.iter().enumerate() {
                        s.segment_in[j * sp.len() + k] = p.default;
                    }
                }
                s.update(20, 8, 0, 0.6).unwrap();
                s
            };
            let mut s = fresh(&pts);
            let segs = s.segment_count();
            // Point 2 is the highest (z = sin 3a = 1): lifting it grows the polygon, so every
            // joint is re-classified at the new size, from its kept ends.
            for (round, i) in [0, count - 1, 5, 0, 2].into_iter().enumerate() {
                pts[i][2] += 0.25;
                s.set_point(i as u32, pts[i]).unwrap();
                s.update(20, 8, 0, 0.6).unwrap();
                assert!(s.local.in_place, "{id}: built locally");
                let k = s.local.resampled;
                assert!(
                    (1..=4).contains(&k),
                    "{id} round {round}: {k} of {segs} resampled"
                );
                assert_eq!(
                    outputs(&mut s),
                    outputs(&mut fresh(&pts)),
                    "{id} round {round}"
                );
                if i == 2 {
                    assert_eq!(s.local.changed_joints, (0, s.joint_count()), "{id}");
                }
            }
        }
    }

    /// A global change (a global parameter, the sample count, the comb scale) resamples every
    /// segment; an update with nothing changed resamples none.
    #[test]
    fn global_changes_resample_everything_and_no_change_nothing() {
        let mut s = ViewSampler::new();
        s.set_family("xu_wang_cubic", 3).unwrap();
        let count = 20;
        s.set_topology(count, false).unwrap();
        for i in 0..count {
            let a = i as f64 * 0.5;
            s.set_point(i as u32, [a.cos() * 4.0, a.sin() * 3.0, a])
                .unwrap();
        }
        let segs = s.segment_count();
        s.update(16, 8, 0, 0.5).unwrap();
        assert_eq!(s.local.changed, (0, segs));
        s.update(16, 8, 0, 0.5).unwrap();
        assert_eq!(s.local.changed, (0, 0));
        s.update(17, 8, 0, 0.5).unwrap();
        assert_eq!(s.local.changed, (0, segs));
        s.update(17, 8, 0, 0.25).unwrap();
        assert_eq!(s.local.changed, (0, segs));
    }
}
