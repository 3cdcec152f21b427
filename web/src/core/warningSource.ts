/**
 * What the R³ and S³ samplers of the core answer about their warnings (parameters outside
 * their non-negativity range), and how a sampler turns them into text: by default the core's
 * own English messages; a page that speaks another language installs its own composer
 * (`web/src/i18n/warnings.ts`) with `setWarningText`. The core layer knows no language.
 */
export interface WarningSource {
  warningCount(): number;
  warnings(): string[];
  warningLabels(): string[];
  warningValues(): Float64Array;
}

export type WarningText = (s: WarningSource) => string[];

/** The core's English messages (none when there is no warning). */
export const englishWarnings: WarningText = (s) => (s.warningCount() === 0 ? [] : s.warnings());

const composers: { r3: WarningText; s3: WarningText } = { r3: englishWarnings, s3: englishWarnings };

/** Installs the composers of the page's language (the i18n layer does, see web/src/i18n/warnings.ts). */
export function setWarningText(r3: WarningText, s3: WarningText): void {
  composers.r3 = r3;
  composers.s3 = s3;
}

/** The text of an R³ sampler's warnings. */
export const r3WarningText = (s: WarningSource): string[] => composers.r3(s);
/** The text of an S³ sampler's warnings. */
export const s3WarningText = (s: WarningSource): string[] => composers.s3(s);
