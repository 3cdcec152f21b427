/** The S³ panel's names of curve kinds, projections and exports (in the page's language), and its default pole. */
import type { ProjectionId, S3Kind } from '../core/s3api';
import type { S3ExportKind } from '../figure/s3io';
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
/** The export menu's items, in order (Embed is shown only when the page offers it). */
export const S3_EXPORTS: readonly (readonly [S3ExportKind | 'embed', UiKey])[] = [
  ['json', 'panel.saveJson'],
  ['open', 'panel.openJson'],
  ['csv', 's3.panel.exportCsv'],
  ['png', 's3.panel.exportPng'],
  ['png-body', 's3.panel.exportPngBody'],
  ['svg', 's3.panel.exportSvg'],
  ['glb', 's3.panel.exportGlb'],
  ['embed', 'panel.embed'],
];
