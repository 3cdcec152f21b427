/**
 * The S³ panel (lil-gui): curve kind (Algorithm 1 Bézier of degree n with λ1..λn, G¹ spline
 * with per-segment λ1..λ3 and tangent scale s, cumulative curve with λ, μ: named by their
 * thesis symbols), parameter sets A–D, projection, 4D rotation, display toggles (projector
 * mode among them), the points, the orientation player, presets, exports and imports, Share
 * and Reset view. Every controller carries a `data-control` id; `configure` can reduce the
 * panel to a list of them (teaching page, embed mode). On a phone every group but the shape
 * parameters starts folded (`panelLayout.ts`).
 */
import GUI, { type Controller } from 'lil-gui';
import { PROJECTIONS, S3_KINDS, type ProjectionId, type S3Kind, type S3ParamSpec } from '../core/s3api';
import { t } from '../i18n';
import type { S3Preset } from '../presets_s3';
import { rawNumberEntry } from './rawNumber';
import { ANGLE, ROTATION_PLANES, S3_MAX_SETS, S3_SAMPLES, SPEED, TANGENT_SCALE, paramShape, type S3State } from '../state/s3';
import type { S3PanelEvents } from './s3panelEvents';
import { DEFAULT_POLE, PROJECTION_KEYS, S3_EXPORTS, kindLabel } from './s3names';
import { addExportMenu } from './exportMenu';
import { addProjectorToggle, fillWidth, foldForPhone, symbolName, unfoldAll } from './panelLayout';

export type { S3PanelEvents } from './s3panelEvents';
export { kindLabel } from './s3names';

type Model = Record<string, number | string | boolean | (() => void)>;

const fmt = (x: number): string => String(Number(x.toPrecision(6)));
const COMPONENTS = ['w', 'x', 'y', 'z'] as const;

export class S3Panel {
  readonly gui: GUI;
  private readonly model: Model = {};
  private readonly kindC: Controller;
  private readonly degreeC: Controller;
  private readonly presetC: Controller;
  private readonly projC: Controller;
  private readonly rotC: Controller[] = [];
  private readonly poleFolder: GUI;
  private readonly poleC: Controller[] = [];
  private readonly displayC: Controller[] = [];
  private readonly samplesC: Controller;
  private readonly paramsFolder: GUI;
  private readonly setsFolder: GUI;
  private readonly pointsFolder: GUI;
  private readonly playerFolder: GUI;
  private readonly tC: Controller;
  private readonly speedC: Controller;
  private readonly playC: Controller;
  private readonly shareC: Controller;
  private readonly embedC: Controller;
  private readonly compC: Controller[] = [];
  private readonly pointActions: Controller[] = [];
  private sliders: Controller[] = [];
  private segmentC: Controller | undefined;
  private allC: Controller | undefined;
  private sC: Controller | undefined;
  private activeC: Controller | undefined;
  private labelC: Controller | undefined;
  private pointC: Controller | undefined;
  private keyC: Controller | undefined;
  private configKey = '';
  private only: Set<string> | undefined;
  private pointSel = 0;

