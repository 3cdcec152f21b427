/** The R³ figure under the Figure contract (figure/contract.ts). */
import type { ViewState } from '../state/schema';
import { Figure, type FigureOptions } from './contract';
import { mountR3Figure, type R3Figure, type R3FigureOptions } from './r3figure';

export type R3FigureHandle = Figure<ViewState, R3Figure>;

/** Mounts an R³ figure into `host` (options as `mountR3Figure`'s; `onChange` is also the `change` event). */
export function mountR3(host: HTMLElement, options: R3FigureOptions & Pick<FigureOptions<ViewState>, 'keys'>): Promise<R3FigureHandle> {
  return Figure.create<ViewState, R3Figure>(
    'r3',
    host,
    (from, report, history) =>
      mountR3Figure(host, {
        ...options,
        ...(from ? { initial: from.state, notices: [], frameCamera: from.frameCamera } : {}),
        onChange: report,
        history,
      }),
    { onChange: options.onChange, keys: options.keys },
  );
}
