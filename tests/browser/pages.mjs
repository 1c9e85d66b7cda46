// The report and the poster as a reader sees them: `mmgkit standard kvlcc2` and `mmgkit poster
// kvlcc2` (SVG and PDF) are run into a fresh folder, the pages are opened in headless Chromium,
// and every figure and table is checked to be there and not empty; screenshots are kept.
//
//   node pages.mjs MMGKIT_BINARY SCREENSHOT_DIR
//
// One line per check; exit 0 if all pass, 1 if any fails (all failures listed), 77 (skip) without
// Chromium or playwright-core.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import zlib from 'node:zlib';

import * as lib from './browser.mjs';

lib.skipUnlessChromium();

const [binary, screenshotDir] = process.argv.slice(2);
if (!binary || !screenshotDir) {
  console.error('usage: node pages.mjs MMGKIT_BINARY SCREENSHOT_DIR');
  process.exit(2);
}

// The figures the report must show whatever else it shows (the standard set of
// apps/report.h: turns, the four zig-zags, the crash stop, the spiral, the time histories).
const REQUIRED_FIGURES = [
  'turning.svg', 'zigzag_10_starboard_first.svg', 'zigzag_10_port_first.svg',
  'zigzag_20_starboard_first.svg', 'zigzag_20_port_first.svg', 'stop_full_astern.svg',
  'spiral.svg', 'histories.svg',
];
const REQUIRED_TABLES = ['particulars', 'coefficients', 'turning', 'zigzag', 'stopping', 'spiral',
                         'imo'];

// A data curve must span at least this fraction of the figure's diagonal: the shortest curve
// of the report (the crash stop's track) spans ~37 %, the poster's turning tracks (eight panels
// on an A3 page) ~11 %; a curve collapsed to a point or a few pixels stays far under.
const MIN_CURVE_SPAN = 0.05;
// ... and have this many points: frames and boxes (Cairo's poster draws them as 4-5 point paths),
// grid lines, legend swatches and the 8-point ship outlines are not data curves.
const MIN_CURVE_POINTS = 10;
// A screenshot is blank if the variance of its luminance (0..255) is at most this. One percent
// of black pixels on white gives ~640, thin axes alone give a few hundred; a uniform image 0.
const MIN_VARIANCE = 25;
const COMMAND_TIMEOUT_MS = 180_000;

