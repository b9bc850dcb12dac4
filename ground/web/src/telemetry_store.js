// What the page knows of the ground server: its hello (enums, limits, command forms), each
// topic's layout, history and latest sample, and the latest status. Panels read from here; the
// connection writes into it.
import { TopicHistory } from './topic_history.js';

export class TelemetryStore {
  constructor() {
    this.hello = { commanding: false, enums: {}, limits: [], commands: [] };
    this.layouts = new Map();   // topic -> layout message
    this.history = new Map();   // topic -> TopicHistory
    this.latest = new Map();    // topic -> {numbers, texts, t, receivedMs}
    this.status = null;
    this.statusReceivedMs = null;
    this.listeners = new Map(); // message type -> [fn]
  }

  on(type, fn) {
    if (!this.listeners.has(type)) this.listeners.set(type, []);
    this.listeners.get(type).push(fn);
  }

  emit(type, message) {
    for (const fn of this.listeners.get(type) || []) fn(message, this);
  }

  accept(message) {
    switch (message.type) {
      case 'hello': this.hello = { ...this.hello, ...message }; break;
      case 'layout': this.acceptLayout(message); break;
      case 'samples': this.acceptSamples(message); break;
      case 'status': this.status = message; this.statusReceivedMs = performance.now(); break;
      default: break;
    }
    this.emit(message.type, message);
  }

  acceptLayout(layout) {
    const known = this.layouts.get(layout.topic);
    const same = known && known.numbers.join() === layout.numbers.join() && known.texts.join() === layout.texts.join();
    this.layouts.set(layout.topic, layout);
    if (!same) this.history.set(layout.topic, new TopicHistory(layout));
  }

  acceptSamples(message) {
    const history = this.history.get(message.topic);
    if (!history || !message.t || message.t.length === 0) return;
    history.append(message.t, message.numbers || []);
    const last = message.t.length - 1;
    this.latest.set(message.topic, {
      t: message.t[last],
      numbers: (message.numbers || [])[last] || [],
      texts: (message.texts || [])[last] || [],
      receivedMs: performance.now(),
    });
  }

  // The latest value of topic:member (number or text), or undefined.
  value(topic, member) {
    const layout = this.layouts.get(topic);
    const latest = this.latest.get(topic);
    if (!layout || !latest) return undefined;
    let i = layout.numbers.indexOf(member);
    if (i >= 0) return latest.numbers[i];
    i = layout.texts.indexOf(member);
    return i >= 0 ? latest.texts[i] : undefined;
  }

  has(topic, member) {
    const layout = this.layouts.get(topic);
    return !!layout && (layout.numbers.includes(member) || layout.texts.includes(member));
  }

  // An enum member's name through hello.enums ("Type.member"), else the number itself.
  enumName(topic, member, value) {
    const layout = this.layouts.get(topic);
    if (!layout || value === undefined) return value;
    const names = this.hello.enums?.[`${layout.type_name}.${member}`];
    return names && names[value] !== undefined ? names[value] : value;
  }

  enumNames(topic, member) {
    const layout = this.layouts.get(topic);
    return layout ? this.hello.enums?.[`${layout.type_name}.${member}`] : undefined;
  }

  topicStatus(topic) {
    return this.status?.topics?.find((s) => s.topic === topic);
  }
}