  constructor(
    container: HTMLElement,
    presets: readonly S3Preset[],
    private readonly events: S3PanelEvents,
  ) {
    this.gui = new GUI({ container, title: t('s3.panel.title'), injectStyles: false });
    fillWidth(this.gui);
    const m = this.model;
    Object.assign(m, {
      kind: 'spline',
      degree: 3,
      preset: '',
      proj: 'stereo-neg',
      samples: S3_SAMPLES.default,
      grid: true,
      poly: true,
      net: false,
      t: 0,
      speed: SPEED.default,
    });
    const tag = (c: Controller, id: string): Controller => {
      c.domElement.dataset.control = id;
      return c;
    };
    const kinds = Object.fromEntries(S3_KINDS.map((k) => [t('s3.kind.option', { label: kindLabel(k.id), section: k.section }), k.id]));
    this.kindC = tag(this.gui.add(m, 'kind', kinds).name(t('s3.panel.kind')).onChange((v: S3Kind) => events.onKind(v)), 'kind');
    this.degreeC = tag(this.gui.add(m, 'degree', 1, 10, 1).name(t('panel.degree')).onFinishChange((v: number) => events.onDegree(v)), 'degree');
    const presetOptions = Object.fromEntries([[t('panel.choose'), ''], ...presets.map((p) => [p.label, p.id])]);
    this.presetC = tag(
      this.gui
        .add(m, 'preset', presetOptions)
        .name(t('panel.preset'))
        .onChange((id: string) => {
          if (id) events.onPreset(id);
        }),
      'preset',
    );

    this.paramsFolder = this.gui.addFolder(t('panel.shapeParams'));
    this.setsFolder = this.gui.addFolder(t('panel.sets'));
    m.addSet = () => events.onAddSet();
    m.removeSet = () => events.onRemoveSet();
    tag(this.setsFolder.add(m, 'addSet').name(t('panel.addSet')), 'addSet');
    tag(this.setsFolder.add(m, 'removeSet').name(t('panel.removeSet')), 'removeSet');

    const view = this.gui.addFolder(t('s3.panel.view'));
    const projections = Object.fromEntries(PROJECTIONS.map((p) => [t(PROJECTION_KEYS[p.id]), p.id]));
    this.projC = tag(
      view
        .add(m, 'proj', projections)
        .name(t('s3.panel.projection'))
        .onChange((v: ProjectionId) => {
          this.poleFolder.show(v === 'stereo-pole');
          events.onProjection(v);
        }),
      'proj',
    );
    this.poleFolder = view.addFolder(t('s3.panel.pole'));
    this.poleFolder.domElement.title = t('s3.panel.poleTitle');
    COMPONENTS.forEach((c, i) => {
      const k = `pole${c}`;
      m[k] = DEFAULT_POLE[i]!;
      const ctl = this.poleFolder
        .add(m, k)
        .step(0.0001)
        .name(t('s3.panel.poleComponent', { c }))
        .onFinishChange((v: number) => events.onPole(i, v));
      this.poleC.push(tag(ctl, `pole-${c}`));
    });
    m.poleFromPoint = () => events.onPoleFromPoint();
    this.poleC.push(tag(this.poleFolder.add(m, 'poleFromPoint').name(t('s3.panel.poleFromPoint')), 'poleFromPoint'));
    const rot = view.addFolder(t('s3.panel.rotation'));
    ROTATION_PLANES.forEach((plane, i) => {
      const k = `rot${i}`;
      m[k] = 0;
      const c = rot
        .add(m, k, ANGLE.min, ANGLE.max, 0.1)
        .name(t('s3.panel.plane', { plane }))
        .onChange((v: number) => events.onRotation(i, v, false))
        .onFinishChange((v: number) => events.onRotation(i, v, true));
      c.domElement.title = t('s3.panel.planeTitle', { plane, a: plane[0]!, b: plane[1]! });
      this.rotC.push(tag(c, `rot-${plane}`));
    });
    m.resetRot = () => events.onResetRotation();
    tag(rot.add(m, 'resetRot').name(t('s3.panel.resetRot')), 'resetRot');
    this.displayC.push(
      tag(view.add(m, 'grid').name(t('s3.panel.grid')).onChange((v: boolean) => events.onDisplay({ grid: v })), 'grid'),
      tag(view.add(m, 'poly').name(t('s3.panel.poly')).onChange((v: boolean) => events.onDisplay({ polygon: v })), 'poly'),
      tag(view.add(m, 'net').name(t('s3.panel.net')).onChange((v: boolean) => events.onDisplay({ net: v })), 'net'),
      addProjectorToggle(view, m, (on) => events.onDisplay({ projector: on })),
    );
    this.samplesC = tag(
      view
        .add(m, 'samples', S3_SAMPLES.min, S3_SAMPLES.max, 1)
        .name(t('s3.panel.samples'))
        .onChange((v: number) => events.onSamples(v, false))
        .onFinishChange((v: number) => events.onSamples(v, true)),
      'samples',
    );

    this.pointsFolder = this.gui.addFolder(t('s3.panel.points'));
    COMPONENTS.forEach((c, i) => {
      const k = `q${c}`;
      m[k] = 0;
      const ctl = this.pointsFolder
        .add(m, k, -1, 1)
        .step(0.0001)
        .name(t('s3.panel.component', { c }))
        .onFinishChange((v: number) => events.onPointComponent(i, v));
      this.compC.push(tag(ctl, `q${c}`));
    });
    m.addPoint = () => events.onPointAction('add');
    m.insertPoint = () => events.onPointAction('insert');
    m.deletePoint = () => events.onPointAction('delete');
    this.pointActions.push(
      tag(this.pointsFolder.add(m, 'addPoint').name(t('s3.panel.addPoint')), 'addPoint'),
      tag(this.pointsFolder.add(m, 'insertPoint').name(t('s3.panel.insertPoint')), 'insertPoint'),
      tag(this.pointsFolder.add(m, 'deletePoint').name(t('s3.panel.deletePoint')), 'deletePoint'),
    );

    this.playerFolder = this.gui.addFolder(t('s3.panel.player'));
    m.play = () => events.onPlay();
    this.playC = tag(this.playerFolder.add(m, 'play').name(t('s3.panel.play')), 'play');
    this.tC = tag(
      this.playerFolder
        .add(m, 't', 0, 1, 0.001)
        .name(t('s3.panel.t'))
        .onChange((v: number) => events.onScrub(v, false))
        .onFinishChange((v: number) => events.onScrub(v, true)),
      't',
    );
    this.speedC = tag(
      this.playerFolder
        .add(m, 'speed', SPEED.min, SPEED.max, 0.05)
        .name(t('s3.panel.speed'))
        .onChange((v: number) => events.onSpeed(v, false))
        .onFinishChange((v: number) => events.onSpeed(v, true)),
      'speed',
    );

    const io = addExportMenu(this.gui, m, S3_EXPORTS, (kind) => (kind === 'embed' ? events.onEmbed() : events.onExport(kind)));
    this.embedC = io[io.length - 1]!;
    m.share = () => events.onShare();
    m.resetView = () => events.onResetView();
    this.shareC = tag(this.gui.add(m, 'share').name(t('panel.share')), 'share');
    tag(this.gui.add(m, 'resetView').name(t('panel.resetView')), 'resetView');
    foldForPhone(this.gui, [this.paramsFolder]);
  }