const results = [];
function check(name, ok, detail = '') {
  results.push({ name, ok, detail });
  console.log(`${ok ? 'PASS' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
  return ok;
}
// Runs `fn`; an exception fails the check `name` instead of stopping the test.
async function guarded(name, fn) {
  try {
    return await fn();
  } catch (e) {
    check(name, false, `threw: ${e.stack || e}`);
    return undefined;
  }
}

function run(args) {
  const r = spawnSync(binary, args, { encoding: 'utf8', timeout: COMMAND_TIMEOUT_MS });
  const out = `${r.stdout || ''}${r.stderr || ''}`.trim();
  const tail = out.split('\n').slice(-3).join(' | ');
  if (r.error) return { ok: false, detail: `${r.error.message}` };
  if (r.status !== 0) {
    return { ok: false, detail: `exit ${r.status ?? 'signal ' + r.signal}: ${tail}` };
  }
  return { ok: true, detail: 'exit 0' };
}

// --- PNG decoding (8-bit, non-interlaced, as Chromium writes screenshots) -----------------------

function decodePng(buf) {
  const sig = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  if (!buf.subarray(0, 8).equals(sig)) throw new Error('not a PNG');
  let pos = 8, width = 0, height = 0, depth = 0, colorType = 0, interlace = 0;
  const idat = [];
  let palette = null;
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('latin1', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      depth = data[8];
      colorType = data[9];
      interlace = data[12];
    } else if (type === 'PLTE') {
      palette = data;
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + len;
  }
  const channels = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 }[colorType];
  if (depth !== 8 || interlace !== 0 || !channels) {
    throw new Error(`unsupported PNG: depth ${depth}, colour type ${colorType}, ` +
                    `interlace ${interlace}`);
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const bpp = channels, stride = width * bpp;
  const px = Buffer.alloc(height * stride);
  // Undo the per-row filters (PNG specification, section 9).
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const src = y * (stride + 1) + 1, dst = y * stride, up = dst - stride;
    for (let i = 0; i < stride; ++i) {
      const a = i >= bpp ? px[dst + i - bpp] : 0;
      const b = y > 0 ? px[up + i] : 0;
      const c = i >= bpp && y > 0 ? px[up + i - bpp] : 0;
      let pred = 0;
      if (filter === 1) pred = a;
      else if (filter === 2) pred = b;
      else if (filter === 3) pred = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      px[dst + i] = (raw[src + i] + pred) & 0xff;
    }
  }
  // Luminance per pixel (Rec. 601 weights), alpha composited on white.
  const lum = new Float64Array(width * height);
  for (let k = 0; k < width * height; ++k) {
    let r, g, b, alpha = 255;
    const o = k * bpp;
    if (colorType === 0 || colorType === 4) {
      r = g = b = px[o];
      if (colorType === 4) alpha = px[o + 1];
    } else if (colorType === 3) {
      r = palette[3 * px[o]];
      g = palette[3 * px[o] + 1];
      b = palette[3 * px[o] + 2];
    } else {
      r = px[o];
      g = px[o + 1];
      b = px[o + 2];
      if (colorType === 6) alpha = px[o + 3];
    }
    const l = 0.299 * r + 0.587 * g + 0.114 * b;
    lum[k] = (l * alpha + 255 * (255 - alpha)) / 255;
  }
  return { width, height, lum };
}

function pngVariance(file) {
  const { width, height, lum } = decodePng(fs.readFileSync(file));
  let sum = 0, sum2 = 0;
  for (const v of lum) {
    sum += v;
    sum2 += v * v;
  }
  const n = lum.length || 1, mean = sum / n;
  return { width, height, variance: sum2 / n - mean * mean };
}

function checkNotBlank(name, file) {
  const { width, height, variance } = pngVariance(file);
  check(name, width > 0 && height > 0 && variance > MIN_VARIANCE,
        `${path.basename(file)} ${width}x${height} px, luminance variance ${variance.toFixed(1)} ` +
            `(blank if <= ${MIN_VARIANCE})`);
}

// --- SVG curves ---------------------------------------------------------------------------------

// The points of a path made of moveto/lineto only (data curves); null for any other path (the
// grid and tick marks use H/V, the legend swatches h: they are not data).
function pathPoints(d) {
  const tokens = d.match(/[A-Za-z]|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/g) || [];
  const pts = [];
  let cmd = '', x = 0, y = 0;
  for (let i = 0; i < tokens.length;) {
    if (/[A-Za-z]/.test(tokens[i])) {
      cmd = tokens[i++];
      if (cmd === 'Z' || cmd === 'z') continue;
      if (!'MLml'.includes(cmd)) return null;
      continue;
    }
    if (i + 1 >= tokens.length || /[A-Za-z]/.test(tokens[i + 1])) return null;
    const a = Number(tokens[i]), b = Number(tokens[i + 1]);
    i += 2;
    if (cmd === 'm' || cmd === 'l') {
      x += a;
      y += b;
    } else {
      x = a;
      y = b;
    }
    pts.push([x, y]);
  }
  return pts;
}

// The data curves of an SVG document, each with its bounding box, and the document's size.
function svgCurves(text) {
  const root = text.match(/<svg\b[^>]*>/);
  let w = 0, h = 0;
  if (root) {
    const vb = root[0].match(/viewBox="\s*[-\d.e]+[\s,]+[-\d.e]+[\s,]+([-\d.e]+)[\s,]+([-\d.e]+)/);
    const wa = root[0].match(/\bwidth="([\d.]+)/), ha = root[0].match(/\bheight="([\d.]+)/);
    w = vb ? Number(vb[1]) : wa ? Number(wa[1]) : 0;
    h = vb ? Number(vb[2]) : ha ? Number(ha[1]) : 0;
  }
  const curves = [];
  for (const m of text.matchAll(/<(path|polyline)\b([^>]*)>/g)) {
    const attr = m[1] === 'path' ? / d="([^"]*)"/.exec(m[2]) : / points="([^"]*)"/.exec(m[2]);
    if (!attr) continue;
    const pts = m[1] === 'path' ? pathPoints(attr[1]) : pathPoints('M' + attr[1]);
    const finite = pts && pts.every(([a, b]) => Number.isFinite(a) && Number.isFinite(b));
    if (!finite || pts.length < MIN_CURVE_POINTS) {
      continue;
    }
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    const bw = Math.max(...xs) - Math.min(...xs), bh = Math.max(...ys) - Math.min(...ys);
    curves.push({ n: pts.length, w: bw, h: bh, span: Math.hypot(bw, bh) });
  }
  return { width: w, height: h, curves };
}

function checkSvgHasCurve(name, file) {
  if (!fs.existsSync(file)) return check(name, false, `${file} does not exist`);
  const { width, height, curves } = svgCurves(fs.readFileSync(file, 'utf8'));
  const diag = Math.hypot(width, height);
  if (!(diag > 0)) return check(name, false, 'no width/height or viewBox on <svg>');
  const best = curves.reduce((a, c) => (!a || c.span > a.span ? c : a), null);
  if (!best) {
    return check(name, false,
                 `no <polyline> or moveto/lineto <path> of ${MIN_CURVE_POINTS}+ points`);
  }
  return check(name, best.span > MIN_CURVE_SPAN * diag,
               `${curves.length} curves, widest ${best.n} points over ${best.w.toFixed(0)}x` +
                   `${best.h.toFixed(0)} px = ${(100 * best.span / diag).toFixed(0)} % of the ` +
                   `${width}x${height} diagonal (needs > ${100 * MIN_CURVE_SPAN} %)`);
}

// --- the pages ----------------------------------------------------------------------------------

async function checkReport(browser, dir, { name = 'report', figures = REQUIRED_FIGURES,
                                           tables = REQUIRED_TABLES } = {}) {
  const html = path.join(dir, 'report.html');
  if (!check(`${name}: report.html written`, fs.existsSync(html), html)) return;
  const { page, errors } = await lib.openPage(browser);
  try {
    await page.goto(pathToFileURL(html).href, { waitUntil: 'load', timeout: 60_000 });
    // Every image decoded (or failed) before it is looked at.
    await page.evaluate(
        () => Promise.all([...document.images].map((i) => i.decode().catch(() => {}))));

    const imgs = await page.evaluate(() => [...document.images].map((i) => {
      const r = i.getBoundingClientRect();
      return { src: i.getAttribute('src'), complete: i.complete, naturalWidth: i.naturalWidth,
               w: r.width, h: r.height };
    }));
    check(`${name} has figures`, imgs.length > 0, `${imgs.length} <img>`);
    const shown = new Set(imgs.map((i) => path.basename(i.src || '')));
    const missing = figures.filter((f) => !shown.has(f));
    check(`${name} shows every required figure`, missing.length === 0,
          missing.length ? `missing ${missing.join(', ')}` : figures.join(', '));
    for (const f of missing) {
      checkSvgHasCurve(`figure ${f} (not in the page) file`, path.join(dir, f));
    }

    for (const [k, img] of imgs.entries()) {
      const label = `${name} figure ${img.src}`;
      check(`${label} loaded`, img.complete && img.naturalWidth > 0 && img.w > 0 && img.h > 0,
            `complete ${img.complete}, naturalWidth ${img.naturalWidth}, shown ` +
                `${img.w.toFixed(0)}x${img.h.toFixed(0)} px`);
      if (img.src && !/^[a-z]+:/i.test(img.src) && img.src.endsWith('.svg')) {
        checkSvgHasCurve(`${label} has a data curve`, path.join(dir, img.src));
      }
      await guarded(`${label} screenshot`, async () => {
        const stem = path.basename(img.src || `img${k}`).replace(/\.[^.]*$/, '');
        const file = path.join(screenshotDir, `${name}_${stem}.png`);
        // The image alone: its caption would make a blank figure look drawn.
        const el = page.locator('img').nth(k);
        await el.scrollIntoViewIfNeeded();
        await el.screenshot({ path: file });
        checkNotBlank(`${label} screenshot not blank`, file);
      });
    }

    const found = await page.evaluate((ids) => ids.map((id) => {
      const el = document.getElementById(id);
      if (!el) return { id, found: false };
      const table = el.tagName === 'TABLE' ? el : el.querySelector('table');
      if (!table) return { id, found: true, table: false };
      const rows = [...table.rows].filter((r) => r.querySelector('td'));
      const text = (r) => [...r.cells].map((c) => c.textContent.trim()).join(' | ');
      return { id, found: true, table: true, rows: rows.map(text) };
    }), tables);
    for (const t of found) {
      check(`${name} table #${t.id}`, t.found && t.table && t.rows.length > 0,
            !t.found ? 'no element with this id' : !t.table ? 'the element holds no <table>'
                                                             : `${t.rows.length} data rows`);
    }
    const imo = found.find((t) => t.id === 'imo');
    if (imo?.table) {
      const row = imo.rows.find((r) => /stopping|track reach/i.test(r));
      check('table #imo has a stopping criterion', !!row,
            row ? row.replace(/\s+/g, ' ') : 'no row mentions "stopping" or "track reach"');
    }

    await page.screenshot({ path: path.join(screenshotDir, `${name}.png`), fullPage: true });
    checkNotBlank(`${name} page screenshot not blank`, path.join(screenshotDir, `${name}.png`));
  } finally {
    check(`${name} loads without console errors, page errors or failed requests`,
          errors.length === 0, errors.length ? errors.join('; ') : 'none');
    await page.close();
  }
}

