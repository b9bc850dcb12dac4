// node --test test/freshness.test.mjs: when the page calls a value live, and when stale.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { TelemetryStore } from '../src/telemetry_store.js';
import { topicFreshness } from '../src/freshness.js';

const TOPIC = 'tlm/modes/status';

// A store with one 5 Hz topic whose last sample came `ageS` ago, and a status `statusAgeS` old
// carrying the server's verdict `serverStale`.
function storeWith({ ageS, statusAgeS = 0.1, serverStale = false }) {
  const store = new TelemetryStore();
  store.accept({ type: 'layout', topic: TOPIC, type_name: 'gondola::msg::ModeStatus', numbers: ['mode'], texts: [] });
  store.accept({ type: 'samples', topic: TOPIC, t: [1, 1.2, 1.4, 1.6, 1.8], numbers: [[2], [2], [2], [2], [2]], texts: [[], [], [], [], []] });
  store.latest.get(TOPIC).receivedMs = performance.now() - ageS * 1000;
  store.status = { topics: [{ topic: TOPIC, age_s: ageS, period_s: 0.2, stale: serverStale }] };
  store.statusReceivedMs = performance.now() - statusAgeS * 1000;
  return store;
}

test('no sample yet is none, not live', () => {
  assert.equal(topicFreshness(new TelemetryStore(), TOPIC).state, 'none');
});

test('a sample within three periods is live', () => {
  assert.equal(topicFreshness(storeWith({ ageS: 0.3 }), TOPIC).state, 'live');
});

test('past three periods (and the batching slack) it is stale on the page clock alone', () => {
  const fresh = topicFreshness(storeWith({ ageS: 0.8 }), TOPIC);
  assert.equal(fresh.state, 'stale');
  assert.ok(fresh.age_s >= 0.8);
});

test("the server's stale counts while its status is recent", () => {
  assert.equal(topicFreshness(storeWith({ ageS: 0.1, serverStale: true }), TOPIC).state, 'stale');
});

test('with no status for a while the page still ages values itself', () => {
  assert.equal(topicFreshness(storeWith({ ageS: 5, statusAgeS: 5, serverStale: false }), TOPIC).state, 'stale');
});
