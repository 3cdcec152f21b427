/**
 * What the R³ figure writes beside its curves: the joint badges (from the active set's joint
 * analysis, `CurveSampler.jointRecords`) and the lines of the sets legend (each set's global,
 * per-segment and per-joint values, so that sets differing only at a joint are told apart).
 */
import type { Vec3 } from '../core/api';
import type { JointRecord } from '../core/sampler';
import type { FamilySpec, ParamSpec, Registry } from '../families';
import { t } from '../i18n';
import { SET_NAMES, type ParamSet, type ViewState } from '../state/schema';

export interface JointBadge {
  position: Vec3;
  badge: string;
  level: number;
  detail: string;
}

/** One badge per joint: its C/G level, and the residuals in its tooltip. */
export function jointBadges(joints: readonly JointRecord[], segmentCount: number): JointBadge[] {
  const e = (x: number): string => (x < 0 ? t('figure.undefined') : x.toExponential(1));
  const segments = Math.max(1, segmentCount);
  return joints.map((j) => ({
    position: j.position,
    badge: j.gLevel < 0 ? t('figure.jointBroken') : j.cLevel >= 1 ? `C${j.cLevel} G${j.gLevel}` : `G${j.gLevel}`,
    level: j.gLevel,
    detail: t('figure.jointDetail', {
      a: j.incoming,
      // The outgoing segment; a closed curve's last joint leads back to segment 0.
      b: (j.incoming + 1) % segments,
      gap: e(j.gap),
      angle: e(j.angle),
      kappa: e(j.curvatureVector),
      d1: e(j.d1),
      d2: e(j.d2),
    }),
  }));
}

/** The legend's lines: one per set when there are several (none for one set). */
export function legendLines(registry: Registry, f: FamilySpec, state: ViewState): string[] {
  if (state.sets.length <= 1) return [];
  const g = registry.scoped(f, state.degree, 'global');
  const sg = registry.scoped(f, state.degree, 'segment');
  const jt = registry.scoped(f, state.degree, 'joint');
  const describe = (set: ParamSet): string => {
    const parts = g.map((p, k) => `${p.label} = ${set.global[k]}`);
    // Per-segment and per-joint parameters: one value when all agree, else the list in order.
    const scoped = (specs: readonly ParamSpec[], lists: readonly (readonly number[])[]): void => {
      if (lists.length === 0) return;
      specs.forEach((p, k) => {
        const v = lists.map((l) => l[k]!);
        parts.push(v.every((x) => x === v[0]) ? `${p.label} = ${v[0]}` : `${p.label} = (${v.join(', ')})`);
      });
    };
    scoped(sg, set.segment);
    scoped(jt, set.joint);
    return parts.join(', ');
  };
  return state.sets.map((set, i) => `${SET_NAMES[i]}: ${describe(set)}`);
}
