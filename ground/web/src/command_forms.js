// The command forms, built from hello.commands: one form per entry, its fields prefilled with the
// current values where the telemetry has them (until the operator edits the form), range-checked
// here before sending, a confirm() for the dangerous ones, and the component's answer shown next
// to the form and in #command-result.
import { el, byId } from './dom.js';
import { fieldInput, setInput, readInput } from './form_fields.js';
import { currentValue } from './current_values.js';
import { sendCommand } from './api.js';
import { token } from './token.js';

const forms = []; // {command, form, inputs: Map name -> input, touched}

// "mode:stop" for an entry with fixed {mode: "stop"}, else its kind (with its label if two share it)
function commandKey(command, taken) {
  const key = command.fixed?.mode ? `${command.kind}:${command.fixed.mode}` : command.kind;
  return taken.has(key) ? `${key}:${command.label}` : key;
}

export function buildCommandForms(store, onAnswer) {
  const container = byId('command-forms');
  container.replaceChildren();
  forms.length = 0;
  const taken = new Set();
  for (const command of store.hello.commands || []) {
    const key = commandKey(command, taken);
    taken.add(key);
    const inputs = new Map();
    const result = el('span', { class: 'command-answer', 'data-testid': `command-answer-${key}`, dataset: { status: 'none' } });
    const rows = (command.fields || []).map((field) => {
      const input = fieldInput(field);
      setInput(input, field, field.default);
      inputs.set(field.name, input);
      return el('label', { class: 'field' }, el('span', {}, field.name), input, field.unit ? el('span', { class: 'unit' }, field.unit) : null,
        field.min !== undefined && field.min !== null ? el('span', { class: 'range' }, `${field.min}…${field.max ?? '∞'}`) : null);
    });
    const form = el('form', { class: `command${command.dangerous ? ' dangerous' : ''}`, dataset: { command: key, kind: command.kind }, 'data-testid': `command-${key}` },
      el('fieldset', {}, el('legend', {}, command.label || key, command.dangerous ? el('span', { class: 'danger-mark' }, ' ⚠') : null),
        rows, el('button', { type: 'submit' }, 'send'), result));
    const entry = { command, form, inputs, result, key, touched: false };
    form.addEventListener('input', () => { entry.touched = true; });
    form.addEventListener('submit', (event) => { event.preventDefault(); submit(entry, onAnswer); });
    container.append(form);
    forms.push(entry);
  }
  refreshCommandForms(store);
}

// Follows the telemetry while the operator has not touched the form; enables it when commanding.
export function refreshCommandForms(store) {
  const readOnlyReason = store.hello.commanding === false ? 'the server takes no commands' : !token() ? 'no token' : '';
  const banner = byId('read-only');
  banner.hidden = !readOnlyReason;
  banner.textContent = readOnlyReason ? `read-only: ${readOnlyReason}` : '';
  document.body.dataset.commanding = readOnlyReason ? 'read-only' : 'enabled';
  for (const entry of forms) {
    entry.form.querySelector('fieldset').disabled = !!readOnlyReason;
    if (entry.touched) continue;
    for (const field of entry.command.fields || []) {
      const value = currentValue(store, entry.command.kind, field.name);
      const input = entry.inputs.get(field.name);
      if (value !== undefined && document.activeElement !== input) setInput(input, field, value);
    }
  }
}

function describe(entry, body) {
  const fields = Object.entries(body).filter(([k]) => k !== 'kind' && k !== 'to').map(([k, v]) => `${k}=${v}`);
  return `${entry.command.label || entry.key}${fields.length ? ` (${fields.join(', ')})` : ''}`;
}

function show(entry, status, text) {
  entry.result.dataset.status = status;
  entry.result.textContent = text;
  const global = byId('command-result');
  global.dataset.status = status;
  global.dataset.command = entry.key;
  global.textContent = `${entry.command.label || entry.key}: ${text}`;
}

async function submit(entry, onAnswer) {
  const body = { kind: entry.command.kind };
  if (entry.command.to) body.to = entry.command.to;
  Object.assign(body, entry.command.fixed || {});
  for (const field of entry.command.fields || []) {
    const read = readInput(entry.inputs.get(field.name), field);
    if (read.error) { show(entry, 'invalid', `not sent: ${read.error}`); return; }
    if (!read.skip) body[field.name] = read.value;
  }
  const summary = describe(entry, body);
  if (entry.command.dangerous && !window.confirm(`Send ${summary}?`)) { show(entry, 'cancelled', 'not sent (cancelled)'); return; }
  show(entry, 'pending', 'sent, waiting for the answer…');
  const answer = await sendCommand(body);
  let status;
  let text;
  if (answer.status === 200) {
    status = answer.body.status || 'unknown';
    text = `${status}${answer.body.reason ? `: ${answer.body.reason}` : ''}${answer.body.value ? ` (value ${answer.body.value})` : ''}`;
  } else if (answer.status === 403) {
    status = 'forbidden'; text = `not sent: the server refused the token (${answer.body.error || '403'})`;
  } else if (answer.status === 400) {
    status = 'rejected'; text = `the server could not read it: ${answer.body.error || '400'}`;
  } else {
    status = 'error'; text = answer.body.error || `HTTP ${answer.status}`;
  }
  show(entry, status, text);
  entry.touched = false;
  onAnswer({ summary, status, text, local: answer.status !== 200 });
}
