// Alarms latch on the server: one stays in status.alarms, active or not, until someone
// acknowledges it. The page lists them with an Acknowledge button each (and "ack all"), and
// shows their count in the top bar so one is never missed while scrolled away.
import { el, byId } from './dom.js';
import { clock, fixed } from './format.js';
import { acknowledgeAlarm, acknowledgeAll } from './api.js';
import { token } from './token.js';

const pending = new Set(); // ids acknowledged by this page, until the server drops them
let lastError = '';

export function initAlarms(refresh) {
  byId('ack-all').addEventListener('click', async () => {
    const answer = await acknowledgeAll();
    lastError = answer.ok ? '' : `ack all: ${answer.body.error || answer.status}`;
    refresh();
  });
}

export function renderAlarms(store, refresh) {
  const alarms = store.status?.alarms || [];
  const list = byId('alarms');
  const canAck = !!token() && store.hello.commanding !== false;
  for (const id of pending) if (!alarms.some((a) => a.id === id && !a.acknowledged)) pending.delete(id);
  const signature = JSON.stringify([alarms.map((a) => [a.id, a.level, a.active, a.acknowledged, pending.has(a.id)]), canAck, lastError]);
  if (list.dataset.signature !== signature) {
    list.dataset.signature = signature;
    list.replaceChildren(...alarms.map((a) => el('li', {
      class: `alarm ${a.level}`,
      dataset: { alarmId: String(a.id), channel: a.channel, level: a.level, active: String(!!a.active), acknowledged: String(!!a.acknowledged) },
    },
    el('span', { class: 'alarm-level' }, a.level.toUpperCase()), ' ',
    el('span', { class: 'alarm-channel' }, a.channel), ` = ${fixed(a.value, 3)} at ${clock(a.raised_t)} `,
    el('span', { class: 'alarm-active' }, a.active ? '(active)' : '(back in limits)'), ' ',
    el('button', {
      type: 'button', 'data-ack': String(a.id), disabled: !canAck || pending.has(a.id) || a.acknowledged,
      onclick: async () => {
        pending.add(a.id);
        const answer = await acknowledgeAlarm(a.id);
        if (!answer.ok) { pending.delete(a.id); lastError = `ack ${a.id}: ${answer.body.error || answer.status}`; } else lastError = '';
        refresh();
      },
    }, pending.has(a.id) ? 'acknowledging…' : 'Acknowledge'))));
    if (lastError) list.append(el('li', { class: 'error' }, lastError));
  }
  const open = alarms.filter((a) => !a.acknowledged);
  list.dataset.count = String(open.length);
  byId('ack-all').disabled = !canAck || open.length === 0;
  const banner = byId('alarm-banner');
  banner.hidden = open.length === 0;
  banner.dataset.level = open.some((a) => a.level === 'red') ? 'red' : 'yellow';
  banner.textContent = `${open.length} alarm${open.length === 1 ? '' : 's'}`;
}
