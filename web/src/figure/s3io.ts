/**
 * The S³ figure's exports and imports: the state as JSON (and its import by the file picker or
 * by dropping a file on the figure), the CSV of every set's samples with ω, PNG of the
 * projection view or of the orientation view, SVG of the |ω| plot, and the .glb of the scene
 * (body with its quaternion track, projected curves and polygon as lines).
 */
import type { S3Api } from '../core/s3api';
import type { S3CurveSampler } from '../core/s3sampler';
import { errorMessage } from '../i18n/errors';
import { download } from '../export/download';
import { CURVE_NODE, orientationGlb, type OrientationAnimation, type SceneLine } from '../export/gltf';
import { MAX_IMPORT_BYTES } from '../export/json';
import { s3SamplesCsv } from '../export/s3csv';
import { jsonToS3State, s3StateToJson } from '../export/s3json';
import { t } from '../i18n';
import { noticeText } from '../state/notice';
import { quantize } from '../state/schema';
import { S3_SET_NAMES, type S3Env, type S3State } from '../state/s3';
import type { Notices } from '../ui/notices';
import { acceptStateFiles } from '../ui/fileDrop';
import { POLYGON_COLOR, SET_COLORS } from '../ui/palette';
import { plotToSvg, type LinePlot } from '../ui/plot';
import type { Object3D, WebGLRenderer } from 'three';

export type S3ExportKind = 'json' | 'open' | 'csv' | 'png' | 'png-body' | 'svg' | 'glb';

export interface S3IoHost {
  root: HTMLElement;
  api: S3Api;
  env: S3Env;
  notices: Notices;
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
  /** Replaces the state by an imported one; false (state kept) when it cannot be drawn. */
  importState(s: S3State): boolean;
}

/** Wires the file picker and drag-and-drop; returns the export action. */
export function attachS3Io(h: S3IoHost): (kind: S3ExportKind) => void {
  const fileInput = acceptStateFiles(h.root, h.notices, MAX_IMPORT_BYTES, importFile);

  async function importFile(file: File): Promise<void> {
    let text: string;
    try {
      text = await file.text();
    } catch (e) {
      h.notices.show(t('figure.fileMessage', { file: file.name, message: errorMessage(e) }), 'error');
      return;
    }
    const result = jsonToS3State(text, h.env);
    if (!result.ok) {
      h.notices.show(t('figure.fileMessage', { file: file.name, message: result.error }), 'error');
      return;
    }
    if (!h.importState(result.parsed.state)) {
      h.notices.show(t('figure.fileMessage', { file: file.name, message: t('io.notDrawable') }), 'error');
      return;
    }
    for (const n of result.parsed.notices) h.notices.show(t('figure.fileMessage', { file: file.name, message: noticeText(n) }), n.kind, 0);
    h.notices.show(t('figure.opened', { file: file.name }), 'info');
  }

  const sampled = (): ({ quats: Float64Array; domain: [number, number] } | undefined)[] =>
    h.state().sets.map((_, i) => {
      const sm = h.samplers[i];
      if (!sm || !h.defined(i)) return undefined;
      const knots = sm.knots;
      return { quats: sm.quats, domain: knots.length > 1 ? [knots[0]!, knots[knots.length - 1]!] : [0, 1] };
    });

  function png(view: { renderer: WebGLRenderer; renderNow(): void }, name: string): void {
    // Render and read back in the same task (the drawing buffer is not preserved).
    view.renderNow();
    view.renderer.domElement.toBlob((b) => (b ? download(name, b) : h.notices.show(t('figure.noCapture'), 'error')), 'image/png');
  }

  return (kind) => {
    const s = h.state();
    // While playing, t runs unquantized: saved as a link would carry it.
    if (kind === 'json') download('shape-splines-s3-state.json', s3StateToJson({ ...s, t: quantize(s.t) }), 'application/json');
    else if (kind === 'open') fileInput.click();
    else if (kind === 'png') png(h.views[0]!, 'shape-splines-s3-view.png');
    else if (kind === 'png-body') png(h.views[1]!, 'shape-splines-orientation.png');
    else if (kind === 'svg') {
      h.flushPlot();
      download('shape-splines-omega.svg', `${plotToSvg(h.omegaPlot)}\n`, 'image/svg+xml');
    } else if (kind === 'csv') {
      const sets = sampled();
      if (sets.every((x) => !x)) {
        h.notices.show(t('io.nothingSampled'), 'error');
        return;
      }
      try {
        download('shape-splines-s3-samples.csv', s3SamplesCsv(s, sets, h.api), 'text/csv');
      } catch (e) {
        h.notices.show(errorMessage(e), 'error');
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
        (e: unknown) => h.notices.show(t('s3.figure.glbFailed', { message: errorMessage(e) }), 'error'),
      );
    }
  };
}
