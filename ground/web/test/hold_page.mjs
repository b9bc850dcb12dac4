#!/usr/bin/env node
// Keeps the dashboard open in headless Chromium for a while, as an operator's screen would be,
// and says how many samples its az rate plot received: the load of a watching page, for
// scripts/ground-interference.sh (the ground must not slow the flight processes).
//
//   node test/hold_page.mjs --url 'http://127.0.0.1:8080/' --seconds 90
import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

const args = process.argv.slice(2);
const value = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const url = value('--url');
const seconds = Number(value('--seconds', '60'));
if (!url || !(seconds > 0)) {
  console.error("usage: node test/hold_page.mjs --url 'http://HOST:PORT/' --seconds S");
  process.exit(2);
}

const profile = mkdtempSync(path.join(tmpdir(), 'gondola-hold-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = context.pages()[0] || (await context.newPage());
  await page.goto(url);
  await page.waitForTimeout(seconds * 1000);
  const received = await page.getAttribute('#plot-az-rate', 'data-received');
  console.log(`hold_page: ${seconds} s open, az rate plot received ${received} samples`);
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
