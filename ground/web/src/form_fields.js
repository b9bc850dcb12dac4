// One input per command field (hello.commands[].fields), and reading it back as the type the
// server expects, range-checked against the field's min/max before anything is sent.
import { el } from './dom.js';

export function fieldInput(field) {
  const common = { name: field.name, 'data-field': field.name };
  switch (field.type) {
    case 'choice':
      // no preselected choice: the first one is not necessarily what the system is doing now
      return el('select', common, el('option', { value: '' }, 'choose…'), (field.choices || []).map((c) => el('option', { value: c }, c)));
    case 'bool':
      return el('input', { ...common, type: 'checkbox', checked: field.default === true });
    case 'text':
      return el('input', { ...common, type: 'text', size: 12 });
    default:
      return el('input', {
        ...common, type: 'number', size: 9, step: field.type === 'integer' ? '1' : 'any',
        min: field.min ?? undefined, max: field.max ?? undefined,
      });
  }
}

export function setInput(input, field, value) {
  if (value === undefined || value === null) return;
  if (field.type === 'bool') input.checked = !!value;
  else if (field.type === 'choice' && !(field.choices || []).includes(String(value))) return; // an enum the page cannot name
  else if (typeof value === 'number' && field.type !== 'integer') input.value = String(Number(value.toPrecision(10)));
  else input.value = String(value);
}

// {value} to send, {skip: true} for an empty optional number, or {error} saying what is wrong.
export function readInput(input, field) {
  if (field.type === 'bool') return { value: input.checked };
  if (field.type === 'choice') return input.value === '' ? { error: `choose a ${field.name}` } : { value: input.value };
  if (field.type === 'text') return { value: input.value };
  const text = input.value.trim();
  if (text === '') return { skip: true };
  const value = Number(text);
  const unit = field.unit ? ` ${field.unit}` : '';
  if (!Number.isFinite(value)) return { error: `${field.name}: "${text}" is not a number` };
  if (field.type === 'integer' && !Number.isInteger(value)) return { error: `${field.name}: ${value} is not an integer` };
  const below = field.min !== undefined && field.min !== null && value < field.min;
  const above = field.max !== undefined && field.max !== null && value > field.max;
  if (below || above) return { error: `${field.name} ${value}${unit} is outside ${field.min ?? '−∞'}…${field.max ?? '∞'}${unit}` };
  return { value };
}
