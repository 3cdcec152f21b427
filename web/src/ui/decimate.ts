/**
 * M4 decimation of a polyline for drawing: of the points that fall in one pixel column it
 * keeps the first, the lowest, the highest and the last (lowest and highest in the order they
 * come), which draws the same pixels as the whole polyline (Jugel et al., "M4: A
 * Visualization-Oriented Time Series Data Aggregation", VLDB 2014) with at most four points
 * per column. Non-finite values are skipped, as a canvas path skips them.
 */

/**
 * Calls `emit(x, y)` for the points to draw of the polyline (x(j), y(j)), j = 0..count−1, in
 * order; x in device pixels (non-decreasing), y in any unit. Returns the number of points
 * emitted.
 */
export function m4(count: number, x: (j: number) => number, y: (j: number) => number, emit: (x: number, y: number) => void): number {
  let emitted = 0;
  let col = NaN;
  let firstX = 0;
  let firstY = 0;
  let lastX = 0;
  let lastY = 0;
  let minY = 0;
  let minX = 0;
  let minJ = 0;
  let maxY = 0;
  let maxX = 0;
  let maxJ = 0;
  let n = 0;
  // Allocation-free: the plots call this for every series of every update.
  let prevX = NaN;
  let prevY = NaN;
  const out = (px: number, py: number): void => {
    if (px === prevX && py === prevY) return;
    emit(px, py);
    prevX = px;
    prevY = py;
    emitted++;
  };
  const flush = (): void => {
    if (n === 0) return;
    out(firstX, firstY);
    if (minJ <= maxJ) {
      out(minX, minY);
      out(maxX, maxY);
    } else {
      out(maxX, maxY);
      out(minX, minY);
    }
    out(lastX, lastY);
    n = 0;
  };
  for (let j = 0; j < count; j++) {
    const px = x(j);
    const py = y(j);
    if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
    const c = Math.floor(px);
    if (c !== col) {
      flush();
      col = c;
      firstX = minX = maxX = px;
      firstY = minY = maxY = py;
      minJ = maxJ = j;
    } else {
      if (py < minY) {
        minY = py;
        minX = px;
        minJ = j;
      }
      if (py > maxY) {
        maxY = py;
        maxX = px;
        maxJ = j;
      }
    }
    lastX = px;
    lastY = py;
    n++;
  }
  flush();
  return emitted;
}
