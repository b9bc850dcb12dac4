// Reduces samples in [xMin, xMax] to at most two per pixel column, the min and the max of each
// series in that column, in the order they happened: zoomed out, a spike still shows as a spike;
// zoomed in far enough every sample is drawn as it came.

// xs: sorted times; ys: arrays of series values (same length as xs). Returns [xs', ...ys'].
export function decimateMinMax(xs, ys, xMin, xMax, buckets) {
  const first = lowerBound(xs, xMin);
  const end = lowerBound(xs, xMax + 1e-9 * Math.abs(xMax));
  const count = end - first;
  if (count <= 2 * buckets) return [xs.slice(first, end), ...ys.map((y) => y.slice(first, end))];

  const outX = [];
  const outY = ys.map(() => []);
  const width = (xMax - xMin) / buckets;
  // the sample exactly at xMax belongs to the last bucket, not one past it
  const bucketOf = (x) => Math.min(buckets - 1, Math.floor((x - xMin) / width));
  let i = first;
  while (i < end) {
    const bucket = bucketOf(xs[i]);
    let j = i;
    while (j < end && bucketOf(xs[j]) === bucket) j++;
    if (j - i <= 2) {
      for (let k = i; k < j; k++) {
        outX.push(xs[k]);
        ys.forEach((y, s) => outY[s].push(y[k]));
      }
    } else {
      outX.push(xs[i], xs[j - 1]);
      ys.forEach((y, s) => {
        const [lo, hi] = extremes(y, i, j);
        // the earlier extreme first, so the line goes the way the signal went
        const loFirst = lo.index <= hi.index;
        outY[s].push(loFirst ? lo.value : hi.value, loFirst ? hi.value : lo.value);
      });
    }
    i = j;
  }
  return [outX, ...outY];
}

function extremes(y, from, to) {
  let lo = { value: Infinity, index: -1 };
  let hi = { value: -Infinity, index: -1 };
  for (let k = from; k < to; k++) {
    const v = y[k];
    if (v === null || v === undefined || Number.isNaN(v)) continue;
    if (v < lo.value) lo = { value: v, index: k };
    if (v > hi.value) hi = { value: v, index: k };
  }
  if (lo.index < 0) return [{ value: null, index: from }, { value: null, index: from }];
  return [lo, hi];
}

export function lowerBound(xs, x) {
  let lo = 0;
  let hi = xs.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] < x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