  /** Shows `s`; rebuilds the parameter sliders and selectors when kind, point or set count changed. */
  sync(s: S3State, specs: readonly S3ParamSpec[], names: readonly string[]): void {
    const m = this.model;
    const count = s.points.length;
    const set = s.sets[s.active]!;
    Object.assign(m, {
      kind: s.kind,
      degree: count - 1,
      preset: '',
      proj: s.projection,
      samples: s.samples,
      grid: s.display.grid,
      poly: s.display.polygon,
      net: s.display.net,
      projector: !!s.display.projector,
      t: s.t,
      speed: s.speed,
    });
    s.rotation.forEach((v, i) => (m[`rot${i}`] = v));
    COMPONENTS.forEach((c, i) => (m[`pole${c}`] = (s.pole ?? DEFAULT_POLE)[i]!));
    for (const c of this.poleC) c.updateDisplay();
    this.poleFolder.show(s.projection === 'stereo-pole');
    for (const c of [this.kindC, this.degreeC, this.presetC, this.projC, this.samplesC, this.tC, this.speedC, ...this.rotC, ...this.displayC]) c.updateDisplay();
    this.degreeC.show(s.kind === 'bezier');
    const { lists } = paramShape(s.kind, count);
    const key = `${s.kind}/${count}/${s.sets.length}`;
    if (key !== this.configKey) {
      this.configKey = key;
      for (const c of this.sliders) c.destroy();
      for (const c of [this.segmentC, this.allC, this.sC, this.activeC, this.labelC, this.pointC, this.keyC]) c?.destroy();
      this.segmentC = this.allC = this.sC = undefined;
      if (s.kind === 'spline') {
        m.segment = s.segmentSel;
        m.all = s.allAtOnce;
        this.allC = this.paramsFolder
          .add(m, 'all')
          .name(t('s3.panel.allSegments'))
          .onChange((v: boolean) => this.events.onAllAtOnce(v));
        this.allC.domElement.dataset.control = 'all';
        if (lists > 1) {
          this.segmentC = this.paramsFolder
            .add(m, 'segment', 0, lists - 1, 1)
            .name(t('panel.segment'))
            .onFinishChange((v: number) => this.events.onSegment(v));
          this.segmentC.domElement.dataset.control = 'segment';
        }
      }
      this.sliders = specs.map((spec, k) => {
        const id = `p${k}`;
        m[id] = 0;
        const c = this.paramsFolder
          .add(m, id, spec.hardMin, spec.hardMax, 0.01)
          .onChange((v: number) => this.events.onParam(k, v, false))
          .onFinishChange((v: number) => this.events.onParam(k, v, true));
        symbolName(c, spec.label, `  [${fmt(spec.min)}, ${fmt(spec.max)}]`);
        rawNumberEntry(c, spec.hardMin, spec.hardMax, (v) => this.events.onParam(k, v, true));
        c.domElement.dataset.control = s.kind === 'spline' ? `seg-${spec.key}` : spec.key;
        c.domElement.title = t('s3.panel.sliderTitle', { label: spec.label, min: fmt(spec.min), max: fmt(spec.max), hardMin: fmt(spec.hardMin), hardMax: fmt(spec.hardMax) });
        return c;
      });
      if (s.kind === 'spline') {
        m.s = s.tangentScale;
        this.sC = this.paramsFolder
          .add(m, 's', TANGENT_SCALE.min, TANGENT_SCALE.max, 0.01)
          .name(t('s3.panel.tangentScale'))
          .onChange((v: number) => this.events.onTangentScale(v, false))
          .onFinishChange((v: number) => this.events.onTangentScale(v, true));
        this.sC.domElement.dataset.control = 's';
      }
      // "Set A: λ = 0", not "Set A: A: λ = 0" for a label that already starts with its letter.
      const own = (letter: string, label: string): string => label.replace(new RegExp(`^${letter}\\s*[:：]\\s*`), '');
      const setNames = Object.fromEntries(s.sets.map((x, i) => [t('s3.panel.setOption', { letter: 'ABCD'[i]!, label: own('ABCD'[i]!, x.label) }), i]));
      m.active = s.active;
      this.activeC = this.setsFolder.add(m, 'active', setNames).name(t('panel.editing')).onChange((v: number) => this.events.onActiveSet(Number(v)));
      this.activeC.domElement.dataset.control = 'active';
      m.label = set.label;
      this.labelC = this.setsFolder
        .add(m, 'label')
        .name(t('s3.panel.label'))
        .onFinishChange((v: string) => this.events.onLabel(v));
      this.labelC.domElement.dataset.control = 'label';
      const pointNames = Object.fromEntries(names.map((n, i) => [n, i]));
      m.point = Math.min(this.pointSel, count - 1);
      this.pointC = this.pointsFolder.add(m, 'point', pointNames).name(t('s3.panel.point')).onChange((v: number) => this.events.onPointSelect(Number(v)));
      this.pointC.domElement.dataset.control = 'point';
      // Keep the selector first in its folder.
      this.pointsFolder.$children.prepend(this.pointC.domElement);
      const keyNames = Object.fromEntries([[t('s3.panel.keyNone'), -1], ...names.map((n, i) => [t('s3.panel.keyPoint', { name: n }), i])]);
      m.key = s.keyframe;
      this.keyC = this.playerFolder.add(m, 'key', keyNames).name(t('s3.panel.keyframe')).onChange((v: number) => this.events.onKeyframe(Number(v)));
      this.keyC.domElement.dataset.control = 'key';
    }
    m.segment = s.segmentSel;
    m.all = s.allAtOnce;
    m.active = s.active;
    m.label = set.label;
    m.key = s.keyframe;
    if (s.kind === 'spline') m.s = s.tangentScale;
    for (const c of [this.segmentC, this.allC, this.sC, this.activeC, this.labelC, this.keyC]) c?.updateDisplay();
    this.segmentC?.show(!s.allAtOnce);
    this.syncParams(s, specs);
    this.paramsFolder.title(
      s.kind === 'spline' ? (s.allAtOnce ? t('s3.panel.paramsAll') : t('s3.panel.paramsSegment', { n: s.segmentSel })) : t('panel.shapeParams'),
    );
    this.setsFolder.controllers.find((c) => c.domElement.dataset.control === 'addSet')?.enable(s.sets.length < S3_MAX_SETS);
    this.setsFolder.controllers.find((c) => c.domElement.dataset.control === 'removeSet')?.enable(s.sets.length > 1);
    for (const c of this.pointActions) c.show(s.kind === 'spline');
    this.showPoint(s, Math.min(this.pointSel, count - 1));
    this.applyFilter();
  }

