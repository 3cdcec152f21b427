/**
 * Drawing coalesced to the next animation frame. An update (a slider step, a drag) computes
 * its data at once and calls `schedule()`; however many updates come within one frame, the
 * drawing runs once, with the latest data, just before the frame is painted — the way the
 * three.js views render. `flush()` draws now if a drawing is pending (exports, tests).
 */
export class FrameTask {
  private pending = 0;

  constructor(private readonly run: () => void) {}

  /** Runs the task before the next frame (once, however often this is called). */
  schedule(): void {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.run();
    });
  }

  /** Drops a pending run (the owner is being destroyed). */
  cancel(): void {
    if (this.pending) cancelAnimationFrame(this.pending);
    this.pending = 0;
  }

  /** Runs the task now if it is pending. */
  flush(): void {
    if (!this.pending) return;
    cancelAnimationFrame(this.pending);
    this.pending = 0;
    this.run();
  }
}
