/**
 * The parameter panel (lil-gui), generated from the registry: family, degree, one slider per
 * shape parameter over its hard range (with the non-negativity range in its label and a
 * numeric entry field), samples, presets, and the share / reset actions.
 */
import GUI, { type Controller } from 'lil-gui';
import type { Registry } from '../families';
import { PRESETS } from '../presets';
import { SAMPLES, type ViewState } from '../state/schema';

export interface PanelEvents {
  onFamily(id: string): void;
  onDegree(n: number): void;
  onParam(i: number, value: number, final: boolean): void;
  onSamples(n: number, final: boolean): void;
  onPreset(id: string): void;
  onShare(): void;
  onResetPoints(): void;
  onResetView(): void;
}

export class Panel {
  readonly gui: GUI;
  private readonly model: Record<string, number | string | (() => void)> = {};
  private params: GUI;
  private paramControllers: Controller[] = [];
  private degreeController: Controller;
  private familyController: Controller;
  private samplesController: Controller;
  private configKey = '';

  constructor(
    container: HTMLElement,
    private readonly registry: Registry,
    private readonly events: PanelEvents,
  ) {
    this.gui = new GUI({ container, title: 'Curve' });
    // Fill the side panel instead of lil-gui's fixed default width.
    this.gui.domElement.style.setProperty('--width', '100%');
    this.gui.domElement.style.width = '100%';
    const familyOptions = Object.fromEntries(registry.families.map((f) => [`${f.name} (${f.section})`, f.id]));
    this.model.family = registry.families[0]!.id;
    this.model.degree = registry.families[0]!.defaultDegree;
    this.model.samples = SAMPLES.default;
    this.model.preset = '';
    this.familyController = this.gui
      .add(this.model, 'family', familyOptions)
      .name('Family')
      .onChange((v: string) => events.onFamily(v));
    this.degreeController = this.gui
      .add(this.model, 'degree', 1, 10, 1)
      .name('Degree n')
      .onFinishChange((v: number) => events.onDegree(v));
    this.params = this.gui.addFolder('Shape parameters');
    this.samplesController = this.gui
      .add(this.model, 'samples', SAMPLES.min, SAMPLES.max, 1)
      .name('Samples')
      .onChange((v: number) => events.onSamples(v, false))
      .onFinishChange((v: number) => events.onSamples(v, true));
    const presetOptions = Object.fromEntries([['— choose —', ''], ...PRESETS.map((p) => [p.label, p.id])]);
    const preset = this.gui
      .add(this.model, 'preset', presetOptions)
      .name('Preset')
      .onChange((id: string) => {
        if (id) events.onPreset(id);
      });
    preset.domElement.dataset.control = 'preset';
    this.model.share = () => events.onShare();
    this.model.resetPoints = () => events.onResetPoints();
    this.model.resetView = () => events.onResetView();
    this.gui.add(this.model, 'share').name('Share link');
    this.gui.add(this.model, 'resetPoints').name('Reset control points');
    this.gui.add(this.model, 'resetView').name('Reset view');
    for (const [c, id] of [
      [this.familyController, 'family'],
      [this.degreeController, 'degree'],
      [this.samplesController, 'samples'],
    ] as const) {
      c.domElement.dataset.control = id;
    }
  }

  /** Shows `s` in the panel; rebuilds the parameter sliders when family or degree changed. */
  sync(s: ViewState): void {
    const family = this.registry.familyOrDefault(s.family);
    this.model.family = s.family;
    this.model.degree = s.degree;
    this.model.samples = s.samples;
    this.familyController.updateDisplay();
    this.degreeController.min(family.minDegree).max(family.maxDegree).updateDisplay();
    this.degreeController.show(family.minDegree !== family.maxDegree);
    this.samplesController.updateDisplay();
    const key = `${s.family}/${s.degree}`;
    if (key !== this.configKey) {
      this.configKey = key;
      for (const c of this.paramControllers) c.destroy();
      this.paramControllers = this.registry.params(family, s.degree).map((spec, i) => {
        const k = `p${i}`;
        this.model[k] = s.params[i] ?? spec.default;
        const c = this.params
          .add(this.model, k, spec.hardMin, spec.hardMax, 0.01)
          .name(`${spec.label}  [${spec.min}, ${spec.max}]`)
          .onChange((v: number) => this.events.onParam(i, v, false))
          .onFinishChange((v: number) => this.events.onParam(i, v, true));
        c.domElement.dataset.control = spec.key;
        c.domElement.title = `${spec.label}: non-negative basis for ${spec.min} ≤ ${spec.label} ≤ ${spec.max}; allowed ${spec.hardMin} … ${spec.hardMax}`;
        return c;
      });
    }
    this.paramControllers.forEach((c, i) => {
      this.model[`p${i}`] = s.params[i] ?? 0;
      c.updateDisplay();
    });
    this.model.preset = '';
  }

  /** Marks the sliders whose values are outside the non-negativity range. */
  markWarnings(mask: number): void {
    this.paramControllers.forEach((c, i) => c.domElement.classList.toggle('beyond-range', ((mask >> i) & 1) === 1));
  }
}
