/**
 * What each control of the S³ panel does: most become an action for `updateS3` (through the
 * figure's `dispatch`); a preset also fits the camera and shows its note, the player's
 * controls go to the player, the exports to the figure's export action.
 */
import { t } from '../i18n';
import type { S3Preset } from '../presets_s3';
import type { BodyView } from '../scene/body';
import type { S3View } from '../scene/s3view';
import { S3_DEFAULT_CAMERA, type S3State } from '../state/s3';
import type { Notices } from '../ui/notices';
import type { S3Panel, S3PanelEvents } from '../ui/s3panel';
import type { S3Action } from './s3actions';
import type { S3ExportKind } from './s3io';
import type { S3Player } from './s3player';
import type { S3Renderer } from './s3render';

/** The parts of the figure the controls act on. */
export interface S3PanelHost {
  state(): S3State;
  /** Applies an action without reporting; true when it was taken. */
  apply(action: S3Action): boolean;
  /** Applies an action and reports the state (when `final`). */
  dispatch(action: S3Action, final?: boolean): void;
  changed(): void;
  panel(): S3Panel;
  player: S3Player;
  body: BodyView;
  view: S3View;
  renderer(): S3Renderer;
  notices: Notices;
  presets: readonly S3Preset[];
  frameCamera(): void;
  editPoints(edit: 'add' | 'insert' | 'delete'): void;
  pick(i: number): void;
  announce(i: number): void;
  exportAs(kind: S3ExportKind): void;
  onShare(): void;
  onEmbed(): void;
}

export function s3PanelEvents(h: S3PanelHost): S3PanelEvents {
  return {
    onKind(curve) {
      h.apply({ kind: 'curveKind', curve });
      h.body.setEditing(false);
      h.changed();
    },
    onDegree(degree) {
      if (h.state().kind !== 'bezier') return;
      h.apply({ kind: 'degree', degree });
      h.body.setEditing(false);
      h.changed();
    },
    onPreset(id) {
      const p = h.presets.find((x) => x.id === id);
      if (!p || !h.apply({ kind: 'preset', preset: p })) return;
      if (p.state.camera) h.view.setCamera(h.state().camera);
      else h.frameCamera();
      h.body.setEditing(false);
      h.changed();
      // One preset's note at a time (older messages are about the previous scene).
      h.notices.clear();
      h.notices.show(p.note, 'info', 9000);
    },
    onProjection(projection) {
      if (!h.apply({ kind: 'projection', projection })) return;
      // The same points land elsewhere in another projection: framed again (same direction).
      h.view.frame(h.renderer().shownControl);
      h.apply({ kind: 'camera', camera: h.view.cameraState() });
      h.changed();
    },
    onRotation: (plane, degrees, final) => h.dispatch({ kind: 'rotation', plane, degrees }, final),
    onPole(c, value) {
      const q: number[] = [...(h.state().pole ?? [-1, 0, 0, 0])];
      q[c] = value;
      h.dispatch({ kind: 'pole', pole: q });
    },
    onPoleFromPoint: () => h.dispatch({ kind: 'pole', pole: h.state().points[h.panel().selectedPoint] ?? [] }),
    onResetRotation: () => h.dispatch({ kind: 'resetRotation' }),
    onDisplay: (change) => h.dispatch({ kind: 'display', change }),
    onSamples: (samples, final) => h.dispatch({ kind: 'samples', samples }, final),
    onParam: (index, value, final) => h.dispatch({ kind: 'param', index, value }, final),
    onTangentScale: (value, final) => h.dispatch({ kind: 'tangentScale', value }, final),
    onSegment: (index) => h.dispatch({ kind: 'segment', index }),
    onAllAtOnce: (all) => h.dispatch({ kind: 'allAtOnce', all }),
    onActiveSet: (index) => h.dispatch({ kind: 'activeSet', index }),
    onLabel(text) {
      h.dispatch({ kind: 'label', text });
      h.panel().sync(h.state(), h.renderer().listSpecs(h.state()), h.renderer().names(h.state()));
    },
    onAddSet: () => h.dispatch({ kind: 'addSet' }),
    onRemoveSet: () => h.dispatch({ kind: 'removeSet' }),
    onPointSelect(i) {
      h.pick(i);
      h.announce(i);
      h.changed();
    },
    onPointComponent(c, value) {
      const i = h.panel().selectedPoint;
      const q = [...h.state().points[i]!];
      q[c] = value;
      h.dispatch({ kind: 'movePoint', index: i, to: q });
      h.panel().showPoint(h.state(), i);
    },
    onPointAction: (edit) => h.editPoints(edit),
    onPlay() {
      h.player.setPlaying(!h.player.playing);
      h.changed();
    },
    onScrub: (t, final) => h.player.scrub(t, final),
    onSpeed: (v, final) => h.player.setSpeed(v, final),
    onKeyframe: (i) => h.player.setKeyframe(i),
    onShare() {
      h.onShare();
    },
    onEmbed() {
      h.onEmbed();
    },
    onExport(kind) {
      if (kind === 'glb' && !h.renderer().defined(h.state().active)) {
        h.notices.show(t('s3.figure.undefinedCurve', { message: h.renderer().why(h.state().active) }), 'error');
        return;
      }
      h.exportAs(kind);
    },
    onResetView() {
      h.view.setCamera(S3_DEFAULT_CAMERA);
      h.view.frame(h.renderer().shownControl);
      h.dispatch({ kind: 'camera', camera: h.view.cameraState() });
    },
  };
}
