// Opens impnav run views (RUN/view.html) in Debian's headless Chromium with software WebGL
// (SwiftShader) and checks that each one works offline: the page logged no console error or
// warning and raised no exception, requested nothing but itself, drew the scene (the WebGL
// canvas has enough pixels that are not the background) at #t=0, drew something else at
// #t=END (the arm moved), shows another picture from the top (a spatial run's camera presets),
// and plays (the time advances after a click on Play). A view of an arm from a file must draw
// every one of its link shapes (the collision geometry), and every view the closest-point pairs
// its data have at the end.
//
//   node check_view.mjs RUN/view.html... [--screenshot-dir DIR [--at SECONDS]] [--width PX]
//                       [--height PX]
//
// With --screenshot-dir, leaves DIR/<run>-start.png and DIR/<run>-end.png (the whole page), and
// with --at also DIR/<run>-at.png at that instant.
// Chromium: see chromium.mjs.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launchChromium } from './chromium.mjs';

const args = process.argv.slice(2);
const views = [];
let shots = null;
let at = null;
let width = 1000;
let height = 700;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--screenshot-dir') shots = args[++i];
  else if (args[i] === '--at') at = Number(args[++i]);
  else if (args[i] === '--width') width = Number(args[++i]);
  else if (args[i] === '--height') height = Number(args[++i]);
  else if (args[i].startsWith('--')) {
    console.error(`check_view: unknown option '${args[i]}'`);
    process.exit(2);
  } else views.push(path.resolve(args[i]));
}
if (views.length === 0) {
  console.error('usage: node check_view.mjs RUN/view.html... [--screenshot-dir DIR]');
  process.exit(2);
}
for (const v of views)
  if (!fs.existsSync(v)) {
    console.error(`check_view: ${v}: no such file (did the view fixture run? is view/dist/` +
                  'viewer.js built: scripts/setup.sh?)');
    process.exit(1);
  }

// What the canvas shows, from a screenshot of the page with its panels hidden (reading the WebGL
// canvas back in the page would stall the GPU and say so on the console): how many pixels are
// not the background (drawn) and, against the previous capture, how many changed. The PNG is
// decoded by the browser itself, in a blank page of its own.
let decoder = null;
async function capture(page) {
  if (!(await page.$('#view canvas'))) return { error: 'the page has no canvas' };
  await page.evaluate(() => {
    for (const id of ['info', 'bar']) {
      const e = document.getElementById(id);
      if (e) e.style.visibility = 'hidden';
    }
  });
  const png = await page.screenshot();
  await page.evaluate(() => {
    for (const id of ['info', 'bar']) {
      const e = document.getElementById(id);
      if (e) e.style.visibility = '';
    }
  });
  return decoder.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const g = document.createElement('canvas');
    g.width = img.naturalWidth;
    g.height = img.naturalHeight;
    const ctx = g.getContext('2d', { willReadFrequently: true });
    ctx.drawImage(img, 0, 0);
    const px = ctx.getImageData(0, 0, g.width, g.height).data;
    const bg = [0xf4, 0xf5, 0xf7];
    let drawn = 0;
    let changed = 0;
    const prev = window.previousPixels;
    for (let k = 0; k < px.length; k += 4) {
      if (Math.abs(px[k] - bg[0]) + Math.abs(px[k + 1] - bg[1]) + Math.abs(px[k + 2] - bg[2]) > 24)
        ++drawn;
      if (prev && Math.abs(px[k] - prev[k]) + Math.abs(px[k + 1] - prev[k + 1]) +
                  Math.abs(px[k + 2] - prev[k + 2]) > 24)
        ++changed;
    }
    window.previousPixels = px;
    return { drawn, changed: prev ? changed : null, total: px.length / 4 };
  }, png.toString('base64'));
}

const problems = [];

