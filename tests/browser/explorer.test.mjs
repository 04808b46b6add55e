// Loads the built page (dist/) in headless Chromium and checks what the explorer shows and
// exposes on `window.wvp`. Build first: scripts/build-web.sh. Run: npm test (in this folder).

import assert from 'node:assert/strict';
import { copyFile, mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import { after, before, describe, it } from 'node:test';

import { DIST_DIR, launch, serve, waitForFirstFrame } from './harness.mjs';

/** Where the README can embed the screenshot from. */
const DOCS_SCREENSHOT = join(DIST_DIR, '..', 'docs', 'screenshot.png');

/** The starship's vertex A in the default scene, as the seed's tables have it. */
const EXPECTED_A = {
  pixel: [343.16, 274.55],
  pixel_y_up: [343.16, 264.45],
  ndc: [-0.2843, -0.0188, 0.9004],
};

/** Share of pixels that differ from the most common colour, below which the page looks blank. */
const MIN_INK_SHARE = 0.02;

/**
 * How much of a screenshot is drawn: the share of pixels off the most common colour, and the
 * number of distinct colours. Decoded by the page itself, so the test needs no PNG library.
 */
function inkOf(page, png) {
  return page.evaluate(async (base64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${base64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const data = new Uint32Array(ctx.getImageData(0, 0, c.width, c.height).data.buffer);
    const counts = new Map();
    for (const px of data) {
      counts.set(px, (counts.get(px) ?? 0) + 1);
    }
    const background = Math.max(...counts.values());
    return { share: 1 - background / data.length, colours: counts.size };
  }, png.toString('base64'));
}

function assertClose(actual, expected, tolerance, what) {
  assert.ok(Array.isArray(actual), `${what} should be an array, got ${JSON.stringify(actual)}`);
  assert.equal(actual.length, expected.length, `${what} length`);
  for (let i = 0; i < expected.length; i++) {
    assert.ok(
      Math.abs(actual[i] - expected[i]) <= tolerance,
      `${what}[${i}] = ${actual[i]}, expected ${expected[i]} ± ${tolerance}`,
    );
  }
}

describe('explorer in headless Chromium', () => {
  let server;
  let browser;
  let page;
  let firstFrameMs;
  let trace;
  const problems = [];

  // A failure here fails every test below (instead of cancelling them, which the closing
  // "# fail" line would not count).
  let setupError;
  const ready = () => {
    if (setupError) {
      throw setupError;
    }
  };

  before(async () => {
    try {
      await load();
    } catch (err) {
      // What the page showed and logged usually says why it did not start.
      const shown = await page
        ?.locator('#wvp-status')
        .innerText({ timeout: 1000 })
        .catch(() => '');
      setupError = new Error(
        [err.message, shown && `page shows: ${shown}`, ...problems].filter(Boolean).join('\n'),
      );
    }
  });

  async function load() {
    server = await serve();
    browser = await launch();
    page = await browser.context.newPage();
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

    await page.goto(server.url, { waitUntil: 'load' });
    firstFrameMs = await waitForFirstFrame(page);
    trace = JSON.parse(await page.evaluate(() => window.wvp.trace()));
  }

  after(async () => {
    await browser?.close();
    await server?.close();
  });

  it('renders a first frame', () => {
    ready();
    assert.ok(firstFrameMs > 0, `firstFrameMs = ${firstFrameMs}`);
    console.log(`first frame ${firstFrameMs.toFixed(0)} ms after navigation start`);
  });

  it('hides the loading message and shows the canvas', async () => {
    ready();
    const status = await page.locator('#wvp-status').evaluate((el) => ({
      text: el.textContent.trim(),
      display: getComputedStyle(el).display,
    }));
    assert.ok(
      status.text === '' || status.display === 'none',
      `status still shows "${status.text}"`,
    );
    assert.equal(await page.getByText('Loading the explorer').count(), 0);

    const canvas = page.locator('#wvp-canvas');
    assert.ok(await canvas.isVisible(), 'canvas is not visible');
    const box = await canvas.boundingBox();
    assert.deepEqual([box.width, box.height], [1280, 800], 'canvas should fill the window');
  });

  it('exposes clip_from_object as a 4 × 4 matrix', () => {
    ready();
    const rows = trace.matrices?.clip_from_object?.rows;
    assert.ok(Array.isArray(rows), 'matrices.clip_from_object.rows is missing');
    assert.equal(rows.length, 4);
    for (const row of rows) {
      assert.equal(row.length, 4);
      for (const x of row) {
        assert.ok(Number.isFinite(x), `non-finite entry ${x}`);
      }
    }
  });

  it('puts vertex A where the seed tables have it', () => {
    ready();
    const a = trace.vertices?.find((v) => v.name === 'A');
    assert.ok(a, `no vertex A among ${JSON.stringify(trace.vertices?.map((v) => v.name))}`);
    assertClose(a.pixel, EXPECTED_A.pixel, 0.01, 'A.pixel');
    assertClose(a.pixel_y_up, EXPECTED_A.pixel_y_up, 0.01, 'A.pixel_y_up');
    assertClose(a.ndc, EXPECTED_A.ndc, 0.0001, 'A.ndc');
  });

  it('draws something on the canvas', async () => {
    ready();
    await mkdir(join(DOCS_SCREENSHOT, '..'), { recursive: true });
    const shot = join(DIST_DIR, 'screenshot.png');
    // egui fades its scroll bars in: let the animation end, so that the picture is repeatable.
    await page.waitForTimeout(1000);
    const png = await page.screenshot({ path: shot });
    await copyFile(shot, DOCS_SCREENSHOT);
    const { share, colours } = await inkOf(page, png);
    console.log(`screenshot: ${(share * 100).toFixed(1)} % of pixels off the background, ${colours} colours`);
    // A blank canvas (or one with only the clear colour) has one colour and no ink.
    assert.ok(share > MIN_INK_SHARE, `only ${(share * 100).toFixed(2)} % of the pixels are drawn`);
    assert.ok(colours > 16, `only ${colours} distinct colours: blank canvas?`);
  });

  it('logs no errors', () => {
    ready();
    assert.deepEqual(problems, []);
  });
});

describe('page without what the explorer needs', () => {
  let server;
  let browser;

  let setupError;
  const ready = () => {
    if (setupError) {
      throw setupError;
    }
  };

  before(async () => {
    try {
      server = await serve();
      browser = await launch();
    } catch (err) {
      setupError = err;
    }
  });

  after(async () => {
    await browser?.close();
    await server?.close();
  });

  /** Loads the page with `init` run before any of its scripts; returns the message shown. */
  async function messageWith(init) {
    const page = await browser.context.newPage();
    try {
      await page.addInitScript(init);
      await page.goto(server.url);
      const alert = page.getByRole('alert');
      await alert.waitFor({ timeout: 30_000 });
      return {
        text: (await alert.innerText()).replace(/\s+/g, ' ').trim(),
        canvas: await page.locator('canvas#wvp-canvas').count(),
      };
    } finally {
      await page.close();
    }
  }

  it('explains a browser without WebAssembly', async () => {
    ready();
    const { text, canvas } = await messageWith(() => {
      delete window.WebAssembly;
    });
    assert.match(text, /cannot run WebAssembly/);
    assert.equal(canvas, 0, 'the blank canvas should be gone');
  });

  it('explains a browser without WebGPU and WebGL2', async () => {
    ready();
    const { text, canvas } = await messageWith(() => {
      delete window.WebGL2RenderingContext;
      delete Navigator.prototype.gpu;
    });
    assert.match(text, /neither WebGPU nor WebGL2/);
    assert.equal(canvas, 0);
  });

  it('explains a start that fails for want of a graphics context', async () => {
    ready();
    // The APIs exist but give no context, as on a machine with graphics blocked.
    const { text, canvas } = await messageWith(() => {
      delete Navigator.prototype.gpu;
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
        return kind === 'webgl2' || kind === 'webgl' ? null : getContext.call(this, kind, ...rest);
      };
    });
    assert.match(text, /cannot use WebGPU or WebGL2|could not start|has crashed/);
    assert.equal(canvas, 0);
  });

  it('runs inside an iframe, as on a course site', async () => {
    ready();
    const page = await browser.context.newPage();
    try {
      // The frame is below the fold of a long course page.
      await page.setContent(
        `<p style="height: 2000px">Course text</p><iframe src="${server.url}" width="900" height="600"></iframe>`,
      );
      const frame = page.frames().find((f) => f.url().startsWith(server.url));
      assert.ok(frame, 'no explorer frame');
      // Interval polling: the default polls on animation frames, which an offscreen frame lacks.
      await frame.waitForFunction(() => performance.getEntriesByName('wvp-started').length > 0, null, {
        polling: 100,
      });
      // Starting must not scroll the host page to the frame (eframe focuses without scrolling).
      assert.equal(await page.evaluate(() => window.scrollY), 0, 'the host page scrolled');
      // Chromium does not render frames out of view; the reader scrolls down to the explorer.
      await page.locator('iframe').scrollIntoViewIfNeeded();
      assert.ok((await waitForFirstFrame(frame)) > 0);
      const box = await frame.locator('#wvp-canvas').boundingBox();
      assert.deepEqual([box.width, box.height], [900, 600], 'canvas should fill the iframe');
    } finally {
      await page.close();
    }
  });
});
