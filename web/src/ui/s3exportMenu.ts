/**
 * The S³ panel's export menu (a closed folder): save and open the JSON state, the CSV of the
 * samples, PNG of either view, SVG of the |ω| plot, the .glb scene, and Embed (shown only
 * when the page offers it). Each button carries the data-control id `export-<kind>`.
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { t, type UiKey } from '../i18n';
import type { S3ExportKind } from '../figure/s3io';
import type { S3PanelEvents } from './s3panelEvents';

const ACTIONS: [S3ExportKind, UiKey][] = [
  ['json', 'panel.saveJson'],
  ['open', 'panel.openJson'],
  ['csv', 's3.panel.exportCsv'],
  ['png', 's3.panel.exportPng'],
  ['png-body', 's3.panel.exportPngBody'],
  ['svg', 's3.panel.exportSvg'],
  ['glb', 's3.panel.exportGlb'],
];

/** Adds the menu to `gui` (its buttons' actions in `model`); returns the Embed button. */
export function addS3ExportMenu(gui: GUI, model: Record<string, unknown>, events: Pick<S3PanelEvents, 'onExport' | 'onEmbed'>): Controller {
  const io = gui.addFolder(t('panel.io'));
  const tag = (c: Controller, id: string): Controller => {
    c.domElement.dataset.control = id;
    return c;
  };
  for (const [kind, label] of ACTIONS) {
    const key = `export-${kind}`;
    model[key] = () => events.onExport(kind);
    tag(io.add(model, key).name(t(label)), key);
  }
  model.embed = () => events.onEmbed();
  const embed = tag(io.add(model, 'embed').name(t('panel.embed')), 'export-embed');
  io.close();
  return embed;
}
