// Every process, task, DDS link and telemetry topic as the last status message has them. A row the
// server calls stale is greyed with its age; a lost process says lost. If status messages stop
// coming, every row turns stale: the page never shows an old verdict as a live one.
import { el, byId, setRows } from './dom.js';
import { age, fixed } from './format.js';
import { statusAge, STATUS_STALE_S } from './freshness.js';
import { lostInstances } from './process_instances.js';

// Heartbeats come at 4 Hz: three missed ones and the process is late (it is lost at 1.5 s).
const HEARTBEAT_LATE_S = 0.75;

function processState(p, statusOld) {
  if (p.lost) return 'lost';
  if (statusOld || p.heartbeat_age_s > HEARTBEAT_LATE_S) return 'stale';
  return 'live';
}

const rowState = (stale, statusOld) => (stale || statusOld ? 'stale' : 'live');

export function renderHealth(store) {
  const status = store.status;
  const sinceStatus = statusAge(store);
  const statusOld = sinceStatus > STATUS_STALE_S;
  const header = byId('status-age');
  header.dataset.state = status ? (statusOld ? 'stale' : 'live') : 'none';
  header.textContent = status ? (statusOld ? `STALE: no status for ${age(sinceStatus)}` : '') : 'waiting for status';
  if (!status) return;
  // the status's ages were true when it was sent: add the time since, so a frozen status ages on
  const since = (seconds) => (Number.isFinite(seconds) ? seconds + sinceStatus : seconds);

  const replaced = lostInstances(status).map((l) => el('tr', { dataset: { process: l.name, state: 'lost', pid: String(l.pid) }, 'data-testid': `process-${l.name}-lost` },
    el('td', {}, l.name, el('span', { class: 'pid' }, ` ${l.pid}`)),
    el('td', { class: 'state' }, 'LOST'),
    el('td', { colspan: 5 }, `restarted as pid ${l.replacedBy} ${age(l.ago_s)} ago (it had run ${age(l.uptime_s)})`)));
  setRows(byId('processes').tBodies[0], [...(status.processes || []).map((p) => {
    if (p.ended) {
      return el('tr', { dataset: { process: p.name, state: 'lost', pid: String(p.pid), ended: 'true' }, 'data-testid': `process-${p.name}-ended` },
        el('td', {}, p.name, el('span', { class: 'pid' }, ` ${p.pid ?? ''}`)),
        el('td', { class: 'state' }, 'LOST'),
        el('td', {}, age(since(p.heartbeat_age_s))),
        el('td', { colspan: 4 }, `ended: a new ${p.name} replaced it (it had run ${age(p.uptime_s)})`));
    }
    const state = processState(p, statusOld);
    return el('tr', { dataset: { process: p.name, state }, 'data-testid': `process-${p.name}` },
      el('td', {}, p.name, el('span', { class: 'pid' }, ` ${p.pid ?? ''}`)),
      el('td', { class: 'state' }, state === 'lost' ? 'LOST' : state === 'stale' ? 'STALE' : 'live'),
      el('td', {}, age(since(p.heartbeat_age_s))),
      el('td', {}, p.realtime ? 'yes' : 'no'),
      el('td', { class: p.restarts ? 'warn' : '' }, p.restarts ?? 0),
      el('td', {}, age(since(p.uptime_s))),
      el('td', { class: p.fault || p.safe ? 'warn' : '' }, `${p.fault ?? 0}/${p.safe ?? 0}`));
  }), ...replaced]);

  setRows(byId('tasks').tBodies[0], (status.tasks || []).map((t) => {
    const state = rowState(t.stale, statusOld);
    return el('tr', { dataset: { task: `${t.process}/${t.task}`, state } },
      el('td', {}, `${t.process}/${t.task}`),
      el('td', {}, `${fixed(t.rate_hz, 0)} Hz`),
      el('td', {}, `${fixed(t.lateness_p99_us, 1)} µs`),
      el('td', {}, `${fixed(t.exec_p99_us, 1)} µs`),
      el('td', { class: t.slips ? 'warn' : '' }, t.slips ?? 0),
      el('td', { class: 'age' }, age(since(t.age_s))));
  }));

  // ~50 links in a deployment: by default only those losing samples or stale, and a count of the rest
  const links = status.links || [];
  const troubled = (l) => l.lost > 0 || l.stale || statusOld;
  const showAll = byId('links-all').checked;
  const problems = links.filter(troubled).length;
  byId('links-summary').textContent = `${links.length} links, ${problems} losing samples or stale${showAll || problems ? '' : ': all fine'}`;
  const shownLinks = links.filter((l) => showAll || troubled(l));
  byId('links').tHead.hidden = shownLinks.length === 0;
  setRows(byId('links').tBodies[0], shownLinks.map((l) => {
    const state = rowState(l.stale, statusOld);
    return el('tr', { dataset: { link: `${l.process}/${l.topic}/${l.direction}`, state } },
      el('td', {}, l.process), el('td', {}, l.topic), el('td', {}, l.direction),
      el('td', {}, l.samples ?? '—'),
      el('td', { class: l.lost ? 'warn' : '' }, l.lost ?? 0),
      el('td', { class: 'age' }, age(since(l.age_s))));
  }));

  setRows(byId('topics').tBodies[0], (status.topics || []).map((t) => {
    const state = rowState(t.stale, statusOld);
    return el('tr', { dataset: { topicRow: t.topic, state } },
      el('td', {}, t.topic), el('td', {}, `${fixed(t.rate_hz, 1)} Hz`), el('td', {}, t.count ?? '—'),
      el('td', { class: 'age' }, age(since(t.age_s))));
  }));
}
