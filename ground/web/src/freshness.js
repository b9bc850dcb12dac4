// Whether what the page shows of a topic is live. The server's own verdict (status.topics[].stale:
// more than 3 expected periods old, at least 0.5 s) counts while its status is recent; the page
// also ages every value on its own clock, so that a dead server or a dropped WebSocket can never
// leave a value looking live.

// Samples come in 100 ms batches: a topic is up to that much older than its period before it lands.
const BATCH_SLACK_S = 0.15;
// Status messages come every 0.5 s; past this, the server's verdicts are themselves stale.
export const STATUS_STALE_S = 1.5;

export function statusAge(store) {
  return store.statusReceivedMs === null ? Infinity : (performance.now() - store.statusReceivedMs) / 1000;
}

function expectedPeriod(store, topic, serverView) {
  if (serverView && serverView.period_s > 0) return serverView.period_s;
  const t = store.history.get(topic)?.t;
  if (t && t.length > 4) return (t[t.length - 1] - t[t.length - 5]) / 4;
  return 1;
}

// {state: 'none' | 'live' | 'stale', age_s}
export function topicFreshness(store, topic) {
  const latest = store.latest.get(topic);
  if (!latest) return { state: 'none', age_s: Infinity };
  const localAge = (performance.now() - latest.receivedMs) / 1000;
  const serverView = store.topicStatus(topic);
  const serverCurrent = serverView && statusAge(store) < STATUS_STALE_S;
  const limit = Math.max(3 * expectedPeriod(store, topic, serverView), 0.5) + BATCH_SLACK_S;
  const stale = localAge > limit || (serverCurrent && serverView.stale === true);
  const age_s = serverCurrent && serverView.stale ? Math.max(localAge, serverView.age_s) : localAge;
  return { state: stale ? 'stale' : 'live', age_s };
}
