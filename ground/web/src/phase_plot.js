// The scan in phase space: az rate against az about the scan centre, the last couple of minutes
// as a trail. A sine scan traces an ellipse; a lag or an overshoot at the turn-arounds shows as
// a distorted one. Drawn on a plain canvas: uPlot's strength is time series, this is an x-y trail.
import { el } from './dom.js';
import { lowerBound } from './decimate.js';
import { topicFreshness } from './freshness.js';

const wrap180 = (deg) => ((((deg + 180) % 360) + 360) % 360) - 180;

export class PhasePlot {
  constructor(container, definition, store) {
    this.definition = definition;
    this.store = store;
    this.canvas = el('canvas', { width: 420, height: 300 });
    this.legend = el('div', { class: 'phase-legend' });
    this.root = el('figure', { id: definition.id, class: 'plot phase', 'data-testid': definition.id, dataset: { points: '0', state: 'none' } },
      el('figcaption', {}, definition.title), this.canvas, this.legend);
    container.append(this.root);
  }

  trails() {
    const centre = this.store.value(this.definition.centre.topic, this.definition.centre.member);
    const out = [];
    for (const source of this.definition.sources) {
      const h = this.store.history.get(source.topic);
      const az = h?.column(source.az);
      const rate = h?.column(source.rate);
      if (!az || !rate || h.t.length === 0) continue;
      const from = lowerBound(h.t, h.t[h.t.length - 1] - this.definition.seconds);
      const reference = Number.isFinite(centre) ? centre : az[h.t.length - 1];
      const points = [];
      for (let i = from; i < h.t.length; i++) points.push([wrap180(az[i] - reference), rate[i]]);
      out.push({ source, points, state: topicFreshness(this.store, source.topic).state });
    }
    return out;
  }

  draw() {
    const trails = this.trails();
    const ctx = this.canvas.getContext('2d');
    const { width, height } = this.canvas;
    ctx.clearRect(0, 0, width, height);
    const all = trails.flatMap((t) => t.points);
    this.root.dataset.points = String(all.length);
    this.root.dataset.state = trails.some((t) => t.state === 'live') ? 'live' : trails.length ? 'stale' : 'none';
    this.legend.replaceChildren(...trails.map((t) => el('span', { style: `color:${t.source.color}` }, `● ${t.source.label}${t.state === 'stale' ? ' (stale)' : ''} `)));
    if (all.length === 0) return;
    const xMax = Math.max(1e-3, ...all.map((p) => Math.abs(p[0]))) * 1.1;
    const yMax = Math.max(1e-3, ...all.map((p) => Math.abs(p[1]))) * 1.1;
    const px = (x) => width / 2 + (x / xMax) * (width / 2 - 30);
    const py = (y) => height / 2 - (y / yMax) * (height / 2 - 20);
    ctx.strokeStyle = '#2a2e42';
    ctx.beginPath();
    ctx.moveTo(px(-xMax), py(0)); ctx.lineTo(px(xMax), py(0));
    ctx.moveTo(px(0), py(-yMax)); ctx.lineTo(px(0), py(yMax));
    ctx.stroke();
    ctx.fillStyle = '#a9b1d6';
    ctx.font = '11px sans-serif';
    ctx.fillText(`az − centre (±${xMax.toFixed(1)}°)`, width - 150, height / 2 - 6);
    ctx.fillText(`az rate (±${yMax.toFixed(2)} °/s)`, width / 2 + 6, 12);
    for (const trail of trails) {
      ctx.strokeStyle = trail.source.color;
      ctx.globalAlpha = trail.state === 'stale' ? 0.35 : 1;
      ctx.beginPath();
      trail.points.forEach(([x, y], i) => (i ? ctx.lineTo(px(x), py(y)) : ctx.moveTo(px(x), py(y))));
      ctx.stroke();
      const [lx, ly] = trail.points[trail.points.length - 1];
      ctx.fillStyle = trail.source.color;
      ctx.fillRect(px(lx) - 3, py(ly) - 3, 6, 6);
    }
    ctx.globalAlpha = 1;
  }
}
