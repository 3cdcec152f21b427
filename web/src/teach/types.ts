/**
 * How a section of the teaching page is declared: its thesis number, its title and a list of
 * blocks — prose (keys into the per-language tables, web/src/i18n/teach.*.ts, whose text may
 * hold inline TeX between `$…$` and `**bold**`), display formulas (TeX, the same in every
 * language), errata (what the thesis prints, the corrected formula, and why), notes, and
 * figures. A figure is the app's own viewer component mounted with one or more preset
 * states ("choices", switched by buttons above it) and a reduced set of controls.
 */
import type { ViewState } from '../state/schema';
import type { PresetState } from '../presets';
import type { TeachKey } from '../i18n/teach';

export type Block =
  /** A paragraph. */
  | { kind: 'p'; key: TeachKey }
  /** A sub-heading. */
  | { kind: 'h3'; key: TeachKey; id?: string }
  /** A display formula; `tag` is the thesis's equation number, e.g. '2-6'. */
  | { kind: 'math'; tex: string; tag?: string }
  /** A bulleted list of paragraphs. */
  | { kind: 'list'; keys: TeachKey[] }
  /** A remark set apart from the text (not an erratum). */
  | { kind: 'note'; key: TeachKey }
  /**
   * An erratum: where the thesis is wrong (or its printed text cannot be right), what it
   * prints (TeX, optional when the printed text is unreadable), the corrected formula, and why.
   */
  | { kind: 'erratum'; id: string; title: TeachKey; printed?: string; corrected: string; why: TeachKey }
  | { kind: 'figure'; figure: FigureSpec };

/** One state of an R³ figure. */
export interface R3Choice {
  id: string;
  label: TeachKey;
  preset: PresetState;
  /** Fields to set after the preset is applied (e.g. `allAtOnce: false`). */
  tweak?: Partial<Pick<ViewState, 'allAtOnce' | 'samples' | 'segmentSel' | 'jointSel'>>;
}

export interface R3FigureSpec {
  space: 'r3';
  /** DOM id of the figure (also the key of the test hook). */
  id: string;
  caption: TeachKey;
  /** The figure's states; the first one is shown at first, buttons switch when there are several. */
  choices: R3Choice[];
  /** data-control ids of the controls to show (see Panel.configure). */
  controls: string[];
  plots: ('basis' | 'curvature' | 'torsion')[];
}

/** One state of an S³ figure: a preset of web/src/presets_s3.ts by id. */
export interface S3Choice {
  id: string;
  label: TeachKey;
  /** The id of an S³ preset (`buildS3Presets`). */
  preset: string;
  /** Another projection than the preset's. */
  projection?: 'stereo-neg' | 'stereo-pos' | 'w0';
}

export interface S3FigureSpec {
  space: 's3';
  id: string;
  caption: TeachKey;
  choices: S3Choice[];
  controls: string[];
  plots: 'omega'[];
  /** Show the orientation view (a rigid body turned by q(t)). */
  body: boolean;
}

export type FigureSpec = R3FigureSpec | S3FigureSpec;

export interface SectionSpec {
  /** DOM id (anchor), e.g. 's1-1'. */
  id: string;
  /** The thesis's section number, e.g. '1.1'. */
  number: string;
  title: TeachKey;
  blocks: Block[];
}
