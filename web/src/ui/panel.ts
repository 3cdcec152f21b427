/**
 * The parameter panel (lil-gui), generated from the registry, in the thesis's order: the
 * curve (family, degree, closure, preset); the active parameter set's shape parameters (global
 * sliders, then the selected segment's and joint's, or all at once); the control points;
 * parameter sets A–D for overlays; the display (comb, nets, plot axis, samples, projector mode,
 * reset view); export / import and Share. Every slider is named by its thesis symbol, spans its
 * parameter's hard range, shows the non-negativity range (and the thesis's stated range where
 * it differs) beside the symbol, and has a numeric entry field. On a phone every group but the
 * shape parameters starts folded (`panelLayout.ts`; the look is `panel.css`'s).
 */
import GUI, { type Controller } from 'lil-gui';
import type { ParamSpec, Registry, Scope } from '../families';
import { PRESETS } from '../presets';
import { COMB_SCALE, MAX_SETS, SAMPLES, SET_NAMES, type ViewState } from '../state/schema';
import { familyName, presetLabel, t } from '../i18n';
import { rawNumberEntry } from './rawNumber';
import { addExportMenu } from './exportMenu';
import { addProjectorToggle, fillWidth, foldForPhone, symbolName, unfoldAll } from './panelLayout';

export interface PanelEvents {
  onFamily(id: string): void;
  onDegree(n: number): void;
  onClosed(closed: boolean): void;
  onParam(scope: Scope, i: number, value: number, final: boolean): void;
  onSelect(kind: 'segment' | 'joint', index: number): void;
  onAllAtOnce(all: boolean): void;
  onActiveSet(i: number): void;
  onAddSet(): void;
  onRemoveSet(): void;
  onSamples(n: number, final: boolean): void;
  onDisplay(change: Partial<ViewState['display']>, final: boolean): void;
  onPointAction(action: 'add' | 'insert' | 'delete'): void;
  onPreset(id: string): void;
  onShare(): void;
  onExport(kind: 'json' | 'open' | 'csv' | 'png' | 'svg' | 'embed'): void;
  onResetPoints(): void;
  onResetView(): void;
}

type Model = Record<string, number | string | boolean | (() => void)>;

/** The range shown beside a slider's symbol: non-negativity range, and the thesis's where it differs. */
function rangeText(spec: ParamSpec): string {
  const stated = spec.stated ? `; ${t('panel.thesisRange')}: [${spec.stated[0]}, ${spec.stated[1]}]` : '';
  return `  [${fmt(spec.min)}, ${fmt(spec.max)}]${stated}`;
}

const fmt = (x: number): string => String(Number(x.toPrecision(6)));

export class Panel {
  readonly gui: GUI;
  private readonly model: Model = {};
  private readonly globalFolder: GUI;
  private readonly segmentFolder: GUI;
  private readonly jointFolder: GUI;
  private readonly setsFolder: GUI;
  private readonly pointsFolder: GUI;
  private sliders: Record<Scope, Controller[]> = { global: [], segment: [], joint: [] };
  private readonly familyController: Controller;
  private readonly degreeController: Controller;
  private readonly closedController: Controller;
  private readonly samplesController: Controller;
  private segmentSel: Controller | undefined;
  private jointSel: Controller | undefined;
  private readonly allController: Controller;
  private activeController: Controller | undefined;
  private readonly displayControllers: Controller[] = [];
  private readonly projectorController: Controller;
  private readonly pointButtons: Controller[];
  private configKey = '';

