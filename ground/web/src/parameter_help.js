// The parameter form's help: with the server's catalogue (hello.commands[].components:
// {component: [{name, type, unit, description, default, min, max, choices}]}) the component and
// name fields offer what exists, the value starts at what the deployment set, and a number
// outside the parameter's range is caught here before it is sent.
import { el } from './dom.js';
import { readInput } from './form_fields.js';

function parameterInfo(entry) {
  const catalogue = entry.command.components;
  const component = entry.inputs.get('component')?.value;
  const name = entry.inputs.get('name')?.value;
  return catalogue?.[component]?.find((p) => p.name === name);
}

export function attachParameterHelp(entry) {
  const catalogue = entry.command.components;
  if (entry.command.kind !== 'parameter' || !catalogue) return;
  const componentInput = entry.inputs.get('component');
  const nameInput = entry.inputs.get('name');
  const valueInput = entry.inputs.get('value');
  const listId = (what) => `parameter-${what}-${entry.key}`;
  const components = el('datalist', { id: listId('components') }, Object.keys(catalogue).map((c) => el('option', { value: c })));
  const names = el('datalist', { id: listId('names') });
  const help = el('span', { class: 'parameter-help', 'data-testid': 'parameter-help' });
  componentInput.setAttribute('list', components.id);
  nameInput.setAttribute('list', names.id);
  entry.form.querySelector('fieldset').append(components, names, help);
  const update = (event) => {
    const params = catalogue[componentInput.value] || [];
    names.replaceChildren(...params.map((p) => el('option', { value: p.name }, p.description || '')));
    const info = parameterInfo(entry);
    if (!info) { help.textContent = componentInput.value && !catalogue[componentInput.value] ? `no component ${componentInput.value} takes parameters` : ''; return; }
    const range = info.min !== undefined ? ` ${info.min}…${info.max}` : info.choices ? ` one of ${info.choices.join(', ')}` : '';
    help.textContent = `${info.type}${range}${info.unit ? ` ${info.unit}` : ''}: ${info.description || ''} (now ${info.default})`;
    if (event?.target !== valueInput && valueInput.value === '') valueInput.value = info.default ?? '';
  };
  componentInput.addEventListener('input', update);
  nameInput.addEventListener('input', update);
  valueInput.addEventListener('input', update);
}

// {error} when the value is outside what the parameter takes, else {}.
export function parameterValueCheck(entry) {
  if (entry.command.kind !== 'parameter') return {};
  const info = parameterInfo(entry);
  const value = entry.inputs.get('value')?.value.trim();
  if (!info) return {};
  if (info.type === 'number' || info.type === 'integer') {
    const read = readInput({ value }, { ...info, name: `${info.name}` });
    return read.error ? { error: read.error } : {};
  }
  if (info.type === 'choice' && info.choices && !info.choices.includes(value)) return { error: `${info.name} "${value}" is not one of ${info.choices.join(', ')}` };
  if (info.type === 'bool' && !['true', 'false'].includes(value)) return { error: `${info.name} "${value}" is not true or false` };
  return {};
}
