/** Setup of the unit project: the link-notice tables, which a page loads when it has a notice to show (i18n/index.ts `loadLinkTables`). */
import { loadLinkTables } from '../../web/src/i18n';

await loadLinkTables();