  constructor(
    container: HTMLElement,
    private readonly registry: Registry,
    private readonly events: PanelEvents,
  ) {
    this.gui = new GUI({ container, title: t('panel.title'), injectStyles: false });
    fillWidth(this.gui);
    const m = this.model;
    const familyOptions = Object.fromEntries(registry.families.map((f) => [`${familyName(f)} (${f.section})`, f.id]));
    Object.assign(m, {
      family: registry.families[0]!.id,
      degree: registry.families[0]!.defaultDegree,
      closed: false,
      samples: SAMPLES.default,
      preset: '',
      all: true,
      comb: false,
      combScale: COMB_SCALE.default,
      net: false,
      plotX: 't',
    });
    this.familyController = this.gui.add(m, 'family', familyOptions).name(t('panel.family')).onChange((v: string) => events.onFamily(v));
    this.degreeController = this.gui.add(m, 'degree', 1, 10, 1).name(t('panel.degree')).onFinishChange((v: number) => events.onDegree(v));
    this.closedController = this.gui.add(m, 'closed').name(t('panel.closed')).onChange((v: boolean) => events.onClosed(v));
    const presetOptions = Object.fromEntries([[t('panel.choose'), ''], ...PRESETS.map((p) => [presetLabel(p), p.id])]);
    const preset = this.gui
      .add(m, 'preset', presetOptions)
      .name(t('panel.preset'))
      .onChange((id: string) => {
        if (id) events.onPreset(id);
      });
    this.globalFolder = this.gui.addFolder(t('panel.shapeParams'));
    this.segmentFolder = this.gui.addFolder(t('panel.segmentParams'));
    this.jointFolder = this.gui.addFolder(t('panel.jointParams'));
    this.allController = this.gui.add(m, 'all').name(t('panel.allAtOnce')).onChange((v: boolean) => events.onAllAtOnce(v));
    this.pointsFolder = this.gui.addFolder(t('panel.points'));
    m.addPoint = () => events.onPointAction('add');
    m.insertPoint = () => events.onPointAction('insert');
    m.deletePoint = () => events.onPointAction('delete');
    m.resetPoints = () => events.onResetPoints();
    this.pointButtons = [
      this.pointsFolder.add(m, 'addPoint').name(t('panel.addPoint')),
      this.pointsFolder.add(m, 'insertPoint').name(t('panel.insertPoint')),
      this.pointsFolder.add(m, 'deletePoint').name(t('panel.deletePoint')),
    ];
    this.pointsFolder.add(m, 'resetPoints').name(t('panel.resetPoints'));
    this.setsFolder = this.gui.addFolder(t('panel.sets'));
    m.addSet = () => events.onAddSet();
    m.removeSet = () => events.onRemoveSet();
    this.setsFolder.add(m, 'addSet').name(t('panel.addSet'));
    this.setsFolder.add(m, 'removeSet').name(t('panel.removeSet'));
    const display = this.gui.addFolder(t('panel.display'));
    this.displayControllers.push(
      display.add(m, 'comb').name(t('panel.comb')).onChange((v: boolean) => events.onDisplay({ comb: v }, true)),
      display
        .add(m, 'combScale', COMB_SCALE.min, COMB_SCALE.max, 0.01)
        .name(t('panel.combScale'))
        .onChange((v: number) => events.onDisplay({ combScale: v }, false))
        .onFinishChange((v: number) => events.onDisplay({ combScale: v }, true)),
      display.add(m, 'net').name(t('panel.net')).onChange((v: boolean) => events.onDisplay({ net: v }, true)),
      display
        .add(m, 'plotX', { [t('panel.overT')]: 't', [t('panel.overS')]: 's' })
        .name(t('panel.plotOver'))
        .onChange((v: 't' | 's') => events.onDisplay({ plotX: v }, true)),
    );
    this.samplesController = display
      .add(m, 'samples', SAMPLES.min, SAMPLES.max, 1)
      .name(t('panel.samples'))
      .onChange((v: number) => events.onSamples(v, false))
      .onFinishChange((v: number) => events.onSamples(v, true));
    this.projectorController = addProjectorToggle(display, m, (on) => events.onDisplay({ projector: on }, true));
    m.resetView = () => events.onResetView();
    display.add(m, 'resetView').name(t('panel.resetView'));
    addExportMenu(
      this.gui,
      m,
      [
        ['json', 'panel.saveJson'],
        ['open', 'panel.openJson'],
        ['csv', 'panel.csv'],
        ['png', 'panel.png'],
        ['svg', 'panel.svg'],
        ['embed', 'panel.embed'],
      ] as const,
      (kind) => events.onExport(kind),
    );
    m.share = () => events.onShare();
    this.shareController = this.gui.add(m, 'share').name(t('panel.share'));
    this.shareController.domElement.dataset.control = 'share';
    const tag = (c: Controller, id: string): void => {
      c.domElement.dataset.control = id;
    };
    tag(this.familyController, 'family');
    tag(this.degreeController, 'degree');
    tag(this.closedController, 'closed');
    tag(this.samplesController, 'samples');
    tag(this.allController, 'all');
    tag(preset, 'preset');
    ['comb', 'combScale', 'net', 'plotX'].forEach((id, i) => tag(this.displayControllers[i]!, id));
    foldForPhone(this.gui, [this.globalFolder, this.segmentFolder, this.jointFolder]);
  }

