// A <dl> of labelled live values; rows whose member the deployment does not publish are left out
// once the topic's layout is known (show what exists).
import { el } from './dom.js';

export function valueList(container, bindings, store, rows) {
  const entries = rows.map((row) => {
    const dt = el('dt', {}, row.label);
    const dd = el('dd', { id: row.id, 'data-testid': row.id });
    bindings.bind(dd, row.topic, row.member, row.format);
    container.append(dt, dd);
    return { row, dt, dd };
  });
  const hideMissing = () => {
    for (const { row, dt, dd } of entries) {
      const known = store.layouts.has(row.topic);
      const missing = known && !store.has(row.topic, row.member);
      dt.hidden = dd.hidden = missing;
    }
  };
  store.on('layout', hideMissing);
  hideMissing();
}