// One view: every check, the problems said with the run's name.
async function checkView(view, name, page) {
  const say = (p) => problems.push(`${name}: ${p}`);
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') say(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => say(`page error: ${e.message}`));
  page.on('requestfailed', (r) => say(`request failed: ${r.url()}: ${r.failure()?.errorText}`));
  const url = pathToFileURL(view).href;
  page.on('request', (r) => {
    const u = r.url().split('#')[0];
    if (u !== url && !u.startsWith('data:') && !u.startsWith('blob:'))
      say(`requested something besides the page (it must be whole and offline): ${r.url()}`);
  });

  await page.goto(`${url}#t=0`, { waitUntil: 'load', timeout: 60000 });
  try {
    await page.waitForFunction(() => document.body.dataset.ready === '1' ||
                                     (window.impnavView && window.impnavView.error),
                               null, { timeout: 60000 });
  } catch (e) {
    say(`never became ready: ${e.message}`);
    return;
  }
  const state = await page.evaluate(() => ({ ...window.impnavView }));
  if (state.error) {
    say(`the page failed: ${state.error}`);
    return;
  }
  if (state.time !== 0) say(`#t=0 shows t = ${state.time}`);
  const links = await page.evaluate(() => {
    const d = JSON.parse(document.getElementById('impnav-run').textContent);
    return d.links ? d.links.length : 0;
  });
  if (state.links !== links) say(`${state.links} link shapes drawn of the run's ${links}`);
  await decoder.evaluate(() => { window.previousPixels = null; });
  const start = await capture(page);
  if (start.error) say(start.error);
  else if (start.drawn < 0.005 * start.total)
    say(`the canvas is (nearly) blank at t = 0: ${start.drawn} of ${start.total} pixels drawn`);
  if (shots) await page.screenshot({ path: path.join(shots, `${name}-start.png`) });

  // The end, through the address as a user would link it.
  const end = state.duration;
  await page.evaluate((t) => { window.location.hash = `t=${t}`; }, end);
  await page.waitForFunction((t) => Math.abs(window.impnavView.time - t) < 1e-9, end,
                             { timeout: 20000 });
  const last = await capture(page);
  if (last.error) say(last.error);
  else {
    if (last.drawn < 0.005 * last.total)
      say(`the canvas is (nearly) blank at t = ${end}: ${last.drawn} pixels drawn`);
    if (last.changed < 200)
      say(`nothing moved between t = 0 and t = ${end}: ${last.changed} pixels changed`);
  }
  // The closest-point pairs of the last frame are drawn (a line each).
  const pairs = await page.evaluate(() => {
    const d = JSON.parse(document.getElementById('impnav-run').textContent);
    const p = d.pairs[d.frames - 1] || [];
    return { want: Math.floor(p.length / (2 * d.dim)), shown: window.impnavView.pairs };
  });
  if (pairs.shown !== pairs.want)
    say(`${pairs.shown} closest-point pairs drawn at the end, the data have ${pairs.want}`);
  const clock = (await page.$('#clock')) ? await page.textContent('#clock') : '';
  if (!clock.includes(end.toFixed(end >= 100 ? 1 : 2)))
    say(`the clock does not show the end time ${end}: '${clock}'`);
  if (shots) await page.screenshot({ path: path.join(shots, `${name}-end.png`) });

  if (shots && at !== null) {
    await page.evaluate((t) => { window.location.hash = `t=${t}`; }, at);
    await page.waitForFunction((t) => Math.abs(window.impnavView.time - t) < 1e-9,
                               Math.min(at, end), { timeout: 20000 });
    await page.screenshot({ path: path.join(shots, `${name}-at.png`) });
  }

  // A spatial run's camera presets: the top view is another picture.
  if (await page.$('#camera')) {
    await page.selectOption('#camera', 'top');
    const top = await capture(page);
    if (!top.error && top.changed < 200)
      say(`the top view looks like the start view: ${top.changed} pixels changed`);
    await page.selectOption('#camera', 'home');
  }

  // Play from the start: the time advances.
  await page.evaluate(() => { window.location.hash = 't=0'; });
  await page.waitForFunction(() => window.impnavView.time === 0, null, { timeout: 20000 });
  try {
    await page.click('#play', { timeout: 5000 });
    await page.waitForFunction(() => window.impnavView.time > 0.05, null, { timeout: 20000 });
  } catch (e) {
    say('Play does not advance the time');
  }
  const meta = await page.evaluate(() => ({ frames: window.impnavView.frames,
                                            title: document.title }));
  console.log(`check_view: ${name}: "${meta.title}", ${meta.frames} frames, ` +
              (links ? `${links} link shapes, ` : '') +
              (pairs.want ? `${pairs.want} pairs at the end, ` : '') +
              `${(fs.statSync(view).size / 1e6).toFixed(2)} MB; pixels drawn ${start.drawn} ` +
              `at t=0, ${last.drawn} at t=${end}, ${last.changed} changed`);
  }

// WebGL without a GPU: ANGLE on SwiftShader, Chromium's software Vulkan, as the GPU. Not
// --disable-gpu: then the software compositor reads every WebGL frame back and the driver
// warns on the console ("GPU stall due to ReadPixels").
const browser = await launchChromium('check_view', ['--disable-quic', '--use-gl=angle',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader']);
try {
  decoder = await browser.newPage();
  for (const view of views) {
    const name = path.basename(path.dirname(view));
    const page = await browser.newPage({ viewport: { width, height } });
    try {
      await checkView(view, name, page);
    } catch (e) {
      problems.push(`${name}: the check stopped: ${e.message.split('\n')[0]}`);
    }
    await page.close();
  }
} finally {
  await browser.close();
}

if (problems.length) {
  for (const p of problems) console.error(`check_view: ${p}`);
  process.exit(1);
}
console.log(`check_view: OK (${views.length} views)`);
