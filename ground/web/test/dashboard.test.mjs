#!/usr/bin/env node
// The dashboard in a real browser (Debian's chromium, headless) against a running `gondola ground`
// and deployment: what the operator would see, checked from the page itself.
//
//   node test/dashboard.test.mjs --url 'http://127.0.0.1:8080/?token=T' --artifacts DIR
//        [--kill-pcm-cmd 'kill -KILL 1234'] [--figure docs/figures/ground-dashboard.png]
//        [--skip e] [--budget 90]
//
// Checks, in order: (a) the az rate plot gets new points every second; (b) the mode panel shows
// sine_scan; (c) a limit crossing (a sine_scan command to el 48 deg, over the test limits of
// test/dashboard-limits.xml) raises an alarm that stays after the value is back, until it is
// acknowledged; (d) a stop command is answered accepted and the mode turns stop; (e) after the
// kill command, pcm's values are stale within 2 s and pcm shows lost; (f) screenshots in DIR.
// Exit 0 only if every check not skipped passed. Stops itself after --budget seconds.
import { chromium } from 'playwright-core';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

const options = parseArguments(process.argv.slice(2));
const results = [];
let currentPage = null; // for a screenshot of a failure
const startedMs = Date.now();
const log = (line) => console.log(`[dashboard-test ${((Date.now() - startedMs) / 1000).toFixed(1)} s] ${line}`);

function parseArguments(argv) {
  const o = {
    url: process.env.GONDOLA_DASHBOARD_URL,
    artifacts: process.env.GONDOLA_DASHBOARD_ARTIFACTS,
    killPcmCmd: process.env.GONDOLA_KILL_PCM_CMD,
    figure: null,
    skip: new Set(),
    budget: 90,
    tripForm: 'mode:sine_scan',
    tripField: 'el_deg',
    tripValue: '48',
    tripChannel: 'tlm/modes/status:el_request_deg',
    pcmTopics: ['tlm/modes/status', 'tlm/el/status', 'tlm/pivot/telemetry', 'tlm/pointing/solution'],
    chromium: process.env.CHROMIUM || '/usr/bin/chromium',
  };
  for (let i = 0; i < argv.length; i++) {
    const next = () => {
      if (i + 1 >= argv.length) usage(`${argv[i]} needs a value`);
      return argv[++i];
    };
    switch (argv[i]) {
      case '--url': o.url = next(); break;
      case '--artifacts': o.artifacts = next(); break;
      case '--kill-pcm-cmd': o.killPcmCmd = next(); break;
      case '--figure': o.figure = next(); break;
      case '--skip': for (const s of next().split(',')) o.skip.add(s.trim()); break;
      case '--budget': o.budget = Number(next()); break;
      case '--trip-form': o.tripForm = next(); break;
      case '--trip-field': o.tripField = next(); break;
      case '--trip-value': o.tripValue = next(); break;
      case '--trip-channel': o.tripChannel = next(); break;
      case '--pcm-topics': o.pcmTopics = next().split(','); break;
      case '--chromium': o.chromium = next(); break;
      case '--help': usage(); break;
      default: usage(`unknown argument ${argv[i]}`);
    }
  }
  if (!o.url || !o.artifacts) usage('--url and --artifacts are needed');
  return o;
}

function usage(problem) {
  if (problem) console.error(`dashboard test: ${problem}`);
  console.error("usage: node test/dashboard.test.mjs --url 'http://HOST:PORT/?token=T' --artifacts DIR [--kill-pcm-cmd CMD] [--figure PNG] [--skip a,b,...] [--budget S]");
  process.exit(problem ? 2 : 0);
}

