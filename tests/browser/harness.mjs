// Shared by the browser tests and the side-by-side measurement (bench.mjs): a static server over
// dist/ and Debian's headless Chromium through playwright-core (which never downloads a browser
// itself); for the tests, also the waits on the explorer's frames, the watch on a page's errors
// and the groups of tests that share a browser.

import { createServer } from 'node:http';
import { mkdtemp, readFile, rm, stat } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { after, before } from 'node:test';
import { fileURLToPath } from 'node:url';

import { chromium } from 'playwright-core';

/** The repository's dist/ folder, or $WVP_DIST. */
export const DIST_DIR = resolve(
  process.env.WVP_DIST ?? join(fileURLToPath(new URL('.', import.meta.url)), '..', '..', 'dist'),
);

/** Debian's Chromium, or $CHROMIUM. */
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  // `WebAssembly.instantiateStreaming` insists on this type.
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
};

/** The policy the page must work under (README, "Embedding"): no inline script or style. */
export const STRICT_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

/**
 * Serves `root` on a free port of 127.0.0.1, with `headers` added to every answer.
 * @returns {Promise<{ url: string, origin: string, requests: string[], close: () => Promise<void> }>}
 */
export async function serve(root = DIST_DIR, { headers = {} } = {}) {
  const requests = [];
  const server = createServer(async (req, res) => {
    requests.push(req.url);
    try {
      const path = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
      let file = normalize(join(root, path));
      if (file !== root && !file.startsWith(root + sep)) {
        res.writeHead(403).end();
        return;
      }
      if ((await stat(file)).isDirectory()) {
        file = join(file, 'index.html');
      }
      const body = await readFile(file);
      res.writeHead(200, {
        'Content-Type': MIME_TYPES[extname(file)] ?? 'application/octet-stream',
        'Cache-Control': 'no-store',
        ...headers,
      });
      res.end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(0, '127.0.0.1', ok);
  });
  const { port } = server.address();
  return {
    url: `http://127.0.0.1:${port}/`,
    origin: `http://127.0.0.1:${port}`,
    requests,
    close: () => new Promise((ok) => server.close(() => ok())),
  };
}

/** The flags that work headless on this kind of machine (see shared/TOOLCHAIN.md). */
const CHROMIUM_ARGS = [
  '--no-sandbox',
  // No GPU: wgpu finds no WebGPU adapter and falls back to WebGL2 on SwiftShader, which renders
  // and can be screenshotted (with an unsafe WebGPU adapter the screenshot stays blank).
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/**
 * Starts headless Chromium with a new, empty profile; with `mobile`, as a phone with a touch
 * screen (`isMobile`, `hasTouch`).
 * @returns {Promise<{ context: import('playwright-core').BrowserContext, close: () => Promise<void> }>}
 */
export async function launch({ width = 1280, height = 800, mobile = false } = {}) {
  const profile = await mkdtemp(join(tmpdir(), 'wvp-chromium-'));
  try {
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM,
      headless: true,
      args: CHROMIUM_ARGS,
      viewport: { width, height },
      deviceScaleFactor: 1,
      ...(mobile && { hasTouch: true, isMobile: true }),
    });
    return {
      context,
      close: async () => {
        await context.close();
        await rm(profile, { recursive: true, force: true });
      },
    };
  } catch (err) {
    await rm(profile, { recursive: true, force: true });
    throw err;
  }
}

/**
 * Waits until the explorer has rendered its first frame; returns `window.wvp.firstFrameMs`.
 * Throws at once when the page shows its failure message instead.
 */
export async function waitForFirstFrame(page, timeout = 30_000) {
  const handle = await page.waitForFunction(
    () =>
      (typeof window.wvp?.firstFrameMs === 'number' && window.wvp.firstFrameMs) ||
      document.querySelector('#wvp-status[role="alert"]')?.innerText,
    undefined,
    { timeout, polling: 50 },
  );
  const result = await handle.jsonValue();
  if (typeof result === 'string') {
    throw new Error(`the page shows a failure: ${result}`);
  }
  return result;
}

// --- Shared by the test files (node --test) ------------------------------------------------------

/** Host pages for the embedding tests (host.html and others), served from another port: another origin. */
export const FIXTURES = fileURLToPath(new URL('./fixtures', import.meta.url));

/**
 * Where the toolbar's controls are at 1280 × 800 and 100 % (measured on a screenshot of the
 * page; egui draws on a canvas, so there is nothing to select by name). Update them when the
 * toolbar changes; the tests that use them fail loudly when a click lands elsewhere.
 */
