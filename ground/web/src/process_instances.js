// A process that dies and is restarted by its supervisor (gondola launch, restart="on-failure")
// may send its first new heartbeat before the server's 1.5 s timeout, so the server never calls
// it lost: it just reports a new pid under the same name. The instance that died is still lost,
// and the operator should see that it was: the page keeps a row for it (LOST, replaced by the new
// pid) for a minute after the replacement, unless the server lists that incarnation itself.
const KEEP_MS = 60_000;
const KEEP_PER_NAME = 3; // two deployments on one domain would flap pids: do not fill the table

const current = new Map(); // name -> {pid, uptime_s}
let lost = [];             // {name, pid, replacedBy, uptime_s, atMs}

export function trackProcessInstances(status) {
  for (const p of status?.processes || []) {
    if (p.ended) continue; // the server's own row of an ended incarnation
    const before = current.get(p.name);
    // a pid already replaced does not come back: a late sample of the dead instance, not a restart
    if (lost.some((l) => l.name === p.name && l.pid === p.pid)) continue;
    if (before && p.pid && before.pid && before.pid !== p.pid) {
      lost.push({ name: p.name, pid: before.pid, replacedBy: p.pid, uptime_s: before.uptime_s, atMs: performance.now() });
      const mine = lost.filter((l) => l.name === p.name);
      if (mine.length > KEEP_PER_NAME) lost.splice(lost.indexOf(mine[0]), 1);
    }
    current.set(p.name, { pid: p.pid, uptime_s: p.uptime_s });
  }
}

// The replaced instances still to show, newest first, with how long ago each was replaced; not
// those the server lists itself (`"ended":true`, ground/README.md), which say the same.
export function lostInstances(status) {
  const now = performance.now();
  lost = lost.filter((l) => now - l.atMs < KEEP_MS);
  const listed = new Set((status?.processes || []).filter((p) => p.ended).map((p) => `${p.name}/${p.pid}`));
  return lost.filter((l) => !listed.has(`${l.name}/${l.pid}`)).reverse().map((l) => ({ ...l, ago_s: (now - l.atMs) / 1000 }));
}
