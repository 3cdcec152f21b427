/**
 * The panel's Undo and Redo buttons (figure/history.ts), first in the panel, each enabled only
 * when there is a step to undo or redo. Their data-control ids are `undo` and `redo`.
 */
import type GUI from 'lil-gui';
import { t } from '../i18n';

export interface UndoButtons {
  show(canUndo: boolean, canRedo: boolean): void;
}

export function addUndoButtons(gui: GUI, actions: { undo(): void; redo(): void }): UndoButtons {
  const model = { undo: () => actions.undo(), redo: () => actions.redo() };
  const undo = gui.add(model, 'undo').name(t('panel.undo'));
  const redo = gui.add(model, 'redo').name(t('panel.redo'));
  undo.domElement.dataset.control = 'undo';
  redo.domElement.dataset.control = 'redo';
  // First in the panel, above the family / kind.
  const list = undo.domElement.parentElement;
  list?.prepend(undo.domElement, redo.domElement);
  undo.disable();
  redo.disable();
  return {
    show(canUndo, canRedo) {
      undo.disable(!canUndo);
      redo.disable(!canRedo);
    },
  };
}
