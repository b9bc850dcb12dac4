// Every channel with a limit: its value and level (ok / yellow / red / stale) from status.channels,
// its bounds from hello.limits.
import { el, byId, setRows } from './dom.js';
import { fixed, age } from './format.js';
import { statusAge, STATUS_STALE_S } from './freshness.js';

const bounds = (low, high) => `${low ?? '−∞'} … ${high ?? '∞'}`;

export function renderLimits(store) {
  const channels = new Map((store.status?.channels || []).map((c) => [c.channel, c]));
  const statusOld = statusAge(store) > STATUS_STALE_S;
  const rows = (store.hello.limits || []).map((limit) => {
    const c = channels.get(limit.channel);
    const level = !c ? 'none' : statusOld ? 'stale' : c.stale ? 'stale' : c.level;
    return el('tr', { dataset: { channel: limit.channel, level } },
      el('td', { class: 'channel' }, limit.channel),
      el('td', {}, c ? `${fixed(c.value, 3)} ${limit.unit || ''}` : '—', level === 'stale' && c ? el('span', { class: 'age' }, ` ${age(c.age_s + statusAge(store))}`) : null),
      el('td', { class: 'level' }, level),
      el('td', {}, bounds(limit.yellow_low, limit.yellow_high)),
      el('td', {}, bounds(limit.red_low, limit.red_high)));
  });
  setRows(byId('limits').tBodies[0], rows);
}