  /**
   * Shows the shape parameters of the active set (and whether each is beyond its
   * non-negativity range) in the sliders: all a parameter change needs (`sync` does the rest).
   */
  syncParams(s: S3State, specs: readonly S3ParamSpec[]): void {
    const set = s.sets[s.active]!;
    const list = s.kind === 'spline' ? set.params[s.segmentSel] : set.params[0];
    this.sliders.forEach((c, k) => {
      const v = list?.[k] ?? 0;
      this.model[`p${k}`] = v;
      c.updateDisplay();
      const spec = specs[k];
      c.domElement.classList.toggle('beyond-range', !!spec && (v < spec.min || v > spec.max));
    });
  }

  /** Shows point i's quaternion in the number fields. */
  showPoint(s: S3State, i: number): void {
    this.pointSel = i;
    const q = s.points[i];
    if (!q) return;
    this.model.point = i;
    this.pointC?.updateDisplay();
    COMPONENTS.forEach((c, k) => {
      this.model[`q${c}`] = q[k]!;
      this.compC[k]!.updateDisplay();
    });
  }

  get selectedPoint(): number { return this.pointSel; }

  /** Updates the scrub slider (the figure calls this a few times a second while playing). */
  showT(t: number): void {
    this.model.t = t;
    this.tC.updateDisplay();
  }

