// The command log: the server's (every client's commands, as `command` messages) and this page's
// sends the server never logged (a refused token, an unreadable body, no answer).
import { el, byId } from './dom.js';
import { clock } from './format.js';

const KEEP = 500;
const entries = [];

function describeRequest(request) {
  if (!request || typeof request !== 'object') return String(request ?? '');
  return Object.entries(request).map(([k, v]) => `${k}=${v}`).join(' ');
}

// entry: {t, who, what: the request, answer: {status, reason, ...}, answered_t}
export function addServerEntry(entry) {
  const answer = entry.answer || entry;
  entries.push({
    t: entry.t ?? Date.now() / 1000,
    command: `${describeRequest(entry.what ?? entry.request)}${entry.who ? ` (${entry.who})` : ''}`,
    status: answer.status ?? '',
    reason: answer.reason ?? answer.error ?? '',
  });
  render();
}

export function addLocalEntry({ summary, status, text }) {
  entries.push({ t: Date.now() / 1000, command: `${summary} (this page)`, status, reason: text });
  render();
}

function render() {
  if (entries.length > KEEP) entries.splice(0, entries.length - KEEP);
  byId('command-log').tBodies[0].replaceChildren(...entries.slice().reverse().map((e) => el('tr', { dataset: { status: e.status } },
    el('td', {}, clock(e.t)), el('td', {}, e.command), el('td', { class: 'status' }, e.status), el('td', {}, e.reason))));
}