async function checkPosterSvg(browser, file) {
  if (!check('poster.svg written', fs.existsSync(file), file)) return;
  checkSvgHasCurve('poster.svg has a data curve', file);
  const { page, errors } = await lib.openPage(browser);
  try {
    await page.goto(pathToFileURL(file).href, { waitUntil: 'load', timeout: 60_000 });
    const size = await page.evaluate(() => {
      const r = document.documentElement.getBoundingClientRect();
      return { tag: document.documentElement.tagName, w: r.width, h: r.height };
    });
    check('poster.svg renders with a size', size.tag.toLowerCase() === 'svg' && size.w > 0 &&
              size.h > 0, `<${size.tag}> ${size.w.toFixed(0)}x${size.h.toFixed(0)} px`);
    // A fullPage screenshot of an SVG document never completes in headless Chromium (playwright
    // waits for page metrics an SVG root does not give); the viewport sized to the poster does.
    if (size.w > 0 && size.h > 0) {
      await page.setViewportSize({ width: Math.ceil(size.w), height: Math.ceil(size.h) });
    }
    const shot = path.join(screenshotDir, 'poster.png');
    await page.screenshot({ path: shot });
    checkNotBlank('poster screenshot not blank', shot);
  } finally {
    check('poster.svg loads without console errors, page errors or failed requests',
          errors.length === 0, errors.length ? errors.join('; ') : 'none');
    await page.close();
  }
}

