//! Adaptive sampling of a projected curve (the one sampler of S³ curves in R³; MATH.md,
//! "Conventions"): starting from uniform samples, an interval is halved while its projected
//! chord exceeds `max_chord`; a point is visible when it projects within `clip_radius` of the
//! origin. The polyline is split into separate runs at invisible points and wherever the
//! chord is still too long at the depth limit or past the evaluation budget — so a curve
//! through (or near) the projection pole is never joined by a line across infinity. Every
//! emitted segment is at most `max_chord` long and every emitted point lies within
//! `clip_radius`.
//!
//! The sampler writes into a [`RunSink`]: [`Runs`] collects polylines ([`sample_projected`],
//! the public API), [`Segments`] writes f32 segments for the viewer's line buffers (reused:
//! nothing is allocated once they have their capacity).

use glam::{DQuat, DVec3};

use super::projection::{Projection, Rotation4};
use super::quat::from_wxyz;
use super::SphereCurve;
use crate::display::push_segment;
use crate::error::CurveError;

/// Options of the sampler.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleOptions {
    /// Uniform samples to start from (1..=100 000).
    pub initial_samples: usize,
    /// Longest allowed projected segment (> 0).
    pub max_chord: f64,
    /// Points projecting farther than this from the origin are not drawn (> 0).
    pub clip_radius: f64,
    /// Most halvings of an initial interval (0..=30).
    pub max_depth: u32,
    /// Most curve evaluations of one curve (≥ initial_samples + 1); past it no interval is
    /// halved (long segments are then split, never drawn).
    pub max_evaluations: usize,
}

impl Default for SampleOptions {
    fn default() -> Self {
        Self {
            initial_samples: 64,
            max_chord: 0.02,
            clip_radius: 20.0,
            max_depth: 14,
            max_evaluations: 200_000,
        }
    }
}

/// How curves are shown in R³: projection, 4D rotation and the sampling options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projector {
    /// The map S³ → R³.
    pub projection: Projection,
    /// Applied before projecting.
    pub rotation: Rotation4,
    /// Chord, clip radius, depth and evaluation budget (per curve).
    pub options: SampleOptions,
}

impl Projector {
    /// The image of the unit q (rotated, then projected), if it lies within the clip radius.
    pub fn view(&self, q: DQuat) -> Option<DVec3> {
        self.view_rotated(self.rotation.apply(q))
    }

    fn view_rotated(&self, rotated: DQuat) -> Option<DVec3> {
        let r = self.options.clip_radius;
        self.projection
            .project(rotated)
            .filter(|p| p.is_finite() && p.length() <= r)
    }
}

/// Receives the sampled polylines, point by point.
pub trait RunSink {
    /// The next point of the current run (the first point of a run starts it).
    fn point(&mut self, p: DVec3);
    /// Ends the current run (the next point starts a new one).
    fn end_run(&mut self);
}

/// Collects the runs as polylines of at least two points.
#[derive(Debug, Default)]
pub struct Runs {
    /// The finished runs.
    pub runs: Vec<Vec<DVec3>>,
    current: Vec<DVec3>,
}

impl RunSink for Runs {
    fn point(&mut self, p: DVec3) {
        self.current.push(p);
    }
    fn end_run(&mut self) {
        let run = std::mem::take(&mut self.current);
        if run.len() >= 2 {
            self.runs.push(run);
        }
    }
}

/// What a sampling pass produced (for tests and the UI).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LineStats {
    /// Separate polylines (split where the curve goes to infinity or leaves the clip ball).
    pub runs: usize,
    /// The longest emitted segment.
    pub longest: f64,
    /// Curve evaluations.
    pub evaluations: usize,
}

/// Appends the runs to an f32 buffer in `Line2` segment layout ([`push_segment`]: six f32
/// per segment), counting runs and the longest segment in `stats`.
pub struct Segments<'a> {
    out: &'a mut Vec<f32>,
    stats: &'a mut LineStats,
    last: Option<DVec3>,
    run_open: bool,
}

impl<'a> Segments<'a> {
    /// A sink appending to `out`.
    pub fn new(out: &'a mut Vec<f32>, stats: &'a mut LineStats) -> Self {
        Self {
            out,
            stats,
            last: None,
            run_open: false,
        }
    }
}

impl RunSink for Segments<'_> {
    fn point(&mut self, p: DVec3) {
        if let Some(a) = self.last {
            push_segment(self.out, a, p);
            self.stats.longest = self.stats.longest.max((p - a).length());
            if !self.run_open {
                self.run_open = true;
                self.stats.runs += 1;
            }
        }
        self.last = Some(p);
    }
    fn end_run(&mut self) {
        self.last = None;
        self.run_open = false;
    }
}

/// Invisible intervals are halved while their ends are farther apart than this on S³ (so a
/// visible excursion between two hidden samples is not missed).
const HIDDEN_STEP: f64 = 0.05;

#[derive(Clone, Copy)]
struct Pt {
    t: f64,
    /// The rotated point.
    q: DQuat,
    p: Option<DVec3>,
}

struct Walk<'a, C: SphereCurve + ?Sized, S: RunSink> {
    curve: &'a C,
    projector: &'a Projector,
    evaluations: usize,
    sink: &'a mut S,
}

