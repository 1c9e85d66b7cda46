// Launches Debian's Chromium headless through playwright-core (no browser download), with the
// flags a closed network and a root user need, and records every console error and page error
// of the pages it opens.
import fs from 'node:fs';

// Loaded here so that a machine without it skips rather than fails (install-deps runs npm ci).
let playwright = null;
try {
  playwright = await import('playwright-core');
} catch {
  playwright = null;
}

export const CHROMIUM = process.env.MMGKIT_CHROMIUM || '/usr/bin/chromium';

// Exit status ctest reads as "skipped" (SKIP_RETURN_CODE in tests/CMakeLists.txt).
export const SKIP = 77;

export function skipUnlessChromium() {
  if (!fs.existsSync(CHROMIUM)) {
    console.log(`SKIP: no Chromium at ${CHROMIUM} (scripts/install-deps.sh installs Debian's ` +
                `chromium package; set MMGKIT_CHROMIUM to use another)`);
    process.exit(SKIP);
  }
  if (!playwright) {
    console.log('SKIP: playwright-core is not installed in tests/browser (scripts/install-deps.sh ' +
                'runs npm ci there)');
    process.exit(SKIP);
  }
}

export async function launch() {
  // playwright gives Chromium a fresh temporary profile of its own (and refuses --user-data-dir).
  const browser = await playwright.chromium.launch({
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  return {
    browser,
    async close() {
      await browser.close();
    },
  };
}

// A new page whose console errors, page errors and failed requests are collected in `errors`.
export async function openPage(browser, viewport = { width: 1280, height: 900 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  return { page, errors };
}