  setPlaying(playing: boolean): void { this.playC.name(t(playing ? 's3.panel.pause' : 's3.panel.play')); }

  /**
   * Restricts the panel: 'full', or only the controllers whose data-control id is listed
   * (folders left empty are hidden); `share` and `embed` show or hide the Share and Embed buttons.
   */
  configure(opts: { controls: 'full' | readonly string[]; share: boolean; embed?: boolean }): void {
    this.only = opts.controls === 'full' ? undefined : new Set(opts.controls);
    if (this.only) unfoldAll(this.gui);
    this.shareC.show(opts.share);
    this.embedC.show(opts.embed ?? false);
    this.applyFilter();
  }

  private applyFilter(): void {
    const only = this.only;
    if (!only) return;
    const walk = (gui: GUI): boolean => {
      let any = false;
      for (const c of gui.controllers) {
        const id = c.domElement.dataset.control ?? '';
        const keep = only.has(id) || only.has(id.replace(/^seg-/, ''));
        if (!keep) c.show(false);
        else if (c === this.degreeC) c.show(this.model.kind === 'bezier');
        else if (this.pointActions.includes(c)) c.show(this.model.kind === 'spline');
        else if (c === this.segmentC) c.show(!this.model.all);
        else c.show(true);
        if (keep) any = true;
      }
      for (const f of gui.folders) {
        const keep = walk(f);
        f.show(keep);
        any ||= keep;
      }
      return any;
    };
    walk(this.gui);
  }
}
