// One uPlot chart of a topic's members against time. The page keeps every sample (topic_history)
// and hands uPlot only what the visible range needs, min/max-decimated to the chart's width.
// data-received counts every sample that reached the plot, data-drawn what the last draw showed.
import uPlot from 'uplot';
import { el } from './dom.js';
import { decimateMinMax } from './decimate.js';
import { topicFreshness } from './freshness.js';
import { age } from './format.js';

const utc = (ts) => uPlot.tzDate(new Date(ts * 1e3), 'Etc/UTC');

export class TimePlot {
  constructor(container, definition, store, view) {
    this.definition = definition;
    this.store = store;
    this.view = view;
    this.chart = null;
    this.members = [];
    this.root = el('figure', { id: definition.id, class: 'plot', 'data-testid': definition.id, dataset: { received: '0', drawn: '0', state: 'none' } });
    this.caption = el('figcaption', {}, definition.title, el('span', { class: 'plot-note' }, ` waiting for ${definition.topic}`));
    this.canvasHolder = el('div', { class: 'plot-canvas' });
    this.root.append(this.caption, this.canvasHolder);
    container.append(this.root);
    store.on('layout', (layout) => { if (layout.topic === definition.topic) this.build(layout); });
  }

  build(layout) {
    const present = this.definition.series.filter((s) => layout.numbers.includes(s.member));
    if (this.chart && present.map((s) => s.member).join() === this.members.join()) return;
    this.chart?.destroy();
    this.chart = null;
    this.members = present.map((s) => s.member);
    const note = this.caption.querySelector('.plot-note');
    if (present.length === 0) {
      note.textContent = ` (${this.definition.topic} has none of its members)`;
      return;
    }
    note.textContent = ` ${this.definition.topic} [${this.definition.unit}]`;
    const options = {
      width: Math.max(this.canvasHolder.clientWidth, 300),
      height: 170,
      tzDate: utc,
      legend: { live: true },
      cursor: { sync: { key: 'gondola-time' }, drag: { x: true, y: false, setScale: false } },
      scales: { x: { time: true } },
      axes: [{ stroke: '#a9b1d6', grid: { stroke: '#2a2e42' } }, { stroke: '#a9b1d6', grid: { stroke: '#2a2e42' }, size: 60 }],
      series: [{ label: 'UTC', value: (u, v) => (v == null ? '--' : new Date(v * 1000).toISOString().slice(11, 23)) }, ...present.map((s) => ({ label: s.label, stroke: s.color, width: 1.25, points: { show: false } }))],
      hooks: { setSelect: [(u) => this.zoomToSelection(u)] },
    };
    this.chart = new uPlot(options, [[], ...present.map(() => [])], this.canvasHolder);
    this.chart.over.addEventListener('dblclick', () => this.view.goLive());
    // cursor sync passes a selection on to every plot: only the one dragged in zooms
    this.chart.over.addEventListener('mousedown', () => { this.dragging = true; });
    new ResizeObserver(() => this.chart?.setSize({ width: Math.max(this.canvasHolder.clientWidth, 300), height: 170 })).observe(this.canvasHolder);
  }

  zoomToSelection(u) {
    if (!this.dragging) return;
    this.dragging = false;
    if (u.select.width < 3) return;
    const min = u.posToVal(u.select.left, 'x');
    const max = u.posToVal(u.select.left + u.select.width, 'x');
    u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
    this.view.zoom(min, max);
  }

  draw() {
    const history = this.store.history.get(this.definition.topic);
    const fresh = topicFreshness(this.store, this.definition.topic);
    this.root.dataset.state = fresh.state;
    this.caption.dataset.note = fresh.state === 'stale' ? `STALE ${age(fresh.age_s)}` : '';
    if (!history) return;
    this.root.dataset.received = String(history.received);
    if (!this.chart || history.t.length === 0) return;
    const [xMin, xMax] = this.view.range(history.t[history.t.length - 1]);
    const columns = this.members.map((m) => history.column(m));
    const data = decimateMinMax(history.t, columns, xMin, xMax, Math.max(50, Math.floor(this.chart.bbox.width / devicePixelRatio)));
    this.chart.batch(() => {
      this.chart.setData(data, false);
      this.chart.setScale('x', { min: xMin, max: xMax });
      this.chart.setScale('y', yRange(data));
    });
    this.root.dataset.drawn = String(data[0].length);
    this.root.dataset.lastT = data[0].length ? String(data[0][data[0].length - 1]) : '';
  }
}

function yRange(data) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let s = 1; s < data.length; s++) {
    for (const v of data[s]) {
      if (v === null || v === undefined || Number.isNaN(v)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  if (!Number.isFinite(lo)) return { min: -1, max: 1 };
  // a flat line still gets a readable axis (el holding at 40 deg, not 40 40 40)
  const pad = Math.max((hi - lo) * 0.08, Math.abs(hi) * 1e-3, 1e-6);
  return { min: lo - pad, max: hi + pad };
}
