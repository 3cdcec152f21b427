/**
 * The S³ figure's exports and imports: the state as JSON (and the reading of a state file the
 * figure's shell takes by its file picker or a drop), the CSV of every set's samples with ω, PNG of the
 * projection view or of the orientation view, SVG of the |ω| plot, and the .glb of the scene
 * (body with its quaternion track, projected curves and polygon as lines).
 */
import type { S3Api } from '../core/s3api';
import type { S3CurveSampler } from '../core/s3sampler';
import { errorMessage } from '../i18n/errors';
import { download } from '../export/download';
import { CURVE_NODE, orientationGlb, type OrientationAnimation, type SceneLine } from '../export/gltf';
import { s3SamplesCsv } from '../export/s3csv';
import { jsonToS3State, s3StateToJson } from '../export/s3json';
import { t } from '../i18n';
import type { LinkNotice } from '../state/notice';
import { quantize } from '../state/schema';
import { S3_SET_NAMES, type S3Env, type S3State } from '../state/s3';
import type { FigureShell } from './shell';
import { POLYGON_COLOR, SET_COLORS } from '../ui/palette';
import { plotToSvg, type LinePlot } from '../ui/plot';
import type { Object3D, WebGLRenderer } from 'three';

export type S3ExportKind = 'json' | 'open' | 'csv' | 'png' | 'png-body' | 'svg' | 'glb';

export interface S3IoHost {
  /** The figure's shell: its notices, file picker and PNG export. */
  shell: FigureShell;
  api: S3Api;
  state(): S3State;
  samplers: readonly S3CurveSampler[];
  /** Whether set i's curve is drawn (defined on the current points). */
  defined(i: number): boolean;
  /** The projection view's and the orientation view's renderers, each with a render-now. */
  views: { renderer: WebGLRenderer; renderNow(): void }[];
  body: Object3D;
  animation(): OrientationAnimation;
  omegaPlot: LinePlot;
  flushPlot(): void;
}

/** Reads a state file's text for the shell's file picker and drop (`FigureShell`). */
export function parseS3File(text: string, env: S3Env): { ok: true; state: S3State; notices: readonly LinkNotice[] } | { ok: false; error: string } {
  const result = jsonToS3State(text, env);
  return result.ok ? { ok: true, state: result.parsed.state, notices: result.parsed.notices } : { ok: false, error: result.error };
}

/** The export action (the file picker and the drop of a state file are the shell's). */
export function attachS3Io(h: S3IoHost): (kind: S3ExportKind) => void {
  const sampled = (): ({ quats: Float64Array; domain: [number, number] } | undefined)[] =>
    h.state().sets.map((_, i) => {
      const sm = h.samplers[i];
      if (!sm || !h.defined(i)) return undefined;
      const knots = sm.knots;
      return { quats: sm.quats, domain: knots.length > 1 ? [knots[0]!, knots[knots.length - 1]!] : [0, 1] };
    });

  return (kind) => {
    const s = h.state();
    // While playing, t runs unquantized: saved as a link would carry it.
    if (kind === 'json') download('shape-splines-s3-state.json', s3StateToJson({ ...s, t: quantize(s.t) }), 'application/json');
    else if (kind === 'open') h.shell.fileInput.click();
    else if (kind === 'png') h.shell.png(h.views[0]!, 'shape-splines-s3-view.png');
    else if (kind === 'png-body') h.shell.png(h.views[1]!, 'shape-splines-orientation.png');
    else if (kind === 'svg') {
      h.flushPlot();
      download('shape-splines-omega.svg', `${plotToSvg(h.omegaPlot)}\n`, 'image/svg+xml');
    } else if (kind === 'csv') {
      const sets = sampled();
      if (sets.every((x) => !x)) {
        h.shell.notices.show(t('io.nothingSampled'), 'error');
        return;
      }
      try {
        download('shape-splines-s3-samples.csv', s3SamplesCsv(s, sets, h.api), 'text/csv');
      } catch (e) {
        h.shell.notices.show(errorMessage(e), 'error');
      }
    } else {
      const lines: SceneLine[] = [];
      s.sets.forEach((_, i) => {
        if (h.defined(i)) lines.push({ name: `${CURVE_NODE}${S3_SET_NAMES[i]}`, color: SET_COLORS[i]!, segments: h.samplers[i]!.line });
      });
      const shape = s.sets.findIndex((_, i) => h.defined(i));
      if (s.display.polygon && shape >= 0) lines.push({ name: 'ShapeSplinesPolygon', color: POLYGON_COLOR, segments: h.samplers[shape]!.polygon });
      orientationGlb(h.body, h.animation(), lines).then(
        (bytes) => download('shape-splines-s3-scene.glb', new Blob([bytes], { type: 'model/gltf-binary' })),
        (e: unknown) => h.shell.notices.show(t('s3.figure.glbFailed', { message: errorMessage(e) }), 'error'),
      );
    }
  };
}
