// node --test test/decimate.test.mjs: the plots' min/max decimation keeps every extreme.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { decimateMinMax, lowerBound } from '../src/decimate.js';

const ramp = (n) => Array.from({ length: n }, (_, i) => i);

test('few samples pass through untouched, clipped to the range', () => {
  const xs = ramp(10);
  const [x, y] = decimateMinMax(xs, [xs.map((v) => v * 2)], 2, 5, 100);
  assert.deepEqual(x, [2, 3, 4, 5]);
  assert.deepEqual(y, [4, 6, 8, 10]);
});

test('many samples become at most two per bucket, keeping a one-sample spike', () => {
  const xs = ramp(100000);
  const ys = xs.map(() => 0);
  ys[54321] = 7;
  ys[12345] = -3;
  const [x, y] = decimateMinMax(xs, [ys], 0, 99999, 500);
  assert.ok(x.length <= 1000, `${x.length} points for 500 buckets`);
  assert.equal(Math.max(...y), 7);
  assert.equal(Math.min(...y), -3);
  for (let i = 1; i < x.length; i++) assert.ok(x[i] >= x[i - 1], 'times stay in order');
});

test('each series keeps its own extremes, in the order they happened', () => {
  const xs = ramp(1000);
  const a = xs.map((i) => Math.sin(i / 10));
  const b = xs.map((i) => -i);
  const [, da, db] = decimateMinMax(xs, [a, b], 0, 999, 10);
  assert.ok(Math.abs(Math.max(...da) - Math.max(...a)) < 1e-12);
  assert.equal(Math.min(...db), -999);
  assert.ok(db[0] > db[1], 'a falling series: its max comes before its min in each bucket');
});

test('gaps and nulls do not break buckets', () => {
  const xs = [0, 1, 2, 500, 501, 502, 503, 504, 999];
  const ys = [1, null, 3, 4, NaN, 6, 7, 8, 9];
  const [x, y] = decimateMinMax(xs, [ys], 0, 999, 2);
  assert.equal(x.length, y.length);
  assert.ok(y.includes(9) && y.includes(1));
});

test('lowerBound', () => {
  assert.equal(lowerBound([1, 2, 2, 5], 2), 1);
  assert.equal(lowerBound([1, 2, 2, 5], 6), 4);
  assert.equal(lowerBound([], 1), 0);
});
