// The time range every time plot shows, shared so that the plots line up: either following the
// newest sample over a window, or a fixed range the operator zoomed into.
export class PlotView {
  constructor(windowSeconds = 120) {
    this.windowSeconds = windowSeconds;
    this.fixed = null; // {min, max} while zoomed
    this.listeners = [];
  }

  range(newest) {
    if (this.fixed) return [this.fixed.min, this.fixed.max];
    return [newest - this.windowSeconds, newest];
  }

  zoom(min, max) { this.fixed = { min, max }; this.changed(); }
  goLive() { this.fixed = null; this.changed(); }
  setWindow(seconds) { this.windowSeconds = seconds; this.fixed = null; this.changed(); }
  get live() { return this.fixed === null; }
  onChange(fn) { this.listeners.push(fn); }
  changed() { for (const fn of this.listeners) fn(this); }
}
