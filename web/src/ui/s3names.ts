/** The S³ panel's names of curve kinds and projections, in the page's language, and its default pole. */
import type { ProjectionId, S3Kind } from '../core/s3api';
import { t, type UiKey } from '../i18n';

const KIND_KEYS: Record<S3Kind, UiKey> = { bezier: 's3.kind.bezier', spline: 's3.kind.spline', cumulative: 's3.kind.cumulative' };
export const PROJECTION_KEYS: Record<ProjectionId, UiKey> = {
  'stereo-neg': 's3.proj.stereoNeg',
  'stereo-pos': 's3.proj.stereoPos',
  'stereo-pole': 's3.proj.stereoPole',
  w0: 's3.proj.w0',
};
/** The pole of `stereo-pole` when the state has none. */
export const DEFAULT_POLE = [-1, 0, 0, 0] as const;
/** A curve kind's display name in the current language. */
export const kindLabel = (kind: S3Kind): string => t(KIND_KEYS[kind]);
