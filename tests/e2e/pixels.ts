/** Pixel checks on PNG screenshots (decoded with the browser-independent `pngjs`). */
import { PNG } from 'pngjs';

export interface PixelStats {
  width: number;
  height: number;
  /** Pixels close to the curve colour #d62828. */
  curvePixels: number;
  /** Number of distinct colours (quantized to 4 bits per channel). */
  distinctColours: number;
}

export async function analyse(png: Buffer): Promise<PixelStats> {
  const img = PNG.sync.read(png);
  let curvePixels = 0;
  const colours = new Set<number>();
  for (let i = 0; i < img.data.length; i += 4) {
    const r = img.data[i]!;
    const g = img.data[i + 1]!;
    const b = img.data[i + 2]!;
    if (Math.abs(r - 0xd6) < 40 && Math.abs(g - 0x28) < 50 && Math.abs(b - 0x28) < 50) curvePixels++;
    colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
  }
  return { width: img.width, height: img.height, curvePixels, distinctColours: colours.size };
}

/** 'ok' when a view shows a drawn curve; otherwise what is wrong. */
export function pixelStats(s: PixelStats): string {
  if (s.curvePixels < 200) return `only ${s.curvePixels} curve pixels`;
  if (s.distinctColours < 10) return `only ${s.distinctColours} colours: blank view`;
  return 'ok';
}
