// Where the telescope points (the pointing solution) and whatever sky topics the deployment
// publishes (half-wave plate, track point, sun zone): each such topic gets its members listed, so
// the panel shows what exists and nothing that does not.
import { valueList } from './value_list.js';
import { el } from './dom.js';
import { fixed } from './format.js';

const POINTING = 'tlm/pointing/solution';
const EXTRA = /hwp|track|sky|sun/i;

export function skyPanel(container, extraContainer, bindings, store) {
  valueList(container, bindings, store, [
    { id: 'pointing-az', label: 'az', topic: POINTING, member: 'az_deg', format: (v) => `${fixed(v, 3)}°` },
    { id: 'pointing-el', label: 'el', topic: POINTING, member: 'el_deg', format: (v) => `${fixed(v, 3)}°` },
    { id: 'pointing-az-rate', label: 'az rate', topic: POINTING, member: 'az_rate_dps', format: (v) => `${fixed(v, 3)} °/s` },
    { id: 'pointing-az-sigma', label: 'az σ', topic: POINTING, member: 'az_sigma_arcmin', format: (v) => `${fixed(v, 2)}′` },
    { id: 'pointing-valid', label: 'valid', topic: POINTING, member: 'valid', format: (v) => (v ? 'yes' : 'NO') },
  ]);
  const shown = new Set();
  store.on('layout', (layout) => {
    if (!EXTRA.test(layout.topic) || shown.has(layout.topic)) return;
    shown.add(layout.topic);
    const list = el('dl', { class: 'values', 'data-extra-topic': layout.topic });
    extraContainer.append(el('h3', {}, layout.topic), list);
    const rows = [...layout.numbers, ...layout.texts]
      .filter((member) => !member.startsWith('header.'))
      .map((member) => ({ id: `${layout.topic}:${member}`.replace(/[^a-z0-9]+/gi, '-'), label: member, topic: layout.topic, member, format: (v) => (typeof v === 'number' ? fixed(v, 3) : v) }));
    valueList(list, bindings, store, rows);
  });
}
