/**
 * The core's verdict on a candidate R³ state (`R3Core.check`, used by `updateR3`): the
 * candidate's inputs are written into a spare wasm sampler of its own — never into the
 * samplers the figure draws from — and validated there by the core, on its lean path
 * (`samplePoints`: the curve is built, two points per segment sampled, no analysis). A refused
 * candidate therefore leaves the drawn curves, and the state, exactly as they were.
 */
import { errorMessage } from '../i18n/errors';
import { t } from '../i18n';
import { CurveSampler } from '../core/sampler';
import type { Registry } from '../families';
import { SET_NAMES } from '../state/schema';
import type { R3Core } from './r3actions';

/**
 * An `R3Core` over a spare sampler of its own (free it with `free()`). The sampler is made at
 * the first check, not at mount: a mount allocates in wasm memory only what it draws from
 * (growing the memory detaches every view on it, other figures' included).
 */
export function r3Check(registry: Registry): R3Core & { free(): void } {
  let spare: CurveSampler | undefined;
  /** What the spare sampler was last set up for (setFamily / setTopology reallocate). */
  let layout = '';
  return {
    registry,
    check(s, sets, sampling) {
      let at = -1;
      const sm = (spare ??= new CurveSampler());
      try {
        const key = `${s.family}/${s.degree}/${s.points.length}/${s.closed}`;
        if (key !== layout) {
          layout = '';
          sm.setFamily(s.family, s.degree);
          sm.setTopology(s.points.length, s.closed);
          layout = key;
        }
        sm.setPoints(s.points);
        for (const i of sets) {
          const set = s.sets[i];
          if (!set) continue;
          at = i;
          sm.setParams(set.global);
          sm.setSegmentParams(set.segment);
          sm.setJointParams(set.joint);
          // The sample count is checked once (it is the same for every set).
          sm.samplePoints(sampling ? s.samples : 2);
          sampling = false;
        }
      } catch (e) {
        const message = errorMessage(e);
        return s.sets.length > 1 && at >= 0 ? t('figure.setMessage', { name: SET_NAMES[at]!, message }) : message;
      }
      return undefined;
    },
    free: () => spare?.free(),
  };
}
