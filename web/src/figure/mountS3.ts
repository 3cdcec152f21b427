/** The S³ figure under the Figure contract (figure/contract.ts). */
import type { S3State } from '../state/s3';
import { Figure, type FigureOptions } from './contract';
import { mountS3Figure, type S3Figure, type S3FigureOptions } from './s3figure';

export type S3FigureHandle = Figure<S3State, S3Figure>;

/** Mounts an S³ figure into `host` (options as `mountS3Figure`'s; `onChange` is also the `change` event). */
export function mountS3(host: HTMLElement, options: S3FigureOptions & Pick<FigureOptions<S3State>, 'keys'>): Promise<S3FigureHandle> {
  return Figure.create<S3State, S3Figure>(
    's3',
    host,
    (from, report, history) =>
      mountS3Figure(host, {
        ...options,
        ...(from ? { initial: from.state, notices: [], frameCamera: from.frameCamera } : {}),
        onChange: report,
        history,
      }),
    { onChange: options.onChange, keys: options.keys },
  );
}
