// End-to-end test of `mmgkit serve` in headless Chromium: the page loads without console errors
// and draws its chart and every time history; a rudder order given through the page turns the
// ship the ordered way (on the page and in /api/state); thruster and tug readouts follow orders
// given by another client; a refused order shows the server's error
// text; the order log saved through the page, replayed by `mmgkit run --exact`, gives the live
// track byte for byte; the server outlives the page.
//   node serve_e2e.mjs MMGKIT_BINARY SCREENSHOT_DIR      (exit 0 pass, 1 fail, 77 skip)
// The scenario is data/scenarios/berthing.yaml: of the bundled ones it has the most for the page
// to show (a bank with its land side, depth contours from its depth grid, two thrusters and a
// tug, under-keel and bank clearances) and a slow ship, so the x50 run stays short.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { skipUnlessChromium, launch, openPage } from './browser.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const REPO = path.resolve(HERE, '..', '..');
const SCENARIO = path.join(REPO, 'data', 'scenarios', 'berthing.yaml');
// Heading change asked of the hard-over turn: far above the heading's wander under the
// scenario's autopilot (well under 1 deg), and reached long before the scenario ends (1500 s):
// the S-175 in 14 m of water (h/d 1.65) turns slowly at low speed; with the revolutions doubled
// to 40 rpm (ENGINE_RPM) and hard to starboard she has turned 15 deg within about 1.5 simulated
// minutes (at 20 rpm, the scenario's, about 200 s).
const TURN_DEG = 15;
const ENGINE_RPM = 40;

const [binary, shotDir] = process.argv.slice(2);
if (!binary || !shotDir) {
  console.log('usage: node serve_e2e.mjs MMGKIT_BINARY SCREENSHOT_DIR');
  process.exit(1);
}
skipUnlessChromium();
fs.mkdirSync(shotDir, { recursive: true });
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'mmgkit-serve-e2e-'));

const failures = [];
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
  return ok;
}
class Fatal extends Error {}
function must(ok, what) { if (!check(ok, what)) throw new Fatal(what); }
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const signedDiff = (a, b) => ((a - b + 540) % 360) - 180;   // a - b in (-180, 180]