  /** Shows whether projector mode is on (set by the link, a file or the checkbox). */
  showProjector(on: boolean): void {
    this.model.projector = on;
    this.projectorController.updateDisplay();
  }

  private sliders_(folder: GUI, scope: Scope, specs: ParamSpec[]): Controller[] {
    return specs.map((spec, i) => {
      const k = `${scope}${i}`;
      this.model[k] = spec.default;
      const c = folder
        .add(this.model, k, spec.hardMin, spec.hardMax, 0.01)
        .onChange((v: number) => this.events.onParam(scope, i, v, false))
        .onFinishChange((v: number) => this.events.onParam(scope, i, v, true));
      // A typed value beyond the hard range reaches the core, which refuses it with its message.
      symbolName(c, spec.label, rangeText(spec));
      rawNumberEntry(c, spec.hardMin, spec.hardMax, (v) => this.events.onParam(scope, i, v, true));
      c.domElement.dataset.control = scope === 'global' ? spec.key : `${scope}-${spec.key}`;
      c.domElement.title = t('panel.sliderTitle', { label: spec.label, min: fmt(spec.min), max: fmt(spec.max), hardMin: fmt(spec.hardMin), hardMax: fmt(spec.hardMax) });
      return c;
    });
  }

  /** Shows `s` in the panel; rebuilds sliders when family, degree or topology changed. */
  /**
   * Shows `value` — what the figure applied (quantized, or typed beyond the slider) — in the
   * slider and field of parameter `i` of `scope`: what is shown is what is applied.
   */
  showParam(scope: Scope, i: number, value: number): void {
    this.model[`${scope}${i}`] = value;
    this.sliders[scope][i]?.updateDisplay();
  }

  sync(s: ViewState): void {
    const family = this.registry.familyOrDefault(s.family);
    const set = s.sets[s.active]!;
    const m = this.model;
    Object.assign(m, { family: s.family, degree: s.degree, closed: s.closed, samples: s.samples, all: s.allAtOnce, preset: '' });
    Object.assign(m, { comb: s.display.comb, combScale: s.display.combScale, net: s.display.net, plotX: s.display.plotX });
    this.familyController.updateDisplay();
    this.degreeController.min(family.minDegree).max(family.maxDegree).updateDisplay();
    this.degreeController.show(family.minDegree !== family.maxDegree);
    const spline = family.topology.kind === 'spline';
    this.closedController.show(family.topology.kind === 'spline' && family.topology.closable).updateDisplay();
    for (const c of this.pointButtons) c.show(spline);
    this.samplesController.updateDisplay();
    for (const c of this.displayControllers) c.updateDisplay();

    const segSpecs = this.registry.scoped(family, s.degree, 'segment');
    const jointSpecs = this.registry.scoped(family, s.degree, 'joint');
    const key = `${s.family}/${s.degree}/${set.segment.length}/${set.joint.length}/${s.sets.length}`;
    if (key !== this.configKey) {
      this.configKey = key;
      for (const c of [...this.sliders.global, ...this.sliders.segment, ...this.sliders.joint]) c.destroy();
      this.segmentSel?.destroy();
      this.jointSel?.destroy();
      this.activeController?.destroy();
      this.sliders.global = this.sliders_(this.globalFolder, 'global', this.registry.scoped(family, s.degree, 'global'));
      m.segmentSel = s.segmentSel;
      m.jointSel = s.jointSel;
      this.segmentSel = undefined;
      this.jointSel = undefined;
      if (segSpecs.length && set.segment.length > 1) {
        this.segmentSel = this.segmentFolder
          .add(m, 'segmentSel', 0, set.segment.length - 1, 1)
          .name(t('panel.segment'))
          .onFinishChange((v: number) => this.events.onSelect('segment', v));
        this.segmentSel.domElement.dataset.control = 'segmentSel';
      }
      this.sliders.segment = this.sliders_(this.segmentFolder, 'segment', segSpecs);
      if (jointSpecs.length && set.joint.length > 1) {
        this.jointSel = this.jointFolder
          .add(m, 'jointSel', 0, set.joint.length - 1, 1)
          .name(t('panel.joint'))
          .onFinishChange((v: number) => this.events.onSelect('joint', v));
        this.jointSel.domElement.dataset.control = 'jointSel';
      }
      this.sliders.joint = this.sliders_(this.jointFolder, 'joint', jointSpecs);
      const names = Object.fromEntries(s.sets.map((_, i) => [t('panel.setName', { name: SET_NAMES[i]! }), i]));
      m.active = s.active;
      this.activeController = this.setsFolder.add(m, 'active', names).name(t('panel.editing')).onChange((v: number) => this.events.onActiveSet(Number(v)));
      this.activeController.domElement.dataset.control = 'active';
    }
    this.globalFolder.show(this.sliders.global.length > 0);
    this.segmentFolder.show(segSpecs.length > 0 && set.segment.length > 0);
    this.jointFolder.show(jointSpecs.length > 0 && set.joint.length > 0);
    this.allController.show(segSpecs.length + jointSpecs.length > 0 && set.segment.length + set.joint.length > 1);
    this.segmentFolder.title(s.allAtOnce ? t('panel.segmentParamsAll') : t('panel.segmentParamsOne', { n: s.segmentSel }));
    this.jointFolder.title(s.allAtOnce ? t('panel.jointParamsAll') : t('panel.jointParamsOne', { n: s.jointSel }));
    this.segmentSel?.show(!s.allAtOnce);
    this.jointSel?.show(!s.allAtOnce);
    m.segmentSel = s.segmentSel;
    m.jointSel = s.jointSel;
    m.active = s.active;
    this.segmentSel?.updateDisplay();
    this.jointSel?.updateDisplay();
    this.activeController?.updateDisplay();
    this.allController.updateDisplay();
    const fill = (scope: Scope, values: readonly number[] | undefined): void => {
      this.sliders[scope].forEach((c, i) => {
        m[`${scope}${i}`] = values?.[i] ?? 0;
        c.updateDisplay();
      });
    };
    fill('global', set.global);
    fill('segment', set.segment[s.segmentSel]);
    fill('joint', set.joint[s.jointSel]);
    this.setsFolder.show(true);
    this.setsFolder.controllers[0]?.enable(s.sets.length < MAX_SETS);
    this.setsFolder.controllers[1]?.enable(s.sets.length > 1);
    this.applyFilter();
  }

