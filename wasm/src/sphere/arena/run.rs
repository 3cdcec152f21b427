//! The whole arena: one track, several methods, their samples and their table.

use glam::DQuat;

use super::measure::{max_angle, measure, sample, sample_times, Metrics, Samples};
use super::{Alignment, ArenaCurve, MethodSpec, Times, Track};
use crate::error::CurveError;

/// Most samples per method.
pub const MAX_SAMPLES: usize = 100_000;
/// Most methods in one run.
pub const MAX_METHODS: usize = 16;

/// One method of a run: the curve, its samples and its row of the table.
pub struct MethodRun {
    /// The method as asked for.
    pub spec: MethodSpec,
    /// The built curve.
    pub curve: Box<dyn ArenaCurve>,
    /// q, |ω|, |ω̇| at the run's sample times.
    pub samples: Samples,
    /// The row of the table.
    pub metrics: Metrics,
}

/// A run of the arena.
pub struct ArenaRun {
    /// The keyframes (normalised, aligned) and their times.
    pub track: Track,
    /// The sample times: N evenly over [t0, tm].
    pub ts: Vec<f64>,
    /// Each method, in the order asked.
    pub methods: Vec<MethodRun>,
}

/// The arena on `keys` with one time choice and one alignment for all `methods`, each
/// sampled at `count` times over [t0, tm] and measured; `reference` (an index into
/// `methods`) sets every method's [`Metrics::max_angle_to_reference`].
///
/// Errors: as [`Track::new`] and the methods' builders; [`CurveError::CountOutOfRange`]
/// for `count` outside [2, [`MAX_SAMPLES`]], no or more than [`MAX_METHODS`] methods, or a
/// reference index out of range.
pub fn run(
    keys: &[DQuat],
    times: &Times,
    alignment: Alignment,
    methods: &[MethodSpec],
    count: usize,
    reference: Option<usize>,
) -> Result<ArenaRun, CurveError> {
    if !(2..=MAX_SAMPLES).contains(&count) {
        return Err(CurveError::CountOutOfRange {
            what: "arena samples per method",
            value: count as i64,
            min: 2,
            max: MAX_SAMPLES,
        });
    }
    if !(1..=MAX_METHODS).contains(&methods.len()) {
        return Err(CurveError::CountOutOfRange {
            what: "arena methods",
            value: methods.len() as i64,
            min: 1,
            max: MAX_METHODS,
        });
    }
    if let Some(r) = reference.filter(|r| *r >= methods.len()) {
        return Err(CurveError::CountOutOfRange {
            what: "arena reference method (index into the methods)",
            value: r as i64,
            min: 0,
            max: methods.len() - 1,
        });
    }
    let track = Track::new(keys, times, alignment)?;
    let t = track.times();
    let ts = sample_times(t[0], t[t.len() - 1], count);
    let mut out = Vec::with_capacity(methods.len());
    for spec in methods {
        let curve = spec.build(&track)?;
        let samples = sample(curve.as_ref(), &ts)?;
        let metrics = measure(curve.as_ref(), &samples)?;
        out.push(MethodRun {
            spec: spec.clone(),
            curve,
            samples,
            metrics,
        });
    }
    if let Some(r) = reference {
        let reference_q = out[r].samples.q.clone();
        for m in &mut out {
            m.metrics.max_angle_to_reference = max_angle(&m.samples.q, &reference_q);
        }
    }
    Ok(ArenaRun {
        track,
        ts,
        methods: out,
    })
}
