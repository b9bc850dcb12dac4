// The event log: every event the server forwards, newest first, filtered by a minimum severity
// and a text search (over process, component, key and text). Kept bounded.
import { el, byId } from './dom.js';
import { clock, SEVERITIES, severityLevel } from './format.js';

const KEEP = 2000;
const SHOWN = 300;
const events = [];
let dirty = true;

export function initEventLog() {
  byId('event-severity').addEventListener('change', () => { dirty = true; renderEventLog(); });
  byId('event-search').addEventListener('input', () => { dirty = true; renderEventLog(); });
}

export function addEvent(event) {
  events.push({ ...event, level: severityLevel(event.severity) });
  if (events.length > KEEP * 1.1) events.splice(0, events.length - KEEP);
  dirty = true;
}

export function renderEventLog() {
  if (!dirty) return;
  dirty = false;
  const minimum = Number(byId('event-severity').value);
  const needle = byId('event-search').value.trim().toLowerCase();
  const matches = [];
  for (let i = events.length - 1; i >= 0 && matches.length < SHOWN; i--) {
    const e = events[i];
    if (e.level < minimum) continue;
    if (needle && !`${e.process} ${e.component} ${e.key} ${e.text}`.toLowerCase().includes(needle)) continue;
    matches.push(e);
  }
  byId('event-log').tBodies[0].replaceChildren(...matches.map((e) => el('tr', { class: `severity-${SEVERITIES[e.level] || e.level}`, dataset: { severity: SEVERITIES[e.level] || String(e.level) } },
    el('td', {}, clock(e.t)), el('td', {}, SEVERITIES[e.level] || e.severity), el('td', {}, e.process ?? ''),
    el('td', {}, e.component ?? ''), el('td', {}, e.key ?? ''), el('td', {}, e.text ?? ''), el('td', {}, e.count ?? 1))));
  byId('event-count').textContent = `${matches.length} shown of ${events.length}`;
}
