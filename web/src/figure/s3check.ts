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
import { S3_SAMPLES, S3_SET_NAMES, flatSet, type S3State } from '../state/s3';

/** A check over a spare sampler of its own (free it with `free()`). */
export function s3Check(): { check(s: S3State, sets: readonly number[], sampling: boolean): string | undefined; free(): void } {
  const sm = new S3CurveSampler();
  return {
    check(s, sets, sampling) {
      let at = -1;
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
    free: () => sm.free(),
  };
}
