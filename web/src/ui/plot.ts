/**
 * Small line plots on a 2D canvas: the basis functions over t ∈ [0, 1] with their sum, and
 * the curvature κ(t). Reads the wasm output views directly; draws into a reused canvas.
 */
import { m4 } from './decimate';

export interface PlotSeries {
  /** Values: `count` samples starting at `offset` in `data`. */
  data: ArrayLike<number>;
  /** Mutable so that a caller can keep one series object and point it at a fresh view. */
  offset: number;
  count: number;
  /** Optional x values (same offset and count); without them x runs uniformly over [0, 1]. */
  x?: ArrayLike<number> | undefined;
  color: string;
  label: string;
  dashed?: boolean;
  width?: number;
}

export interface PlotOptions {
  title: string;
  /** Fixed y range; when absent the range fits the data (always including 0). */
  yRange?: [number, number];
  /** Horizontal reference lines (e.g. 0 and 1 for a basis). */
  refs?: number[];
  /** Values the automatic y range always includes. */
  include?: number[];
  /** Label of the x axis (default t). */
  xLabel?: string;
}

export class LinePlot {
  readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private readonly legendEl: HTMLElement;
  private legendOf: readonly PlotSeries[] | undefined;

  constructor(parent: HTMLElement, ariaLabel: string) {
    const figure = document.createElement('figure');
    figure.className = 'plot-figure';
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'plot';
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', ariaLabel);
    this.legendEl = document.createElement('figcaption');
    this.legendEl.className = 'plot-legend';
    figure.append(this.canvas, this.legendEl);
    parent.appendChild(figure);
    const ctx = this.canvas.getContext('2d');
    if (!ctx) throw new Error('2D canvas is not available');
    this.ctx = ctx;
    // The canvas's CSS size, kept by a ResizeObserver: reading clientWidth in `draw` would
    // force a synchronous layout after every DOM change of an update (measured: 40 % of an S³
    // slider update). A size change redraws the last plot.
    if (typeof ResizeObserver !== 'undefined') {
      this.observer = new ResizeObserver((entries) => {
        const r = entries[entries.length - 1]!.contentRect;
        if (r.width === this.cssWidth && r.height === this.cssHeight) return;
        this.cssWidth = r.width;
        this.cssHeight = r.height;
        if (this.lastDrawn) this.draw(this.lastDrawn.series, this.lastDrawn.opts);
      });
      this.observer.observe(this.canvas);
    }
  }

  private observer: ResizeObserver | undefined;

  /** Stops following the canvas's size (the figure is being destroyed). */
  dispose(): void {
    this.observer?.disconnect();
    this.observer = undefined;
    this.lastDrawn = undefined;
  }

  /** CSS size of the canvas (px); negative until the ResizeObserver first reports. */
  private cssWidth = -1;
  private cssHeight = -1;

  /** The last drawn series and options (for the SVG export). */
  lastDrawn: { series: readonly PlotSeries[]; opts: PlotOptions } | undefined;

