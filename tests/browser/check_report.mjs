// Renders an impnav report (index.html) in Debian's headless Chromium and checks that it is
// whole: every <img> loaded (naturalWidth > 0), every relative link and anchor points at
// something, the page logged no console error or warning and raised no exception, no request
// failed, and nothing was fetched from anywhere but the disk.
//
//   node check_report.mjs REPORT/index.html [--screenshot FILE.png] [--width PX]
//
// Chromium: see chromium.mjs.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launchChromium } from './chromium.mjs';

const args = process.argv.slice(2);
let index = null;
let screenshot = null;
let width = 1400;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--screenshot') screenshot = args[++i];
  else if (args[i] === '--width') width = Number(args[++i]);
  else if (index === null) index = args[i];
  else {
    console.error(`check_report: unexpected argument '${args[i]}'`);
    process.exit(2);
  }
}
if (!index) {
  console.error('usage: node check_report.mjs REPORT/index.html [--screenshot FILE.png]');
  process.exit(2);
}
index = path.resolve(index);
if (!fs.existsSync(index)) {
  console.error(`check_report: ${index}: no such file (did the report fixture run?)`);
  process.exit(1);
}

const problems = [];
const browser = await launchChromium('check_report', ['--disable-gpu']);
try {
  const page = await browser.newPage({ viewport: { width, height: 1000 } });
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning')
      problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) =>
    problems.push(`request failed: ${r.url()}: ${r.failure()?.errorText ?? '?'}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith('file:') && !u.startsWith('data:'))
      problems.push(`request to the network (the report must work offline): ${u}`);
  });

  await page.goto(pathToFileURL(index).href, { waitUntil: 'load', timeout: 60000 });
  // Every image has finished (loaded or failed) once 'load' fired; wait for decoding anyway.
  await page.waitForFunction(() => [...document.images].every((i) => i.complete),
                             null, { timeout: 60000 });

  const images = await page.$$eval('img', (els) =>
    els.map((e) => ({ src: e.getAttribute('src'), w: e.naturalWidth, h: e.naturalHeight })));
  if (images.length === 0) problems.push('the page shows no picture at all');
  for (const img of images)
    if (!(img.w > 0 && img.h > 0)) problems.push(`picture did not load: ${img.src}`);

  const links = await page.$$eval('a[href]', (els) => els.map((e) => e.getAttribute('href')));
  const ids = new Set(await page.$$eval('[id]', (els) => els.map((e) => e.id)));
  const dir = path.dirname(index);
  for (const href of links) {
    if (href.startsWith('#')) {
      if (!ids.has(decodeURIComponent(href.slice(1)))) problems.push(`dangling anchor ${href}`);
    } else if (/^[a-z][a-z0-9+.-]*:/i.test(href) || href.startsWith('/')) {
      problems.push(`link is not relative to the report: ${href}`);
    } else if (!fs.existsSync(path.join(dir, decodeURIComponent(href)))) {
      problems.push(`link to a missing file: ${href}`);
    }
  }

  const title = await page.title();
  if (!title) problems.push('the page has no title');
  const rows = await page.$$eval('table.summary tbody tr', (els) => els.length);
  const sections = await page.$$eval('section.figure', (els) => els.length);
  if (rows === 0 || rows !== sections)
    problems.push(`summary table has ${rows} rows for ${sections} figure sections`);

  if (screenshot) await page.screenshot({ path: screenshot, fullPage: true });
  console.log(`check_report: ${index}: "${title}", ${sections} figures, ${images.length} ` +
              `pictures, ${links.length} links`);
} finally {
  await browser.close();
}

if (problems.length) {
  for (const p of problems) console.error(`check_report: ${p}`);
  process.exit(1);
}
console.log('check_report: OK');