function checkPosterPdf(file) {
  if (!check('poster.pdf written', fs.existsSync(file), file)) return;
  const head = fs.readFileSync(file).subarray(0, 5).toString('latin1');
  check('poster.pdf starts with %PDF', head.startsWith('%PDF'), JSON.stringify(head));
  const r = spawnSync('pdfinfo', [file], { encoding: 'utf8' });
  if (r.error) return check('pdfinfo reads poster.pdf', false, r.error.message);
  const pages = /^Pages:\s*(\d+)/m.exec(r.stdout || '');
  check('poster.pdf has 1 page (pdfinfo)', r.status === 0 && pages?.[1] === '1',
        r.status !== 0 ? `pdfinfo exit ${r.status}: ${(r.stderr || '').trim()}`
                       : `Pages: ${pages?.[1] ?? '?'}`);
}

// --- main ---------------------------------------------------------------------------------------

fs.mkdirSync(screenshotDir, { recursive: true });
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'mmgkit-pages-'));
const reportDir = path.join(tmp, 'report');
const posterSvg = path.join(tmp, 'poster.svg'), posterPdf = path.join(tmp, 'poster.pdf');

const std = run(['standard', 'kvlcc2', '-o', reportDir]);
check('mmgkit standard kvlcc2', std.ok, std.detail);
const psvg = run(['poster', 'kvlcc2', '-o', posterSvg]);
check('mmgkit poster kvlcc2 -o poster.svg', psvg.ok, psvg.detail);
const ppdf = run(['poster', 'kvlcc2', '-o', posterPdf]);
// A scenario run's report (mmgkit run --report): the berthing, with banks, depth and thrusters.
const scenarioDir = path.join(tmp, 'scenario');
const srun = run(['run', 'berthing', '--report', scenarioDir]);
check('mmgkit run berthing --report', srun.ok, srun.detail);
check('mmgkit poster kvlcc2 -o poster.pdf', ppdf.ok, ppdf.detail);

let launched = null;
try {
  launched = await lib.launch();
} catch (e) {
  check('Chromium starts', false, e.message.split('\n')[0]);
}
if (launched) {
  try {
    await guarded('report', () => checkReport(launched.browser, reportDir));
    await guarded('scenario report', () => checkReport(launched.browser, scenarioDir, {
      name: 'scenario_report', figures: ['chart.svg', 'histories.svg', 'clearances.svg'],
      tables: ['events', 'particulars', 'coefficients'],
    }));
    await guarded('poster.svg', () => checkPosterSvg(launched.browser, posterSvg));
  } finally {
    await launched.close();
  }
}
await guarded('poster.pdf', () => checkPosterPdf(posterPdf));

const failed = results.filter((r) => !r.ok);
console.log(`\n${results.length - failed.length} of ${results.length} checks passed; screenshots ` +
            `in ${screenshotDir}`);
if (failed.length) {
  console.log(`FAILED (${failed.length}):`);
  for (const f of failed) console.log(`  - ${f.name}${f.detail ? ': ' + f.detail : ''}`);
  console.log(`outputs kept in ${tmp}`);
  process.exit(1);
}
fs.rmSync(tmp, { recursive: true, force: true });
process.exit(0);
