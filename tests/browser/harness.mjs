// Shared by the browser test and the side-by-side measurement (bench.mjs): a static server over dist/ and
// Debian's headless Chromium through playwright-core (which never downloads a browser itself).

import { createServer } from 'node:http';
import { mkdtemp, readFile, rm, stat } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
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
 * Starts headless Chromium with a new, empty profile.
 * @returns {Promise<{ context: import('playwright-core').BrowserContext, close: () => Promise<void> }>}
 */
export async function launch({ width = 1280, height = 800 } = {}) {
  const profile = await mkdtemp(join(tmpdir(), 'wvp-chromium-'));
  try {
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM,
      headless: true,
      args: CHROMIUM_ARGS,
      viewport: { width, height },
      deviceScaleFactor: 1,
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