  draw(series: readonly PlotSeries[], opts: PlotOptions): void {
    this.lastDrawn = { series, opts };
    const { canvas, ctx } = this;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round((this.cssWidth >= 0 ? this.cssWidth : canvas.clientWidth) * dpr));
    const h = Math.max(1, Math.round((this.cssHeight >= 0 ? this.cssHeight : canvas.clientHeight) * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const cw = w / dpr;
    const ch = h / dpr;
    ctx.clearRect(0, 0, cw, ch);

    let [y0, y1] = opts.yRange ?? [Infinity, -Infinity];
    if (!opts.yRange) {
      for (const s of series) {
        for (let j = 0; j < s.count; j++) {
          const v = s.data[s.offset + j]!;
          if (v < y0) y0 = v;
          if (v > y1) y1 = v;
        }
      }
      for (const v of opts.include ?? [0]) {
        y0 = Math.min(v, y0);
        y1 = Math.max(v, y1);
      }
      y1 = Math.max(y1, y0 + 1e-9);
      const pad = 0.06 * (y1 - y0);
      y1 += pad;
      if (y0 < 0) y0 -= pad;
    }
    const left = 34;
    const right = 8;
    const top = 18;
    const bottom = 18;
    let xMax = 0;
    for (const s of series) if (s.x && s.count > 0) xMax = Math.max(xMax, s.x[s.offset + s.count - 1]!);
    const xScale = xMax > 0 ? 1 / xMax : 1;
    const X = (t: number): number => left + t * (cw - left - right);
    const Y = (v: number): number => top + (1 - (v - y0) / (y1 - y0)) * (ch - top - bottom);

    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#374151';
    ctx.fillText(opts.title, left, 12);
    ctx.strokeStyle = '#d1d5db';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.rect(X(0), Y(y1), X(1) - X(0), Y(y0) - Y(y1));
    ctx.stroke();
    ctx.fillStyle = '#6b7280';
    for (const r of new Set([...(opts.refs ?? []), y0 < 0 ? 0 : y0])) {
      if (r < y0 || r > y1) continue;
      ctx.strokeStyle = '#9ca3af';
      ctx.setLineDash([2, 3]);
      ctx.beginPath();
      ctx.moveTo(X(0), Y(r));
      ctx.lineTo(X(1), Y(r));
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillText(formatTick(r), 2, Y(r) + 4);
    }
    ctx.fillText('0', X(0) - 3, ch - 4);
    ctx.fillText(opts.xLabel ?? 't', (X(0) + X(1)) / 2, ch - 4);
    const xEnd = xMax > 0 ? formatTick(xMax) : '1';
    ctx.fillText(xEnd, X(1) - ctx.measureText(xEnd).width, ch - 4);

    for (const s of series) {
      if (s.count < 2) continue;
      ctx.strokeStyle = s.color;
      ctx.lineWidth = s.width ?? 1.6;
      ctx.setLineDash(s.dashed ? [5, 4] : []);
      ctx.beginPath();
      const xs = s.x;
      const at = (j: number): number => X(xs ? xs[s.offset + j]! * xScale : j / (s.count - 1));
      const val = (j: number): number => Y(s.data[s.offset + j]!);
      let started = false;
      const to = (x: number, y: number): void => {
        if (started) ctx.lineTo(x, y);
        else ctx.moveTo(x, y);
        started = true;
      };
      if (s.count > 4 * (cw - left - right) * dpr) {
        // More points than pixels (a spline's thousands of samples): draw the M4 envelope,
        // the same pixels with at most four points per device-pixel column.
        m4(s.count, (j) => at(j) * dpr, val, (x, y) => to(x / dpr, y));
      } else {
        for (let j = 0; j < s.count; j++) to(at(j), val(j));
      }
      ctx.stroke();
    }
    ctx.setLineDash([]);
    this.legend(series);
  }

  /** Legend entries as DOM text (rebuilt only when the labels or colours change). */
  private legend(series: readonly PlotSeries[]): void {
    // Callers keep one series array per configuration: a new array means new labels.
    if (series === this.legendOf) return;
    this.legendOf = series;
    this.legendEl.replaceChildren(
      ...series.map((s) => {
        const item = document.createElement('span');
        item.className = 'legend-item';
        const swatch = document.createElement('span');
        swatch.className = s.dashed ? 'swatch dashed' : 'swatch';
        swatch.style.borderColor = s.color;
        item.append(swatch, document.createTextNode(s.label));
        return item;
      }),
    );
  }
}

const esc = (t: string): string => t.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The last drawn plot as a standalone SVG document (vector, for papers and slides). */
export function plotToSvg(plot: LinePlot, width = 480, height = 240): string {
  const last = plot.lastDrawn;
  const series = last?.series ?? [];
  const opts = last?.opts ?? { title: '' };
  let y0 = Infinity;
  let y1 = -Infinity;
  let xMax = 0;
  for (const s of series) {
    for (let j = 0; j < s.count; j++) {
      const v = s.data[s.offset + j]!;
      y0 = Math.min(y0, v);
      y1 = Math.max(y1, v);
    }
    if (s.x && s.count) xMax = Math.max(xMax, s.x[s.offset + s.count - 1]!);
  }
  for (const v of opts.include ?? [0]) {
    y0 = Math.min(y0, v);
    y1 = Math.max(y1, v);
  }
  if (opts.yRange) [y0, y1] = opts.yRange;
  if (!(y1 > y0)) y1 = y0 + 1;
  const L = 44, R = 10, T = 24, B = 28;
  const X = (u: number): number => L + u * (width - L - R);
  const Y = (v: number): number => T + (1 - (v - y0) / (y1 - y0)) * (height - T - B);
  const parts: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="sans-serif" font-size="11">`,
    `<rect width="100%" height="100%" fill="#fff"/>`,
    `<text x="${L}" y="14">${esc(opts.title)}</text>`,
    `<rect x="${L}" y="${T}" width="${width - L - R}" height="${height - T - B}" fill="none" stroke="#d1d5db"/>`,
  ];
  for (const r of opts.refs ?? []) {
    if (r < y0 || r > y1) continue;
    parts.push(`<line x1="${X(0)}" x2="${X(1)}" y1="${Y(r).toFixed(2)}" y2="${Y(r).toFixed(2)}" stroke="#9ca3af" stroke-dasharray="2 3"/>`);
    parts.push(`<text x="4" y="${(Y(r) + 4).toFixed(2)}">${esc(formatTick(r))}</text>`);
  }
  parts.push(`<text x="${(X(0) + X(1)) / 2}" y="${height - 6}">${esc(opts.xLabel ?? 't')}</text>`);
  for (const s of series) {
    const pts: string[] = [];
    for (let j = 0; j < s.count; j++) {
      const u = s.x && xMax > 0 ? s.x[s.offset + j]! / xMax : j / Math.max(1, s.count - 1);
      pts.push(`${X(u).toFixed(2)},${Y(s.data[s.offset + j]!).toFixed(2)}`);
    }
    parts.push(`<polyline fill="none" stroke="${esc(s.color)}" stroke-width="${s.width ?? 1.6}"${s.dashed ? ' stroke-dasharray="5 4"' : ''} points="${pts.join(' ')}"><title>${esc(s.label)}</title></polyline>`);
  }
  let lx = L;
  for (const s of series) {
    parts.push(`<line x1="${lx}" x2="${lx + 14}" y1="${height - 16}" y2="${height - 16}" stroke="${esc(s.color)}" stroke-width="3"/><text x="${lx + 17}" y="${height - 12}">${esc(s.label)}</text>`);
    lx += 30 + 7 * s.label.length;
  }
  parts.push('</svg>');
  return parts.join('\n');
}

function formatTick(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 100 || a < 0.01 ? v.toExponential(0) : String(Number(v.toPrecision(2)));
}