impl<C: SphereCurve + ?Sized, S: RunSink> Walk<'_, C, S> {
    fn view(&mut self, t: f64) -> Result<Pt, CurveError> {
        self.evaluations += 1;
        let q = self.curve.point(t)?;
        Ok(self.view_of(t, q))
    }

    /// The point q = q(t), already evaluated, as shown.
    fn view_of(&self, t: f64, q: DQuat) -> Pt {
        let q = self.projector.rotation.apply(q);
        Pt {
            t,
            q,
            p: self.projector.view_rotated(q),
        }
    }

    /// Emits the part (a, b] of the curve; if a is visible it is the last emitted point.
    fn refine(&mut self, a: &Pt, b: &Pt, depth: u32) -> Result<(), CurveError> {
        let o = self.projector.options;
        if let (Some(pa), Some(pb)) = (a.p, b.p) {
            if (pb - pa).length() <= o.max_chord {
                self.sink.point(pb);
                return Ok(());
            }
        }
        let exhausted = depth >= o.max_depth || self.evaluations >= o.max_evaluations;
        if a.p.is_none() && b.p.is_none() && ((a.q - b.q).length() <= HIDDEN_STEP || exhausted) {
            return Ok(());
        }
        if exhausted {
            // A jump (through or near the pole, or out of the clip ball): split the run.
            self.sink.end_run();
            if let Some(pb) = b.p {
                self.sink.point(pb);
            }
            return Ok(());
        }
        let mid = self.view(0.5 * (a.t + b.t))?;
        self.refine(a, &mid, depth + 1)?;
        self.refine(&mid, b, depth + 1)
    }
}

/// Samples the projected curve into `sink`, starting from `intervals` uniform intervals of
/// its domain (see the module doc; `projector.options.initial_samples` is not read), and
/// returns the number of curve evaluations. `seeds`, if given, are the curve's points at the
/// uniform parameters already (wxyz of q(t_k), t_k = t0 + (t1 − t0)·k/intervals for
/// k = 0..=intervals, as the viewer's quaternion output holds them): then only the
/// refinement evaluates the curve (seeds of the wrong length are ignored). The options are
/// not validated here ([`sample_projected`] does).
pub fn sample_into<C: SphereCurve + ?Sized, S: RunSink>(
    curve: &C,
    intervals: usize,
    seeds: Option<&[f64]>,
    projector: &Projector,
    sink: &mut S,
) -> Result<usize, CurveError> {
    let (t0, t1) = curve.domain();
    let n = intervals.max(1);
    let mut w = Walk {
        curve,
        projector,
        evaluations: 0,
        sink,
    };
    let seeds = seeds.filter(|s| s.len() == 4 * (n + 1));
    let at = |w: &mut Walk<'_, C, S>, k: usize, t: f64| match seeds {
        Some(s) => Ok(w.view_of(
            t,
            from_wxyz([s[4 * k], s[4 * k + 1], s[4 * k + 2], s[4 * k + 3]]),
        )),
        None => w.view(t),
    };
    let mut prev = at(&mut w, 0, t0)?;
    if let Some(p) = prev.p {
        w.sink.point(p);
    }
    for k in 1..=n {
        let t = if k == n {
            t1
        } else {
            t0 + (t1 - t0) * (k as f64 / n as f64)
        };
        let next = at(&mut w, k, t)?;
        w.refine(&prev, &next, 0)?;
        prev = next;
    }
    w.sink.end_run();
    Ok(w.evaluations)
}

/// Appends the projected curve to `out` in segment layout ([`sample_into`] into
/// [`Segments`]), adding its evaluations to `stats`.
pub fn sample_line<C: SphereCurve + ?Sized>(
    curve: &C,
    intervals: usize,
    seeds: Option<&[f64]>,
    projector: &Projector,
    out: &mut Vec<f32>,
    stats: &mut LineStats,
) -> Result<(), CurveError> {
    let mut sink = Segments::new(out, stats);
    let evaluations = sample_into(curve, intervals, seeds, projector, &mut sink)?;
    stats.evaluations += evaluations;
    Ok(())
}

/// The curve, rotated by `rotation` and projected by `projection`, as polylines (runs) in
/// R³ — see the module doc. Errors: invalid options ([`CurveError::CountOutOfRange`],
/// [`CurveError::ParamOutOfRange`]) and any error of evaluating the curve.
pub fn sample_projected<C: SphereCurve + ?Sized>(
    curve: &C,
    projection: Projection,
    rotation: &Rotation4,
    options: &SampleOptions,
) -> Result<Vec<Vec<DVec3>>, CurveError> {
    let o = *options;
    if !(1..=100_000).contains(&o.initial_samples) {
        return Err(CurveError::CountOutOfRange {
            what: "initial samples",
            value: o.initial_samples as i64,
            min: 1,
            max: 100_000,
        });
    }
    if o.max_depth > 30 {
        return Err(CurveError::CountOutOfRange {
            what: "maximal subdivision depth",
            value: o.max_depth as i64,
            min: 0,
            max: 30,
        });
    }
    if o.max_evaluations <= o.initial_samples {
        return Err(CurveError::CountOutOfRange {
            what: "maximal curve evaluations",
            value: o.max_evaluations as i64,
            min: o.initial_samples + 1,
            max: usize::MAX,
        });
    }
    for (param, value) in [("max chord", o.max_chord), ("clip radius", o.clip_radius)] {
        if !(value > 0.0 && value.is_finite()) {
            return Err(CurveError::ParamOutOfRange {
                param: param.to_owned(),
                value,
                min: f64::MIN_POSITIVE,
                max: f64::MAX,
            });
        }
    }
    let projector = Projector {
        projection,
        rotation: *rotation,
        options: o,
    };
    let mut runs = Runs::default();
    sample_into(curve, o.initial_samples, None, &projector, &mut runs)?;
    Ok(runs.runs)
}