export const AT_1280 = {
  file: [711, 14],
  copyLink: [778, 14],
  textView: [863, 14],
  loadScene: [745, 43],
  saveScene: [761, 68],
  exportCsv: [761, 93],
  savePng: [785, 118],
};

/**
 * Collects what would make a page look broken to its user into `problems`: console errors, page
 * errors, failed requests and answers of 400 and above.
 */
export function watch(page, problems) {
  page.on('console', (msg) => {
    if (msg.type() === 'error') {
      problems.push(`console.error: ${msg.text()}`);
    }
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  page.on('requestfailed', (req) => problems.push(`request failed: ${req.url()}`));
  page.on('response', (res) => {
    if (res.status() >= 400) {
      problems.push(`HTTP ${res.status()}: ${res.url()}`);
    }
  });
  return page;
}

/**
 * Runs `setup` once in `before`; returns `ready`, which each test calls first. A failure of the
 * setup fails every test with its message (as `explain(err)` words it) instead of cancelling
 * them, which the closing "# fail" line would not count.
 */
export function beforeAll(setup, explain = async (err) => err) {
  let error;
  before(async () => {
    try {
      await setup();
    } catch (err) {
      error = await explain(err);
    }
  });
  return () => {
    if (error) {
      throw error;
    }
  };
}

/**
 * A browser for one group of tests: `setup(g)` runs in `before` with `g.browser` started, and
 * `g.ready()` rethrows its failure in each test. `g.page()` opens a watched page (its problems
 * in `g.problems`); `g.serve(...)` starts a server as `serve` does, which closes after the group.
 */
export function group(options, setup) {
  const g = { problems: [], browser: null, servers: [] };
  g.page = async () => watch(await g.browser.context.newPage(), g.problems);
  g.serve = async (...args) => {
    const server = await serve(...args);
    g.servers.push(server);
    return server;
  };
  g.ready = beforeAll(async () => {
    g.browser = await launch(options);
    await setup?.(g);
  });
  after(async () => {
    await g.browser?.close();
    for (const s of g.servers) {
      await s.close();
    }
  });
  return g;
}

/** Waits for `predicate` (a function evaluated in `target`) to hold; interval polling. */
export function until(target, predicate, arg, timeout = 15_000) {
  return target.waitForFunction(predicate, arg, { polling: 50, timeout });
}

/**
 * Waits until the explorer in `target` (a page or a frame) has painted what its last input asked
 * for: `window.wvp.frameCount` has not moved for `quietMs`. egui paints only on demand, so an
 * idle explorer stops counting. With `since` (a frame count), first waits for a frame after it.
 * Returns the frame count.
 */
export async function settle(target, { since, quietMs = 300, timeoutMs = 15_000 } = {}) {
  const end = Date.now() + timeoutMs;
  if (since !== undefined) {
    // First the frame that answers the action (an idle explorer may take a while to paint it on
    // a loaded machine); an action that needs none (a move onto the same spot) waits 3 s.
    await target
      .waitForFunction((n) => window.wvp.frameCount > n, since, { polling: 20, timeout: 3000 })
      .catch(() => {});
  }
  let last = await target.evaluate(() => window.wvp.frameCount);
  for (;;) {
    await new Promise((ok) => setTimeout(ok, quietMs));
    const now = await target.evaluate(() => window.wvp.frameCount);
    if (now === last || Date.now() > end) {
      return now;
    }
    last = now;
  }
}

/** Runs `action` (an input) and waits until the explorer in `target` has painted its answer. */
export async function act(target, action) {
  const since = await target.evaluate(() => window.wvp.frameCount);
  await action();
  await settle(target, { since });
}

/**
 * Clicks at (x, y) of the page as a person does: the pointer rests on the spot first, so egui has
 * laid out and hovered what is there (a menu that has just opened, say) before the press.
 */
export async function clickAt(page, [x, y]) {
  await act(page, () => page.mouse.move(x, y));
  await act(page, () => page.mouse.click(x, y));
}

/**
 * Opens `host.html` of the `host` server (fixtures/) in `page` with the explorer at `src` in its
 * frame (`iframe#explorer`); returns the frame once the explorer there has painted and settled.
 */
export async function inHostPage(page, host, src) {
  await page.goto(`${host.url}host.html?src=${encodeURIComponent(src)}`);
  const frame = await (await page.waitForSelector('iframe#explorer')).contentFrame();
  await waitForFirstFrame(frame);
  await settle(frame);
  return frame;
}