// ---------------------------------------------------------------- the server
function startServer() {
  const child = spawn(binary, ['serve', SCENARIO, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '', err = '';
  child.stderr.on('data', (d) => { err += d; });
  const url = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no URL on stdout within 30 s; stdout: ${out} stderr: ${err}`)), 30000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = /mmgkit serve: (http:\/\/\S+)/.exec(out);
      if (m) { clearTimeout(timer); resolve(m[1].endsWith('/') ? m[1] : m[1] + '/'); }
    });
    child.on('exit', (code, sig) => { clearTimeout(timer); reject(new Error(`server exited (${code ?? sig}) before printing its URL; stderr: ${err}`)); });
  });
  return { child, url, stderr: () => err };
}

async function api(base, p, body) {
  const r = await fetch(new URL(p, base), body === undefined ? {} :
    { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  const text = await r.text();
  let json = null;
  try { json = JSON.parse(text); } catch { /* not JSON */ }
  return { status: r.status, json, text };
}
async function lastSample(base) {
  const first = await api(base, '/api/state?since=0');
  const n = first.json.samples_total;
  const tail = await api(base, `/api/state?since=${Math.max(0, n - 1)}`);
  const s = tail.json.samples;
  return { state: tail.json, sample: s.length ? s[s.length - 1] : first.json.samples.at(-1) };
}

// ---------------------------------------------------------------- the page
// Pixel statistics of every canvas: the grey-level variance (0 for a blank canvas) and the
// number of pixels of the colours only the data are drawn in: the ship's orange on the chart,
// the blue of the solid curve (and its end dot) inside a history panel's plot area (data-plot:
// left, top, width, height in CSS pixels; the panel's present value is written in the same blue
// above it, outside that area).
async function canvasStats(page) {
  return page.evaluate(() => {
    const out = {};
    const one = (c) => {
      const ctx = c.getContext('2d');
      const { data } = ctx.getImageData(0, 0, c.width, c.height);
      const k2 = c.width / c.clientWidth;
      const [pl, pt, pw, ph] = (c.dataset.plot || `0,0,${c.clientWidth},${c.clientHeight}`).split(',').map((v) => Number(v) * k2);
      let s = 0, s2 = 0, ship = 0, curve = 0;
      const n = data.length / 4;
      for (let k = 0; k < data.length; k += 4) {
        const r = data[k], g = data[k + 1], b = data[k + 2];
        const y = 0.299 * r + 0.587 * g + 0.114 * b;
        s += y; s2 += y * y;
        if (r - b > 100 && g > 60 && g < 200) ship++;   // rgba(230,120,20) fill
        const px = (k / 4) % c.width, py = Math.floor(k / 4 / c.width);
        if (b - r > 60 && b > 120 && px > pl + 1 && px < pl + pw - 1 && py > pt + 1 && py < pt + ph - 1) curve++;  // #1f5fa8
      }
      return { w: c.width, h: c.height, variance: s2 / n - (s / n) ** 2, ship, curve };
    };
    out.chart = one(document.getElementById('chart'));
    for (const c of document.querySelectorAll('#histories canvas')) out[c.dataset.series] = one(c);
    return out;
  });
}
const shownHeading = (page) => page.$eval('#status-heading', (e) => Number(e.dataset.value));
const shownTime = (page) => page.$eval('#status-time', (e) => Number(e.dataset.value));

async function loadPage(browser, url) {
  const { page, errors } = await openPage(browser, { width: 1280, height: 800 });
  await page.goto(url);
  await page.waitForFunction(() => document.querySelectorAll('#histories canvas').length >= 6 &&
    document.getElementById('status-time').dataset.value !== undefined &&
    document.getElementById('status-heading').dataset.value !== undefined, null, { timeout: 15000 });
  await sleep(400);    // a few animation frames: everything drawn
  return { page, errors };
}

// A relative ship path in the saved log refers to the scenario's folder: the copy in `dir`
// gets a link to the same file.
function linkRelativeShip(logFile) {
  const text = fs.readFileSync(logFile, 'utf8');
  const m = /^ship:\s*(?:"([^"]+)"|'([^']+)'|(\S+))\s*(#.*)?$/m.exec(text);
  const ship = m && (m[1] || m[2] || m[3]);
  if (!ship || path.isAbsolute(ship)) return;
  const target = path.resolve(path.dirname(logFile), ship);
  if (fs.existsSync(target)) return;
  fs.mkdirSync(path.dirname(target), { recursive: true });
  fs.symlinkSync(path.resolve(path.dirname(SCENARIO), ship), target);
}

function firstDifference(a, b) {
  const la = a.split('\n'), lb = b.split('\n');
  for (let k = 0; k < Math.max(la.length, lb.length); ++k) {
    if (la[k] !== lb[k]) return `line ${k + 1}:\n  live:   ${la[k] ?? '(none)'}\n  replay: ${lb[k] ?? '(none)'}`;
  }
  return null;
}

// ---------------------------------------------------------------- the test
const server = startServer();
let session = null;
try {
  const base = await server.url;
  console.log(`server at ${base}`);
  const scenario = (await api(base, '/api/scenario')).json;
  must(scenario && scenario.ship && Array.isArray(scenario.ship.outline), '/api/scenario answers with the ship');
  session = await launch();
  let { page, errors } = await loadPage(session.browser, base);

  // 1. Loaded and drawn.
  const series = await page.$$eval('#histories canvas', (cs) => cs.map((c) => c.dataset.series));
  const expected = ['speed', 'heading', 'rot', 'rudder', 'rpm', 'roll', 'ukc', 'bank'];
  check(expected.every((s) => series.includes(s)), `history panels ${series.join(', ')} include ${expected.join(', ')}`);
  const st0 = await canvasStats(page);
  check(st0.chart.variance > 1 && st0.chart.ship > 20,
        `chart drawn (grey variance ${st0.chart.variance.toFixed(1)}, ${st0.chart.ship} pixels of the ship)`);
  for (const s of series) {
    check(st0[s].variance > 1, `panel ${s} drawn at the start (grey variance ${st0[s].variance.toFixed(1)})`);
  }
  const telegraph = await page.$$eval('#telegraph button[data-order]', (bs) => bs.map((b) => b.dataset.order));
  check(telegraph.length === scenario.telegraph.length && scenario.telegraph.every((n) => telegraph.includes(n)),
        `telegraph buttons [${telegraph.join(', ')}] are the scenario's [${scenario.telegraph.join(', ')}]`);
  await page.screenshot({ path: path.join(shotDir, 'serve_start.png') });

  // 1b. Thruster and tug orders given by another client (not this page): the page's readouts
  // follow the levels in force from /api/state. Small orders, reached in a few seconds at x1
  // (the bow thruster 10 s to full, s175.yaml; the tug 40 t in 30 s, berthing.yaml), then
  // released.
  const readout = (sel) => page.$eval(sel, (e) => e.textContent);
  const bowVal = '#thrusters .device[data-thruster="bow"] .val';
  const tugVal = '#tugs .device[data-tug="aft tug"] .val';
  check((await readout(tugVal)) === 'released' && (await readout(bowVal)) === '0 %', 'thruster and tug readouts at rest at the start');
  const o1 = await api(base, '/api/order', { thruster: 'bow', thrust_percent: 20 });
  const o2 = await api(base, '/api/order', { tug: 'aft tug', force_t: 2, direction_deg: 90 });
  must(o1.status === 200 && o2.status === 200, `thruster and tug orders from another client accepted (${o1.text} ${o2.text})`);
  const shown = async (sel, text) => page.waitForFunction(([q, t]) => document.querySelector(q).textContent === t,
    [sel, text], { timeout: 15000 }).then(() => true, () => false);
  check(await shown(bowVal, '20 %'), `bow thruster readout follows the server to "20 %" (${await readout(bowVal)})`);
  check(await shown(tugVal, '2.0 t at 90\u00b0 ship'), `tug readout follows the server to "2.0 t at 90\u00b0 ship" (${await readout(tugVal)})`);
  await api(base, '/api/order', { thruster: 'bow', thrust_percent: 0 });
  await api(base, '/api/order', { tug: 'aft tug', force_t: 0, direction_deg: 90 });
  check(await shown(bowVal, '0 %') && await shown(tugVal, 'released'), 'readouts back at rest after the release');

  // 2. An engine order and hard to starboard through the page, run at the fastest speed-up: the
  // heading grows. The engine order by telegraph if the ship has one, else by revolutions.
  const [engineReply] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/api/order')),
    telegraph.includes('half_ahead') ? page.click('#telegraph button[data-order="half_ahead"]')
      : page.fill('#rpm-input', String(ENGINE_RPM)).then(() => page.click('#rpm-apply')),
  ]);
  check(engineReply.status() === 200, `engine order (${telegraph.includes('half_ahead') ? 'half ahead' : ENGINE_RPM + ' rpm'}) accepted (HTTP ${engineReply.status()})`);
  const h0 = await shownHeading(page);
  const rmax = scenario.ship.rudder_max_deg;
  await page.fill('#rudder-input', String(rmax));
  const [orderReply] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/api/order')),
    page.click('#rudder-apply'),
  ]);
  check(orderReply.status() === 200, `rudder ${rmax} deg accepted (HTTP ${orderReply.status()})`);
  const fastest = await page.$$eval('#speedup button[data-x]', (bs) => Math.max(...bs.map((b) => Number(b.dataset.x))));
  await page.click(`#speedup button[data-x="${fastest}"]`);
  await page.click('#run');
  let turned = false, hShown = h0;
  for (const until = Date.now() + 90000; Date.now() < until;) {
    hShown = await shownHeading(page);
    if (signedDiff(hShown, h0) > TURN_DEG) { turned = true; break; }
    await sleep(200);
  }
  const turnT = await shownTime(page);
  check(turned, `heading on the page went from ${h0.toFixed(1)} to ${hShown.toFixed(1)} deg (> ${TURN_DEG} deg to starboard) at x${fastest}, t = ${turnT} s`);
  await page.click('#pause');
  await page.waitForFunction(() => document.getElementById('status-state').textContent.startsWith('paused'), null, { timeout: 5000 });
  await sleep(300);   // the last poll after the pause
  const { state: apiState, sample: apiLast } = await lastSample(base);
  check(apiState.status === 'paused', `/api/state says paused (${apiState.status})`);
  check(signedDiff(apiLast.heading_deg, h0) > TURN_DEG, `/api/state heading ${apiLast.heading_deg.toFixed(2)} deg, > ${TURN_DEG} deg to starboard of ${h0.toFixed(1)}`);
  check(apiLast.rudder_deg > rmax - 0.5, `rudder over to starboard (${apiLast.rudder_deg.toFixed(2)} deg)`);
  const shownNow = await shownHeading(page);
  check(shownNow === apiLast.heading_deg, `page heading ${shownNow} is the server's last ${apiLast.heading_deg}`);
  const st1 = await canvasStats(page);
  check(st1.chart.variance > 1 && st1.chart.ship > 20, 'chart still drawn after the turn');
  // Over a minute and more of the 10-min window (about 290 px wide at 1280 x 800) each curve
  // covers some 30 px and more; before any data the count is 0.
  for (const s of series) {
    check(st1[s].curve > 20, `panel ${s} shows its curve after the turn (${st1[s].curve} pixels of it)`);
  }
  await page.screenshot({ path: path.join(shotDir, 'serve_turning.png') });

  // 3. A refused order: the server's error text shown on the page.
  const before = errors.length;
  await page.fill('#rudder-input', '99');
  const [badReply] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/api/order')),
    page.click('#rudder-apply'),
  ]);
  const badBody = await badReply.json().catch(() => null);
  check(badReply.status() === 400 && badBody && typeof badBody.error === 'string' && badBody.error.length > 0,
        `rudder 99 deg refused with HTTP ${badReply.status()}: ${badBody && badBody.error}`);
  await page.waitForSelector('#message:not([hidden])', { timeout: 5000 });
  const shownText = await page.$eval('#message .text', (e) => e.textContent);
  check(badBody && shownText === badBody.error, `#message shows the server's text ("${shownText}")`);
  await sleep(200);
  // Chromium logs a failed resource for the 400 it was asked to provoke; only that is allowed.
  const provoked = errors.splice(before).filter((e) => !/status of 400/.test(e));
  errors.push(...provoked);
  const thr = await api(base, '/api/order', { thruster: 'no such thruster', thrust_percent: 50 });
  check(thr.status === 400 && thr.json && /no such thruster/.test(thr.json.error || ''),
        `unknown thruster refused naming it (HTTP ${thr.status}: ${thr.json && thr.json.error})`);
  await page.screenshot({ path: path.join(shotDir, 'serve_refused.png') });

  // 4. The order log (through the page's button) and the track, both while paused.
  const tSaved = (await lastSample(base)).sample.t;
  const logFile = path.join(work, 'scenarios', 'orders.yaml');
  const liveCsv = path.join(work, 'live.csv');
  fs.mkdirSync(path.dirname(logFile), { recursive: true });
  const [dl1] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click('#save-log')]);
  await dl1.saveAs(logFile);
  const [dl2] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click('#save-track')]);
  await dl2.saveAs(liveCsv);
  check((await lastSample(base)).sample.t === tSaved, `still paused at t = ${tSaved} s while saving`);
  const logText = fs.readFileSync(logFile, 'utf8');
  check(/rudder/.test(logText) && /revolutions|telegraph/.test(logText),
        `the order log (${logText.length} bytes, ${dl1.suggestedFilename()}) has the engine and rudder orders`);
  linkRelativeShip(logFile);
  const replayCsv = path.join(work, 'replay.csv');
  const run = spawnSync(binary, ['run', logFile, '--csv', replayCsv, '--exact'], { encoding: 'utf8', timeout: 120000 });
  if (check(run.status === 0, `mmgkit run ${path.basename(logFile)} --csv --exact (exit ${run.status})`)) {
    const live = fs.readFileSync(liveCsv, 'utf8'), replay = fs.readFileSync(replayCsv, 'utf8');
    const diff = firstDifference(live, replay);
    check(diff === null && live.length > 0,
          diff ? `replay differs from the live track at ${diff}` :
                 `replay equals the live track byte for byte (${live.split('\n').length - 1} lines, ${live.length} bytes)`);
  } else {
    console.log(run.stdout, run.stderr);
  }

  // 5. No console errors on the first page; the server outlives it.
  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  await page.close();
  ({ page, errors } = await loadPage(session.browser, base));
  const tAgain = await shownTime(page);
  check(tAgain === tSaved, `a new page after the first was closed is served, at t = ${tAgain} s`);
  const n = await page.evaluate(async () => (await (await fetch('/api/state?since=0')).json()).samples_total);
  const st2 = await canvasStats(page);
  check(st2.chart.variance > 1 && st2.heading.curve > 10, `the new page draws the ${n} samples so far`);
  check(errors.length === 0, `no console errors on the new page${errors.length ? ': ' + errors.join(' | ') : ''}`);

  // 6. The server stopped: the page says so in its own words.
  server.child.kill('SIGTERM');
  await page.waitForSelector('#connection:not([hidden])', { timeout: 5000 }).then(
    () => check(true, 'a lost server is reported on the page'),
    () => check(false, 'a lost server is reported on the page'));
} catch (e) {
  failures.push(e instanceof Fatal ? e.message : String(e && e.stack || e));
  if (!(e instanceof Fatal)) console.log(`FAIL ${e && e.stack || e}`);
} finally {
  if (server.child.exitCode === null && server.child.signalCode === null) server.child.kill('SIGTERM');
  if (session) await session.close();
  fs.rmSync(work, { recursive: true, force: true });
}
if (server.stderr()) console.log(`server stderr:\n${server.stderr()}`);
console.log(failures.length ? `${failures.length} check(s) failed` : 'all checks passed');
process.exit(failures.length ? 1 : 0);
