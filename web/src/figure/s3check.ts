/**
 * The core's verdict on a candidate S³ state (`S3Core.check`, used by `updateS3`): the
 * candidate is written into a spare wasm sampler of its own — never into the samplers the
 * figure draws from — and built and sampled there by the core at the fewest samples (or at
 * the candidate's count, when that is what changed). Points on which a curve is undefined (two
 * of them antipodal) are valid input: the figure keeps them and says why nothing is drawn.
 */
import { isCurveError } from '../core/errors';
import { S3CurveSampler } from '../core/s3sampler';
import { errorMessage } from '../i18n/errors';
import { t } from '../i18n';
import type { S3Api } from '../core/s3api';
import { S3_SAMPLES, S3_SET_NAMES, fallbackPoints, flatSet, normalizeQuat, type Quat4, type S3State } from '../state/s3';
import type { S3Core } from './s3actions';

/** A check over a spare sampler of its own, made at the first check (as `r3Check`'s); free it with `free()`. */
export function s3Check(): { check(s: S3State, sets: readonly number[], sampling: boolean): string | undefined; free(): void } {
  let spare: S3CurveSampler | undefined;
  return {
    check(s, sets, sampling) {
      let at = -1;
      const sm = (spare ??= new S3CurveSampler());
      try {
        sm.configure(s.kind, s.points.length);
        sm.setPoints(s.points);
        sm.setTangentScale(s.tangentScale);
        sm.setProjection(s.projection);
        sm.setRotationAngles(s.rotation.map((d) => (d * Math.PI) / 180));
        sm.setPole(s.pole ?? [-1, 0, 0, 0]);
        for (const i of sets) {
          const set = s.sets[i];
          if (!set) continue;
          at = i;
          sm.setParams(flatSet(set));
          try {
            sm.update(sampling ? s.samples : S3_SAMPLES.min);
          } catch (e) {
            // Undefined on these points (antipodal): valid input, not drawn.
            if (!(isCurveError(e) && e.code === 'antipodal')) throw e;
          }
          sampling = false;
        }
      } catch (e) {
        const message = errorMessage(e);
        return s.sets.length > 1 && at >= 0 ? t('figure.setMessage', { name: S3_SET_NAMES[at]!, message }) : message;
      }
      return undefined;
    },
    free: () => spare?.free(),
  };
}

/** The `S3Core` `updateS3` takes, over the S³ API and a spare sampler of its own (free it with `free()`). */
export function s3Core(api: S3Api): S3Core & { free(): void } {
  const { check, free } = s3Check();
  /** Points resampled to `count` along the control polygon (piecewise slerp by index). */
  function resample(points: readonly Quat4[], count: number): Quat4[] {
    if (points.length === count) return points.map((q) => [...q] as Quat4);
    if (points.length < 2) return fallbackPoints(count);
    try {
      return Array.from({ length: count }, (_, j) => {
        const u = (j / (count - 1)) * (points.length - 1);
        const k = Math.min(points.length - 2, Math.floor(u));
        return normalizeQuat(api.slerpPoints(points[k]!, points[k + 1]!, [u - k]))!;
      });
    } catch {
      return fallbackPoints(count);
    }
  }

  return {
    listSpecs: (kind, count) => api.params(kind, count),
    resample,
    slerp: (a, b, f) => Array.from(api.slerpPoints(a, b, [f])) as Quat4,
    check,
    free,
  };
}
