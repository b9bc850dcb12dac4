// The command forms, built from hello.commands: one form per entry, its fields prefilled with the
// current values where the telemetry has them (until the operator edits the form), range-checked
// here before sending, a confirm() for the dangerous ones, and the component's answer shown next
// to the form and in #command-result.
import { el, byId } from './dom.js';
import { fieldInput, setInput, readInput } from './form_fields.js';
import { currentValue } from './current_values.js';
import { sendCommand } from './api.js';
import { token } from './token.js';
import { attachParameterHelp, parameterValueCheck } from './parameter_help.js';

const forms = []; // {command, form, inputs: Map name -> input, labels, result, key, touched}

// The form's name for tests and the log: its kind, with its label if two forms share a kind.
function commandKey(command, taken) {
  return taken.has(command.kind) ? `${command.kind}:${command.label}` : command.kind;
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
    const labels = new Map();
    const result = el('span', { class: 'command-answer', 'data-testid': `command-answer-${key}`, dataset: { status: 'none' } });
    const rows = (command.fields || []).map((field) => {
      const input = fieldInput(field);
      setInput(input, field, field.default);
      inputs.set(field.name, input);
      const label = el('label', { class: 'field', dataset: { fieldName: field.name } }, el('span', {}, field.name), input, field.unit ? el('span', { class: 'unit' }, field.unit) : null,
        field.min !== undefined && field.min !== null ? el('span', { class: 'range' }, `${field.min}…${field.max ?? '∞'}`) : null);
      labels.set(field.name, label);
      return label;
    });
    // novalidate: the browser's own range check would block the submit silently (a tooltip at
    // most); the page's check says what is wrong next to the form
    const form = el('form', { novalidate: true, class: `command${command.dangerous ? ' dangerous' : ''}`, dataset: { command: key, kind: command.kind }, 'data-testid': `command-${key}` },
      el('fieldset', {}, el('legend', {}, command.label || key, command.dangerous ? el('span', { class: 'danger-mark' }, ' ⚠') : null),
        rows, el('button', { type: 'submit' }, 'send'), result));
    const entry = { command, form, inputs, labels, result, key, touched: false };
    form.addEventListener('input', () => { entry.touched = true; });
    form.addEventListener('change', () => showModeMembers(entry));
    showModeMembers(entry);
    attachParameterHelp(entry);
    form.addEventListener('submit', (event) => { event.preventDefault(); submit(entry, onAnswer); });
    container.append(form);
    forms.push(entry);
  }
  refreshCommandForms(store);
}

// A form with a per-mode member list (hello.commands[].modes: {mode: {members, required}}) shows
// only the chosen mode's fields, the required ones marked, and sends only those.
function showModeMembers(entry) {
  const select = entry.inputs.get('mode');
  const spec = entry.command.modes?.[select?.value];
  if (!spec) return;
  for (const [name, label] of entry.labels) {
    if (name === 'mode') continue;
    label.hidden = !spec.members.includes(name);
    label.classList.toggle('required', (spec.required || []).includes(name));
  }
}

function fieldsToSend(entry) {
  const spec = entry.command.modes?.[entry.inputs.get('mode')?.value];
  const fields = entry.command.fields || [];
  return spec ? fields.filter((f) => f.name === 'mode' || spec.members.includes(f.name)) : fields;
}

function requiredOf(entry) {
  return entry.command.modes?.[entry.inputs.get('mode')?.value]?.required || [];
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
    showModeMembers(entry);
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
  const values = parameterValueCheck(entry);
  if (values.error) { show(entry, 'invalid', `not sent: ${values.error}`); return; }
  for (const field of fieldsToSend(entry)) {
    const read = readInput(entry.inputs.get(field.name), field);
    if (read.error) { show(entry, 'invalid', `not sent: ${read.error}`); return; }
    if (read.skip && requiredOf(entry).includes(field.name)) { show(entry, 'invalid', `not sent: ${body.mode ?? entry.key} needs ${field.name}`); return; }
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
