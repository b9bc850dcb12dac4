// Elements that show one topic member: their text, and data-state live / stale / none with the
// value's age, refreshed together on one timer so every panel ages its values the same way.
import { topicFreshness } from './freshness.js';
import { age } from './format.js';

export class ValueBindings {
  constructor(store) {
    this.store = store;
    this.bindings = [];
  }

  // format(value, store) -> text; a binding whose topic lacks the member says so.
  bind(element, topic, member, format = (v) => String(v)) {
    element.dataset.topic = topic;
    element.dataset.member = member;
    this.bindings.push({ element, topic, member, format });
  }

  refresh() {
    for (const { element, topic, member, format } of this.bindings) {
      const fresh = topicFreshness(this.store, topic);
      const value = this.store.value(topic, member);
      const text = value === undefined ? '—' : format(value, this.store);
      if (element.textContent !== text) element.textContent = text;
      element.dataset.state = fresh.state;
      const note = fresh.state === 'stale' ? `STALE ${age(fresh.age_s)}` : '';
      if (element.dataset.note !== note) element.dataset.note = note;
      element.title = `${topic}:${member}, ${fresh.state === 'none' ? 'no sample yet' : `age ${age(fresh.age_s)}`}`;
    }
  }
}
