/**
 * A figure panel's export menu (a closed folder, shared by the R³ and the S³ panel): one
 * button per item, each with the data-control id `export-<kind>`, calling `run(kind)`.
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { t, type UiKey } from '../i18n';

/** Adds the menu to `gui` (its buttons' actions in `model`); returns the buttons in order. */
export function addExportMenu<K extends string>(gui: GUI, model: Record<string, unknown>, items: readonly (readonly [K, UiKey])[], run: (kind: K) => void): Controller[] {
  const io = gui.addFolder(t('panel.io'));
  const buttons = items.map(([kind, label]) => {
    const key = `export-${kind}`;
    model[key] = () => run(kind);
    const c = io.add(model, key).name(t(label));
    c.domElement.dataset.control = key;
    return c;
  });
  io.close();
  return buttons;
}