// Runs one check; a failure is recorded with its message and the test goes on where it can.
async function check(id, title, body) {
  if (options.skip.has(id)) {
    results.push({ id, title, outcome: 'skipped' });
    log(`(${id}) ${title}: SKIPPED`);
    return false;
  }
  const t0 = Date.now();
  try {
    const detail = await body();
    results.push({ id, title, outcome: 'pass', seconds: (Date.now() - t0) / 1000, detail });
    log(`(${id}) ${title}: PASS${detail ? ` (${detail})` : ''}`);
    return true;
  } catch (error) {
    results.push({ id, title, outcome: 'fail', seconds: (Date.now() - t0) / 1000, message: error.message });
    log(`(${id}) ${title}: FAIL: ${error.message}`);
    if (currentPage) await screenshot(currentPage, `dashboard-fail-${id}.png`).catch(() => {});
    return false;
  }
}

// Waits for fn (run in the page) to return something truthy; fails with `message` and what the
// page showed at the end (describe, also run in the page).
async function waitInPage(page, fn, arg, timeoutMs, message, describe) {
  try {
    const handle = await page.waitForFunction(fn, arg, { timeout: timeoutMs, polling: 50 });
    return await handle.jsonValue();
  } catch (error) {
    if (!String(error.message).includes('Timeout')) throw error;
    const seen = describe ? await page.evaluate(describe, arg).catch((e) => `(page unreadable: ${e.message})`) : '';
    throw new Error(`${message} within ${(timeoutMs / 1000).toFixed(1)} s${seen ? `; the page shows: ${seen}` : ''}`);
  }
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

async function screenshot(page, name) {
  const file = path.join(options.artifacts, name);
  await page.screenshot({ path: file, fullPage: true });
  log(`screenshot ${file}`);
  return file;
}

// ---- the checks -------------------------------------------------------------------------------

async function azRatePlotGrows(page) {
  await waitInPage(page, () => Number(document.querySelector('#plot-az-rate')?.dataset.received) > 0, null, 20000,
    'the az rate plot (#plot-az-rate) received no sample', () => document.querySelector('#connection')?.textContent);
  const counts = [];
  for (let second = 0; second <= 3; second++) {
    if (second) await sleep(1000);
    counts.push(await page.evaluate(() => {
      const plot = document.querySelector('#plot-az-rate');
      return { received: Number(plot.dataset.received), drawn: Number(plot.dataset.drawn), state: plot.dataset.state };
    }));
  }
  for (let s = 1; s < counts.length; s++) {
    const added = counts[s].received - counts[s - 1].received;
    if (!(added > 0)) throw new Error(`no new az rate points between second ${s - 1} and ${s} (counts ${counts.map((c) => c.received).join(', ')})`);
  }
  const last = counts[counts.length - 1];
  if (!(last.drawn > 0)) throw new Error(`the az rate plot received ${last.received} points but draws none`);
  if (last.state !== 'live') throw new Error(`the az rate plot is ${last.state}, expected live`);
  const rate = (last.received - counts[0].received) / 3;
  return `${counts.map((c) => c.received).join(' → ')} points, ${rate.toFixed(1)}/s, ${last.drawn} drawn`;
}

const modeText = () => {
  const e = document.querySelector('#mode-name');
  return e ? `#mode-name "${e.textContent}" (${e.dataset.state})` : 'no #mode-name';
};

async function modeShows(page, mode, timeoutMs) {
  await waitInPage(page, (m) => {
    const e = document.querySelector('#mode-name');
    return e && e.textContent === m && e.dataset.state === 'live';
  }, mode, timeoutMs, `the mode panel did not show ${mode} (live)`, modeText);
}

// The form of a command ("mode:stop"), or the generic form of its kind with a choice set to it.
async function commandForm(page, key) {
  const direct = page.locator(`form[data-command="${key}"]`);
  if (await direct.count()) return direct.first();
  const [kind, choice] = key.split(':');
  const generic = page.locator(`form[data-command="${kind}"]`);
  if (choice && (await generic.count())) {
    await generic.locator('select[name="mode"]').selectOption(choice);
    return generic.first();
  }
  const known = await page.evaluate(() => [...document.querySelectorAll('form[data-command]')].map((f) => f.dataset.command).join(', '));
  throw new Error(`no command form ${key} on the page (forms: ${known || 'none'})`);
}

// Submits a form and waits for the component's answer next to it; returns the answer's text.
async function sendForm(page, form, expectStatus, timeoutMs = 15000) {
  const answer = form.locator('.command-answer');
  const key = await form.getAttribute('data-command');
  // the same form answered before: forget that answer, so only this command's can pass
  await answer.evaluate((a) => { a.dataset.status = 'none'; });
  await form.locator('button[type="submit"]').click();
  await waitInPage(page, (k) => {
    const a = document.querySelector(`form[data-command="${k}"] .command-answer`);
    return a && !['none', 'pending'].includes(a.dataset.status);
  }, key, timeoutMs, `no answer to ${key}`, (k) => document.querySelector(`form[data-command="${k}"] .command-answer`)?.textContent);
  const status = await answer.getAttribute('data-status');
  const text = await answer.textContent();
  if (status !== expectStatus) throw new Error(`${key} answered "${text}" (${status}), expected ${expectStatus}`);
  return text;
}

// Runs in the page (its source is sent there): the alarms and the limit row of arg.c.
const alarmsText = (arg) => {
  const channel = arg.c;
  const items = [...document.querySelectorAll('#alarms li[data-alarm-id]')];
  const row = document.querySelector(`#limits tr[data-channel="${channel}"]`);
  return `alarms [${items.map((li) => `${li.dataset.alarmId} ${li.dataset.channel} ${li.dataset.level} active=${li.dataset.active}`).join('; ')}], limit row ${row ? `${row.dataset.level}: ${row.textContent}` : 'missing'}`;
};

async function limitAlarmLatches(page) {
  const channel = options.tripChannel;
  if (!(await page.locator(`#limits tr[data-channel="${channel}"]`).count())) {
    throw new Error(`the server has no limit on ${channel} (hello.limits); run it with --limits ground/web/test/dashboard-limits.xml`);
  }
  const form = await commandForm(page, options.tripForm);
  const field = form.locator(`[name="${options.tripField}"]`);
  const before = await field.inputValue();
  if (before === '') throw new Error(`${options.tripForm}'s ${options.tripField} is not prefilled with the current value`);
  // an alarm of that channel already listed (an earlier run on the same server) is not this one
  const earlier = await page.evaluate((c) => [...document.querySelectorAll(`#alarms li[data-channel="${c}"]`)].map((li) => li.dataset.alarmId), channel);
  await field.fill(options.tripValue);
  await sendForm(page, form, 'accepted');
  const id = await waitInPage(page, ({ c, old }) => {
    const li = [...document.querySelectorAll(`#alarms li[data-channel="${c}"]`)].find((x) => !old.includes(x.dataset.alarmId));
    return li && ['yellow', 'red'].includes(li.dataset.level) ? li.dataset.alarmId : null;
  }, { c: channel, old: earlier }, 10000, `no new alarm on ${channel} after ${options.tripField} = ${options.tripValue}`, alarmsText);
  const banner = await page.locator('#alarm-banner').textContent();
  await screenshot(page, 'dashboard-alarm.png');
  if (options.figure) {
    mkdirSync(path.dirname(options.figure), { recursive: true });
    await page.screenshot({ path: options.figure, fullPage: true });
    log(`figure ${options.figure}`);
  }

  // back in limits: the alarm must still be there (latched), no longer active
  await field.fill(before);
  await sendForm(page, form, 'accepted');
  await waitInPage(page, ({ c }) => document.querySelector(`#limits tr[data-channel="${c}"]`)?.dataset.level === 'ok', { c: channel }, 10000,
    `${channel} did not come back to ok after ${options.tripField} = ${before}`, alarmsText);
  await sleep(1200); // two status messages: an alarm that does not latch would be gone by now
  const latched = await page.evaluate((i) => document.querySelector(`#alarms li[data-alarm-id="${i}"]`)?.dataset.active ?? null, id);
  if (latched === null) throw new Error(`alarm ${id} on ${channel} went away when the value came back, before it was acknowledged`);

  await page.locator(`#alarms button[data-ack="${id}"]`).click();
  await waitInPage(page, ({ i }) => !document.querySelector(`#alarms li[data-alarm-id="${i}"]`), { c: channel, i: id }, 5000,
    `alarm ${id} still listed after Acknowledge`, alarmsText);
  return `alarm ${id} raised (banner "${banner}"), still there with the value back (active=${latched}), gone after Acknowledge`;
}

async function stopFromThePage(page) {
  const form = await commandForm(page, 'mode:stop');
  const answer = await sendForm(page, form, 'accepted');
  const global = await page.locator('#command-result').textContent();
  if (!/accepted/.test(global)) throw new Error(`#command-result shows "${global}", expected the accepted answer`);
  await modeShows(page, 'stop', 10000);
  return `answer "${answer}", mode panel stop`;
}

// Watches, inside the page every 20 ms, when pcm's values first show stale and pcm first shows
// lost: the launcher restarts pcm, so either state may last only a moment.
async function pcmGoesStaleAndLost(page) {
  if (!options.killPcmCmd) throw new Error('no --kill-pcm-cmd (or GONDOLA_KILL_PCM_CMD) given: cannot kill pcm');
  const before = await page.evaluate(() => document.querySelector('[data-process="pcm"]')?.dataset.state ?? 'missing');
  if (before !== 'live') throw new Error(`pcm shows ${before} before the kill, expected live`);
  // stale only counts if it follows the kill: every value of pcm's topics live first
  const selector = options.pcmTopics.map((t) => `[data-topic="${t}"]:not([hidden])`).join(',');
  await waitInPage(page, (sel) => {
    const values = [...document.querySelectorAll(sel)];
    return values.length > 0 && values.every((e) => e.dataset.state === 'live');
  }, selector, 5000, "pcm's values were not all live before the kill",
  (sel) => [...document.querySelectorAll(sel)].filter((e) => e.dataset.state !== 'live').map((e) => `${e.dataset.topic}:${e.dataset.member} ${e.dataset.state}`).join(', '));
  await page.evaluate((sel) => {
    const watch = { staleMs: null, lostMs: null, values: document.querySelectorAll(sel).length };
    window.__pcmWatch = watch;
    watch.timer = setInterval(() => {
      const values = [...document.querySelectorAll(sel)];
      if (watch.staleMs === null && values.length && values.every((e) => e.dataset.state === 'stale')) watch.staleMs = performance.now();
      // the server's lost, or the page's row of an instance replaced by a restart
      if (watch.lostMs === null && document.querySelector('[data-process="pcm"][data-state="lost"]')) watch.lostMs = performance.now();
    }, 20);
  }, selector);
  // The command names its process itself (the side that started the deployment knows the pid):
  // a pid read off the page would be whatever wrote a heartbeat named pcm on the domain.
  const command = options.killPcmCmd;
  const killedAt = await page.evaluate(() => (window.__pcmWatch.killedAt = performance.now()));
  const killed = spawnSync('sh', ['-c', command], { encoding: 'utf8', timeout: 5000 });
  if (killed.status !== 0) throw new Error(`the kill command "${command}" failed (${killed.status}): ${killed.stderr || killed.error}`);
  log(`killed pcm with: ${command}`);
  const watch = await waitInPage(page, () => {
    const w = window.__pcmWatch;
    return w.staleMs !== null && w.lostMs !== null ? { staleMs: w.staleMs, lostMs: w.lostMs, values: w.values } : null;
  }, null, 8000, 'pcm did not turn both stale and lost', () => {
    const w = window.__pcmWatch;
    const rows = [...document.querySelectorAll('[data-process="pcm"]')].map((r) => `${r.dataset.state}: ${r.textContent}`).join(' | ');
    const stale = w.staleMs === null ? 'never' : `after ${((w.staleMs - w.killedAt) / 1000).toFixed(2)} s`;
    return `values stale ${stale}, process lost ${w.lostMs === null ? 'never' : 'yes'} (pcm rows: ${rows})`;
  }).catch(async (error) => {
    await page.evaluate(() => clearInterval(window.__pcmWatch.timer));
    throw error;
  });
  await page.evaluate(() => clearInterval(window.__pcmWatch.timer));
  const staleS = (watch.staleMs - killedAt) / 1000;
  const lostS = (watch.lostMs - killedAt) / 1000;
  // the issue's bound: a dead process's values may not look live for more than 2 s
  if (staleS > 2.0) throw new Error(`pcm's values turned stale ${staleS.toFixed(2)} s after the kill, more than 2 s`);
  return `${watch.values} values stale after ${staleS.toFixed(2)} s, process lost after ${lostS.toFixed(2)} s`;
}

// ---- the run ----------------------------------------------------------------------------------

async function main() {
  mkdirSync(options.artifacts, { recursive: true });
  const profile = mkdtempSync(path.join(tmpdir(), 'gondola-dashboard-'));
  let context;
  const consoleLines = [];
  const giveUp = setTimeout(async () => {
    log(`budget of ${options.budget} s spent: stopping`);
    results.push({ id: 'budget', title: `finished within ${options.budget} s`, outcome: 'fail', message: 'the test ran out of time' });
    finish(context, profile, consoleLines).finally(() => process.exit(1));
  }, options.budget * 1000);

  try {
    context = await chromium.launchPersistentContext(profile, {
      executablePath: options.chromium,
      headless: true,
      viewport: { width: 1500, height: 1000 },
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
        '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    });
    const page = context.pages()[0] || (await context.newPage());
    currentPage = page;
    page.on('console', (m) => consoleLines.push(`${m.type()}: ${m.text()}`));
    page.on('pageerror', (e) => consoleLines.push(`pageerror: ${e.message}`));
    page.on('dialog', (d) => { consoleLines.push(`dialog accepted: ${d.message()}`); d.accept(); });
    log(`opening ${options.url.replace(/token=[^&]*/, 'token=…')}`);
    await page.goto(options.url, { waitUntil: 'load', timeout: 15000 });
    await waitInPage(page, () => document.querySelector('#connection')?.dataset.state === 'connected', null, 10000,
      'the page did not connect its WebSocket', () => document.querySelector('#connection')?.textContent);
    const commanding = await page.evaluate(() => document.body.dataset.commanding);
    if (commanding !== 'enabled') log(`warning: the page is ${commanding} (no token in --url?)`);

    await check('a', 'the az rate plot receives new points every second', () => azRatePlotGrows(page));
    await check('b', 'the mode panel shows sine_scan', async () => { await modeShows(page, 'sine_scan', 30000); return 'sine_scan'; });
    await screenshot(page, 'dashboard-live.png');
    await check('c', 'a limit crossing raises an alarm that stays until acknowledged', () => limitAlarmLatches(page));
    await check('d', 'a stop command from the page is accepted and the mode shows stop', () => stopFromThePage(page));
    await check('e', 'after SIGKILL of pcm its values are stale within 2 s and it shows lost', () => pcmGoesStaleAndLost(page));
    await check('f', 'a full-page screenshot is saved', async () => path.basename(await screenshot(page, 'dashboard.png')));
  } catch (error) {
    results.push({ id: 'setup', title: 'the page opens and connects', outcome: 'fail', message: error.message });
    log(`FAIL: ${error.message}`);
    if (context?.pages()[0]) await screenshot(context.pages()[0], 'dashboard-failure.png').catch(() => {});
  }
  clearTimeout(giveUp);
  await finish(context, profile, consoleLines);
  const failed = results.filter((r) => r.outcome === 'fail');
  log(failed.length ? `${failed.length} check(s) failed: ${failed.map((r) => r.id).join(', ')}` : 'every check passed');
  process.exit(failed.length ? 1 : 0);
}

async function finish(context, profile, consoleLines) {
  writeFileSync(path.join(options.artifacts, 'dashboard-test.json'), JSON.stringify({ url: options.url.replace(/token=[^&]*/, 'token=…'), results }, null, 2));
  writeFileSync(path.join(options.artifacts, 'dashboard-console.log'), consoleLines.join('\n') + '\n');
  await context?.close().catch(() => {});
  rmSync(profile, { recursive: true, force: true });
}

main();