  /**
   * Restricts the panel: 'full', or only the controllers whose data-control id is listed
   * (folders left empty are hidden); `share` shows or hides the Share button.
   */
  configure(opts: { controls: 'full' | readonly string[]; share: boolean; embed: boolean }): void {
    this.only = opts.controls === 'full' ? undefined : new Set(opts.controls);
    if (this.only) unfoldAll(this.gui);
    this.shareController?.show(opts.share);
    this.gui.controllersRecursive().find((c) => c.domElement.dataset.control === 'export-embed')?.show(opts.embed);
    this.applyFilter();
  }

  private only: Set<string> | undefined;
  private shareController: Controller | undefined;

  private applyFilter(): void {
    const only = this.only;
    if (!only) return;
    const walk = (gui: GUI): boolean => {
      let any = false;
      for (const c of gui.controllers) {
        const id = c.domElement.dataset.control ?? '';
        const keep = only.has(id) || only.has(id.replace(/^(segment|joint)-/, ''));
        c.show(keep && !c.domElement.classList.contains('hidden-by-sync'));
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
    this.gui.title(t('panel.titleFiltered'));
  }

  /** Shows `value` on slider `i` of `scope` (a parameter set by script rather than by the slider). */
  syncParam(scope: Scope, i: number, value: number): void {
    this.model[`${scope}${i}`] = value;
    this.sliders[scope][i]?.updateDisplay();
  }

  /**
   * Marks (amber) the sliders whose values lie outside the non-negativity range: the global
   * ones, and the per-segment and per-joint ones with the values they show (`values.segment`
   * is the selected segment's list, `values.joint` the selected joint's).
   */
  markWarnings(values: Record<Scope, readonly number[]>, specs: Record<Scope, readonly ParamSpec[]>): void {
    for (const scope of ['global', 'segment', 'joint'] as const) {
      this.sliders[scope].forEach((c, i) => {
        const v = values[scope][i] ?? 0;
        const spec = specs[scope][i];
        c.domElement.classList.toggle('beyond-range', !!spec && (v < spec.min || v > spec.max));
      });
    }
  }
}
