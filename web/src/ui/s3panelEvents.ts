/** What the S³ panel (`s3panel.ts`) reports: one callback per control. */
import type { ProjectionId, S3Kind } from '../core/s3api';
import type { S3ExportKind } from '../figure/s3io';
import type { S3Display } from '../state/s3';

export interface S3PanelEvents {
  onKind(kind: S3Kind): void;
  onDegree(n: number): void;
  onPreset(id: string): void;
  onProjection(id: ProjectionId): void;
  /** Component c (w, x, y, z) of the pole of `stereo-pole` typed in; the figure normalises. */
  onPole(component: number, value: number): void;
  /** The pole of `stereo-pole` := the selected point. */
  onPoleFromPoint(): void;
  onRotation(plane: number, degrees: number, final: boolean): void;
  onResetRotation(): void;
  onDisplay(change: Partial<S3Display>): void;
  onSamples(n: number, final: boolean): void;
  /** Parameter k of the active set's current list (bezier: λk+1; spline: of the selected segment, or all; cumulative: λ, μ). */
  onParam(k: number, value: number, final: boolean): void;
  onTangentScale(s: number, final: boolean): void;
  onSegment(i: number): void;
  onAllAtOnce(all: boolean): void;
  onActiveSet(i: number): void;
  onLabel(text: string): void;
  onAddSet(): void;
  onRemoveSet(): void;
  onPointSelect(i: number): void;
  onPointComponent(component: number, value: number): void;
  onPointAction(action: 'add' | 'insert' | 'delete'): void;
  onPlay(): void;
  onScrub(t: number, final: boolean): void;
  onSpeed(v: number, final: boolean): void;
  onKeyframe(i: number): void;
  onShare(): void;
  onResetView(): void;
  onExport(kind: S3ExportKind): void;
  /** The Embed dialog (shown only when the page offers it: `configure({ embed })`). */
  onEmbed(): void;
}
