// Loads the built page (dist/) in headless Chromium and checks what the explorer shows and
// exposes on `window.wvp`. Build first: scripts/build-web.sh --single-file. Run: npm test (in
// this folder).

import assert from 'node:assert/strict';
import { copyFile, mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, describe, it } from 'node:test';
import { pathToFileURL } from 'node:url';

import {
  AT_1280,
  DIST_DIR,
  FIXTURES,
  STRICT_CSP,
  act,
  beforeAll,
  clickAt,
  group,
  inHostPage,
  launch,
  serve,
  settle,
  until,
  waitForFirstFrame,
  watch,
} from './harness.mjs';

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

/** Opens the File menu and clicks `item`, expecting `event` ('download', 'filechooser'). */
async function fromFileMenu(page, item, event) {
  await clickAt(page, AT_1280.file);
  const happened = page.waitForEvent(event, { timeout: 15_000 });
  await clickAt(page, AT_1280[item]);
  return happened;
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
  const requested = [];

  const ready = beforeAll(load, async (err) => {
    // What the page showed and logged usually says why it did not start.
    const shown = await page
      ?.locator('#wvp-status')
      .innerText({ timeout: 1000 })
      .catch(() => '');
    return new Error([err.message, shown && `page shows: ${shown}`, ...problems].filter(Boolean).join('\n'));
  });

  async function load() {
    server = await serve();
    browser = await launch();
    page = watch(await browser.context.newPage(), problems);
    page.on('request', (req) => requested.push(req.url()));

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

  it('asks nothing of another origin', () => {
    ready();
    const elsewhere = requested.filter((url) => !url.startsWith(server.origin));
    assert.deepEqual(elsewhere, [], 'requests that left the page\'s origin');
    assert.ok(requested.some((url) => url.endsWith('/pkg/wvp_web_bg.wasm')), 'the wasm was not requested');
  });
});

describe('page without what the explorer needs', () => {
  let server;
  let browser;

  const ready = beforeAll(async () => {
    server = await serve();
    browser = await launch();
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

  it('turns its spinner only when the start takes long', async () => {
    ready();
    // An animation makes the browser draw the page at every display frame, which takes
    // processor time from the start on a machine without graphics acceleration.
    const running = () => document.getAnimations().filter((a) => a.playState === 'running').length;

    const fast = await browser.context.newPage();
    try {
      await fast.addInitScript(() => {
        window.__animationsSeen = 0;
        const poll = () => {
          window.__animationsSeen = Math.max(window.__animationsSeen, document.getAnimations().length);
          if (!performance.getEntriesByName('wvp-started').length) {
            requestAnimationFrame(poll);
          }
        };
        requestAnimationFrame(poll);
      });
      await fast.goto(server.url);
      await waitForFirstFrame(fast);
      assert.equal(await fast.evaluate(() => window.__animationsSeen), 0, 'an animation ran during a quick start');
    } finally {
      await fast.close();
    }

    // A slow connection: the wasm arrives after 2.5 s.
    const slow = await browser.context.newPage();
    try {
      await slow.route('**/wvp_web_bg.wasm', async (route) => {
        await new Promise((ok) => setTimeout(ok, 2500));
        await route.continue();
      });
      await slow.goto(server.url);
      await slow.waitForTimeout(1500);
      assert.ok(
        await slow.evaluate(() => document.getElementById('wvp-status').classList.contains('slow')),
        'no spinner after 1.5 s of loading',
      );
      assert.equal(await slow.evaluate(running), 1, 'the spinner should turn');
      await waitForFirstFrame(slow);
      assert.equal(await slow.evaluate(running), 0, 'an animation still runs after the start');
    } finally {
      await slow.close();
    }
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
      // Starting must not scroll the host page to the frame (nor take its focus: see the
      // course-page tests below).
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

const STARSHIP_POSITION = [3, -1, -5];

describe('a good guest on a course page', () => {
  const g = group({ width: 1000, height: 900 }, async (g) => {
    const app = await g.serve();
    const host = await g.serve(FIXTURES);
    g.app = app;
    g.host = await g.page();
    g.frame = await inHostPage(g.host, host, `${app.url}index.html`);
  });

  const hostFocus = () =>
    g.host.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
  const frameFocus = () => g.frame.evaluate(() => document.activeElement?.tagName);
  const press = (key) => act(g.frame, () => g.host.keyboard.press(key));
  const scrollTop = async () => {
    await g.host.evaluate(() => window.scrollTo(0, 0));
    await until(g.host, () => window.scrollY === 0);
  };
  // Keyboard and wheel scrolling are animated: wait until the host page has come to rest below
  // its top, so that a later scrollTo is not undone by the end of the animation.
  const scrolledDown = async () => {
    await until(g.host, () => window.scrollY > 0);
    let last = -1;
    for (;;) {
      const y = await g.host.evaluate(() => window.scrollY);
      if (y === last) {
        return;
      }
      last = y;
      await g.host.waitForTimeout(200);
    }
  };

  it('keeps the keyboard on the host page while it loads', async () => {
    g.ready();
    assert.equal(await hostFocus(), 'BODY', 'the explorer took the focus as it started');
    assert.equal(await frameFocus(), 'BODY');
    await g.host.keyboard.press('PageDown');
    await scrolledDown();
    await scrollTop();

    // A host on the explorer's own origin (the example course page): there the browser lets a
    // frame take the focus without a click, so only the explorer's restraint keeps it.
    const course = await g.page();
    await course.goto(`${g.app.url}web/course.html`);
    const frame = await (await course.waitForSelector('iframe.embed')).contentFrame();
    await waitForFirstFrame(frame);
    await settle(frame);
    assert.equal(
      await course.evaluate(() => document.activeElement?.tagName),
      'BODY',
      'an explorer on the course page took the focus as it started',
    );
    await course.close();
  });

  it('lets Tab leave past the last control and Shift+Tab past the first', async () => {
    g.ready();
    // Forwards: onto the screen reader layer's "Turn on" button (the frame's first stop, see
    // layer.test.mjs), into the canvas, onto the first control, and back out before the explorer.
    await g.host.focus('#before');
    await press('Tab');
    assert.equal(await hostFocus(), 'explorer', 'Tab from the link before should enter the explorer');
    assert.equal(await frameFocus(), 'BUTTON', 'the first stop is the "Turn on" button');
    await press('Tab');
    assert.equal(await frameFocus(), 'CANVAS');
    await press('Tab'); // the first control
    await press('Tab'); // the second: in the middle, Tab stays inside
    assert.equal(await hostFocus(), 'explorer', 'Tab left from a control in the middle');
    await press('Shift+Tab'); // the first again
    await press('Shift+Tab'); // the "Turn on" button
    assert.equal(await frameFocus(), 'BUTTON', 'Shift+Tab from the first control should leave the canvas');
    await press('Shift+Tab');
    assert.equal(await hostFocus(), 'before', 'Shift+Tab from the "Turn on" button should leave');

    // Backwards: into the canvas from after it, onto the last control, and out after it.
    await g.host.focus('#after');
    await press('Shift+Tab');
    assert.equal(await hostFocus(), 'explorer', 'Shift+Tab from the link after should enter');
    await press('Shift+Tab'); // the last control
    await press('Tab');
    assert.equal(await hostFocus(), 'after', 'Tab from the last control should leave');
    await scrollTop();
  });

  it('gives the keyboard back on Esc', async () => {
    g.ready();
    await g.host.focus('#before');
    await press('Tab');
    await press('Tab'); // a control has the focus
    assert.equal(await hostFocus(), 'explorer');
    await press('Escape');
    assert.notEqual(await frameFocus(), 'CANVAS', 'the canvas kept the focus');
    // The focus waits on an empty marker after the canvas (so that Tab goes on past the frame,
    // pointer.test.mjs): the host page's keys reach it through the frame's unscrollable page.
    assert.equal(await frameFocus(), 'SPAN', 'the focus is not on the marker after the explorer');
    await scrollTop();
    await g.host.keyboard.press('PageDown');
    await scrolledDown();
    await scrollTop();
  });

  it('scrolls the host page with the wheel, except over an area that scrolls itself', async () => {
    g.ready();
    await scrollTop();
    const box = await g.host.locator('iframe#explorer').boundingBox();
    // The tab bar does not scroll: the course page does.
    await act(g.frame, () => g.host.mouse.move(box.x + 40, box.y + 12));
    await g.host.mouse.wheel(0, 200);
    await scrolledDown();
    await scrollTop();

    // The explorer's own column scrolls: the host page stays.
    const box2 = await g.host.locator('iframe#explorer').boundingBox();
    await act(g.frame, () => g.host.mouse.move(box2.x + 150, box2.y + 200));
    const before = await g.host.locator('iframe#explorer').screenshot();
    await act(g.frame, () => g.host.mouse.wheel(0, 200));
    assert.equal(await g.host.evaluate(() => window.scrollY), 0, 'the host page scrolled');
    const afterShot = await g.host.locator('iframe#explorer').screenshot();
    assert.ok(!before.equals(afterShot), 'the explorer did not scroll');
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('a link to any state', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
  });

  async function open(address) {
    const page = await g.page();
    await page.goto(g.app.url + address);
    await waitForFirstFrame(page);
    return page;
  }

  it('restores the state of a link', async () => {
    g.ready();
    const page = await open('#ship.rotation.euler.yaw_deg=90&tab=euler&decimals=3');
    const scene = await page.evaluate(() => window.wvp.getScene());
    assert.equal(scene.ship.rotation.euler.yaw_deg, 90);
    const trace = JSON.parse(await page.evaluate(() => window.wvp.trace()));
    assert.equal(trace.scene.ship.rotation.euler.yaw_deg, 90, 'the trace is of the linked scene');
    const a = trace.vertices.find((v) => v.name === 'A');
    assert.ok(Math.abs(a.pixel[0] - EXPECTED_A.pixel[0]) > 1, 'vertex A did not move');
    const state = await page.evaluate(() => window.wvp.state());
    for (const pair of ['ship.rotation.euler.yaw_deg=90', 'tab=euler', 'decimals=3']) {
      assert.ok(state.split('&').includes(pair), `state() = ${state} lacks ${pair}`);
    }
    assert.equal(await page.evaluate(() => window.wvp.notice()), null, 'a valid link has no notice');
    await page.close();
  });

  it('reads the embed parameters of the query', async () => {
    g.ready();
    const page = await open('?panel=quaternions&ui=compact,readonly&theme=dark&scale=1.5');
    const state = (await page.evaluate(() => window.wvp.state())).split('&');
    for (const pair of ['tab=quaternions', 'theme=dark', 'scale=1.5', 'compact=true', 'readonly=true']) {
      assert.ok(state.includes(pair), `state() = ${state.join('&')} lacks ${pair}`);
    }
    await page.close();
  });

  it('keeps the address up to date as the user edits, and a reload restores it', async () => {
    g.ready();
    const page = await open('');
    const entries = await page.evaluate(() => history.length);
    const atOnce = await page.evaluate(() => {
      const scene = window.wvp.getScene();
      scene.ship.position = [1, 2, 3];
      window.wvp.setScene(scene);
      return location.hash;
    });
    // Debounced: not at once, but soon.
    assert.equal(atOnce, '');
    await until(page, () => location.hash === '#ship.position=1,2,3');
    await page.reload();
    await waitForFirstFrame(page);
    assert.deepEqual(await page.evaluate(() => window.wvp.getScene().ship.position), [1, 2, 3]);
    assert.equal(await page.evaluate(() => history.length), entries, 'replaceState, not pushState');
    await page.close();
  });

  it('copies a link to the current view', async () => {
    g.ready();
    await g.browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], {
      origin: g.app.origin,
    });
    const page = await open('?theme=light#ship.position=1,2,3');
    await settle(page);
    await clickAt(page, AT_1280.copyLink);
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    const state = await page.evaluate(() => window.wvp.state());
    assert.equal(copied, `${g.app.url}?theme=light#${state}`);
    await page.close();
  });

  it('follows a fragment the user edits, and going back', async () => {
    g.ready();
    const page = await open('#ship.position=1,2,3');
    await page.evaluate(() => {
      location.hash = '#ship.position=7,8,9';
    });
    await until(page, () => window.wvp.getScene().ship.position.join() === '7,8,9');
    await page.goBack();
    await until(page, () => window.wvp.getScene().ship.position.join() === '1,2,3');
    await page.close();
  });

  it('opens a malformed or unknown link with the defaults and says what it ignored', async () => {
    g.ready();
    const page = await open('#ship.rotation.euler.yaw_deg=abc&bogus=1&%%%&ship.position=1,2');
    const scene = await page.evaluate(() => window.wvp.getScene());
    assert.equal(scene.ship.rotation.euler.yaw_deg, 120, 'not the starship yaw');
    assert.deepEqual(scene.ship.position, STARSHIP_POSITION);
    const notice = await page.evaluate(() => window.wvp.notice());
    assert.ok(notice?.problem, `no problem notice: ${JSON.stringify(notice)}`);
    for (const part of ['yaw_deg=abc', 'bogus', '%%%', 'ship.position=1,2']) {
      assert.ok(notice.text.includes(part), `the notice does not name ${part}: ${notice.text}`);
    }
    // Never a blank canvas.
    await settle(page);
    const { share } = await inkOf(page, await page.screenshot());
    assert.ok(share > MIN_INK_SHARE, `only ${(share * 100).toFixed(2)} % of the pixels are drawn`);
    // The address keeps what was typed until the user changes something.
    await page.waitForTimeout(600);
    assert.match(await page.evaluate(() => location.hash), /bogus=1/);
    await page.close();
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('window.wvp', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.p = await g.page();
    await g.p.goto(g.app.url);
    await waitForFirstFrame(g.p);
  });

  it('applies a scene from setScene at once, as an object or as JSON text', async () => {
    g.ready();
    const result = await g.p.evaluate(() => {
      const scene = window.wvp.getScene();
      scene.ship.position = [0, 0, -6];
      const asObject = window.wvp.setScene(scene);
      const traced = JSON.parse(window.wvp.trace()).scene.ship.position;
      scene.ship.position = [1, 0, -6];
      const asText = window.wvp.setScene(JSON.stringify(scene));
      return { asObject, traced, asText, now: window.wvp.getScene().ship.position };
    });
    assert.deepEqual(result.asObject, { ok: true });
    assert.deepEqual(result.traced, [0, 0, -6], 'trace() is not of the new scene at once');
    assert.deepEqual(result.asText, { ok: true });
    assert.deepEqual(result.now, [1, 0, -6]);
  });

  it('refuses a scene it cannot trace, naming the field, and keeps the one it has', async () => {
    g.ready();
    const result = await g.p.evaluate(() => {
      const before = window.wvp.getScene();
      const scene = window.wvp.getScene();
      scene.camera.projection.perspective.near = 0;
      const near = window.wvp.setScene(scene);
      const malformed = window.wvp.setScene('{"ship": 1}');
      const stringy = window.wvp.getScene();
      stringy.ship.position[2] = 'abc';
      const position = window.wvp.setScene(JSON.stringify(stringy, null, 2));
      const nothing = window.wvp.setScene(undefined);
      return { near, malformed, position, nothing, same: JSON.stringify(window.wvp.getScene()) === JSON.stringify(before) };
    });
    assert.equal(result.near.ok, false);
    assert.equal(result.near.field, 'camera.projection.perspective.near');
    assert.match(result.near.error, /near must be greater than 0/);
    assert.equal(result.malformed.ok, false);
    assert.match(result.malformed.error, /^ship: expected an object, found the number 1 at line 1 column \d+$/);
    assert.equal(result.malformed.field, 'ship');
    assert.equal(result.position.field, 'ship.position[2]');
    assert.match(result.position.error, /^ship\.position\[2\]: expected a number, found the string "abc" at line \d+ column \d+$/);
    assert.equal(result.nothing.ok, false);
    assert.ok(result.same, 'a refused scene changed the scene');
  });

  it("calls on('change') with the scene after each change, until unsubscribed", async () => {
    g.ready();
    await g.p.evaluate(() => {
      window.seen = [];
      window.off = window.wvp.on('change', (scene) => window.seen.push(scene.ship.position));
      const scene = window.wvp.getScene();
      scene.ship.position = [2, 2, -6];
      window.wvp.setScene(scene);
    });
    await until(g.p, () => window.seen.length === 1);
    assert.deepEqual(await g.p.evaluate(() => window.seen), [[2, 2, -6]]);
    await act(g.p, () =>
      g.p.evaluate(() => {
        window.off();
        const scene = window.wvp.getScene();
        scene.ship.position = [3, 3, -6];
        window.wvp.setScene(scene);
      }),
    );
    assert.equal(await g.p.evaluate(() => window.seen.length), 1, 'called after unsubscribing');
    await assert.rejects(
      g.p.evaluate(() => window.wvp.on('changed', () => {})),
      /the only event is 'change'/,
    );
  });

  it('gives with state() a link that opens the same state', async () => {
    g.ready();
    const state = await g.p.evaluate(() => {
      const scene = window.wvp.getScene();
      scene.ship.rotation = { quaternion: { a: 0.5, b: 0.5, c: 0.5, d: 0.5 } };
      scene.camera.projection.perspective.fov_y_deg = 60;
      window.wvp.setScene(scene);
      return window.wvp.state();
    });
    assert.match(state, /quaternion/);
    const copy = await g.page();
    await copy.goto(`${g.app.url}#${state}`);
    await waitForFirstFrame(copy);
    assert.equal(await copy.evaluate(() => window.wvp.state()), state);
    assert.deepEqual(
      await copy.evaluate(() => window.wvp.getScene()),
      await g.p.evaluate(() => window.wvp.getScene()),
    );
    assert.equal(await copy.evaluate(() => window.wvp.notice()), null);
    await copy.close();
  });

  it('logs no errors', () => {
    g.ready();
    // The callback registered above threw nothing; a throwing one is reported as an error.
    assert.deepEqual(g.problems, []);
  });
});

describe('window.wvp.exercise', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.p = await g.page();
    await g.p.goto(g.app.url);
    await waitForFirstFrame(g.p);
  });

  it('lists the topics by their stable ids and starts one in the Exercises tab', async () => {
    g.ready();
    const result = await g.p.evaluate(() => {
      const topics = window.wvp.exercise.topics();
      const before = window.wvp.exercise.question();
      const bad = window.wvp.exercise.start('no_such_topic', 1);
      const badSeed = window.wvp.exercise.start('world_matrix', -1);
      const ok = window.wvp.exercise.start('world_matrix', 3);
      return { topics, before, bad, badSeed, ok, question: window.wvp.exercise.question() };
    });
    assert.ok(result.topics.some((t) => t.id === 'world_matrix' && /World matrix/.test(t.title)));
    assert.equal(result.before, null);
    assert.equal(result.bad.ok, false);
    assert.match(result.bad.error, /is not a topic: one of .*world_matrix/);
    assert.equal(result.badSeed.ok, false);
    assert.deepEqual(result.ok, { ok: true });
    assert.equal(result.question.topic, 'world_matrix');
    assert.equal(result.question.seed, 3);
    assert.ok(result.question.parts.length > 0);
    await until(g.p, () => /ex=world_matrix&seed=3/.test(window.wvp.state()));
  });

  it("marks a submitted answer cell by cell and calls on('change') with the report", async () => {
    g.ready();
    const result = await g.p.evaluate(() => {
      window.reports = [];
      window.offExercise = window.wvp.exercise.on('change', (r) => window.reports.push(r));
      window.wvp.exercise.start('world_matrix', 3);
      const part = window.wvp.exercise.question().parts.find((p) => p.shape.matrix);
      const cells = part.shape.matrix.rows * part.shape.matrix.cols;
      // Deliberately wrong: every cell 1e6.
      const report = window.wvp.exercise.submit({ [part.id]: Array(cells).fill(1e6) });
      const malformed = window.wvp.exercise.submit('not an answer');
      return { id: part.id, cells, report, malformed };
    });
    const part = result.report.parts.find((p) => p.id === result.id);
    assert.equal(result.report.topic, 'world_matrix');
    assert.equal(result.report.seed, 3);
    assert.equal(part.answered, true);
    assert.equal(part.right, false);
    assert.equal(part.cells.length, result.cells);
    assert.ok(part.cells.every((c) => c === false));
    assert.equal(typeof result.report.score, 'number');
    assert.ok(result.report.max > result.report.score);
    assert.equal(result.malformed.ok, false);
    await until(g.p, () => window.reports.length === 1);
    assert.deepEqual(await g.p.evaluate(() => window.reports[0].parts.map((p) => p.id)),
      result.report.parts.map((p) => p.id));
    await g.p.evaluate(() => window.offExercise());
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('postMessage from a course page on another origin', () => {
  const g = group({ width: 1000, height: 900 }, async (g) => {
    const app = await g.serve();
    const host = await g.serve(FIXTURES);
    g.app = app;
    g.host = await g.page();
    await g.host.goto(`${host.url}host.html?src=${encodeURIComponent(`${app.url}index.html`)}`);
    await until(g.host, () => window.messages.some((m) => m.type === 'wvp:ready'));
  });

  const call = (method, ...args) =>
    g.host.evaluate(([m, a]) => window.callExplorer(m, ...a), [method, args]);

  it('answers calls with their results', async () => {
    g.ready();
    const scene = await call('getScene');
    assert.deepEqual(scene.ship.position, STARSHIP_POSITION);
    const trace = await call('trace');
    assertClose(trace.vertices.find((v) => v.name === 'A').pixel, EXPECTED_A.pixel, 0.01, 'A.pixel');
    scene.ship.position = [0, 1, -6];
    assert.deepEqual(await call('setScene', scene), { ok: true });
    assert.equal(await call('state'), 'ship.position=0,1,-6');
    scene.camera.projection.perspective.near = 0;
    const refused = await call('setScene', scene);
    assert.equal(refused.ok, false);
    assert.equal(refused.field, 'camera.projection.perspective.near');
    await assert.rejects(call('reload'), /unknown method/);
  });

  it('posts change events to a subscriber', async () => {
    g.ready();
    assert.equal(await call('subscribe', 'change'), true);
    const scene = await call('getScene');
    scene.ship.position = [0, 2, -6];
    await call('setScene', scene);
    await until(g.host, () =>
      window.messages.some((m) => m.type === 'wvp:change' && m.scene.ship.position.join() === '0,2,-6'),
    );
    assert.equal(await call('unsubscribe'), true);
    const count = await g.host.evaluate(() => window.messages.filter((m) => m.type === 'wvp:change').length);
    scene.ship.position = [0, 3, -6];
    await call('setScene', scene);
    await g.host.waitForTimeout(1000);
    assert.equal(
      await g.host.evaluate(() => window.messages.filter((m) => m.type === 'wvp:change').length),
      count,
      'a change event after unsubscribing',
    );
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('files in and out', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.dir = await mkdtemp(join(tmpdir(), 'wvp-files-'));
    g.p = await g.page();
    await g.p.goto(`${g.app.url}?theme=light`);
    await waitForFirstFrame(g.p);
    await settle(g.p);
  });
  after(async () => {
    if (g.dir) {
      await rm(g.dir, { recursive: true, force: true });
    }
  });

  async function download(item) {
    const d = await fromFileMenu(g.p, item, 'download');
    const path = join(g.dir, d.suggestedFilename());
    await d.saveAs(path);
    return { name: d.suggestedFilename(), bytes: await readFile(path) };
  }

  it('saves the scene as JSON', async () => {
    g.ready();
    const { name, bytes } = await download('saveScene');
    assert.equal(name, 'scene.json');
    assert.deepEqual(JSON.parse(bytes.toString('utf8')), await g.p.evaluate(() => window.wvp.getScene()));
  });

  it('exports the trace as CSV', async () => {
    g.ready();
    const { name, bytes } = await download('exportCsv');
    assert.equal(name, 'trace.csv');
    const lines = bytes.toString('utf8').trim().split(/\r?\n/);
    assert.equal(lines[0], 'kind,name,stage_or_row,x,y,z,w');
    const pixel = lines.find((l) => l.startsWith('vertex,A,pixel,'));
    assert.ok(pixel, 'no pixel row of A');
    assertClose(pixel.split(',').slice(3, 5).map(Number), EXPECTED_A.pixel, 0.01, 'A pixel in the CSV');
  });

  it('saves the camera image as PNG', async () => {
    g.ready();
    const { name, bytes } = await download('savePng');
    assert.equal(name, 'camera-image.png');
    assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
    assert.equal(bytes.subarray(12, 16).toString('latin1'), 'IHDR');
    const [width, height] = [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
    // The screen plot's part of the page, in its 960 × 540 aspect (give or take its frame).
    assert.ok(width > 200 && height > 100, `a ${width} × ${height} image`);
    assert.ok(Math.abs(width / height - 960 / 540) < 0.15, `a ${width} × ${height} image is not 16:9`);
  });

  it('loads a scene file from the file picker', async () => {
    g.ready();
    const scene = await g.p.evaluate(() => window.wvp.getScene());
    scene.ship.position = [9, 8, -7];
    const file = join(g.dir, 'picked.json');
    await writeFile(file, JSON.stringify(scene));
    const chooser = await fromFileMenu(g.p, 'loadScene', 'filechooser');
    await chooser.setFiles(file);
    await until(g.p, () => window.wvp.getScene().ship.position.join() === '9,8,-7');
    const notice = await g.p.evaluate(() => window.wvp.notice());
    assert.deepEqual(notice, { text: 'Loaded the scene picked.json', problem: false });
  });

  /** Drops a file named `name` holding `text` on the canvas. */
  const drop = (name, text) =>
    g.p.evaluate(([n, t]) => {
      const data = new DataTransfer();
      data.items.add(new File([t], n, { type: 'application/json' }));
      const canvas = document.getElementById('wvp-canvas');
      canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    }, [name, text]);

  it('loads a scene file dropped on the page, and names what is wrong with a bad one', async () => {
    g.ready();
    const before = await g.p.evaluate(() => window.wvp.getScene());
    await drop('broken.json', '{"ship": {"position": [1, 1, 1]}}');
    await until(g.p, () => window.wvp.notice()?.text.startsWith('broken.json'));
    const notice = await g.p.evaluate(() => window.wvp.notice());
    assert.ok(notice.problem);
    assert.match(notice.text, /broken\.json is not a scene file: ship: the field "rotation" is missing at line 1 column \d+$/);
    assert.deepEqual(await g.p.evaluate(() => window.wvp.getScene()), before, 'a bad file changed the scene');

    const wrong = structuredClone(before);
    wrong.ship.position[2] = 'far';
    await drop('wrong.json', JSON.stringify(wrong, null, 2));
    await until(g.p, () => window.wvp.notice()?.text.startsWith('wrong.json'));
    const named = await g.p.evaluate(() => window.wvp.notice());
    assert.ok(named.problem);
    // The page names the field as the editor labels it; the JSON path stays in setScene's `field`.
    assert.match(named.text, /^wrong\.json is not a scene file: Position pz \(Ship\): expected a number, found the string "far" at line \d+ column \d+$/);

    const scene = structuredClone(before);
    scene.ship.position = [5, 5, -5];
    await drop('dropped.json', JSON.stringify(scene));
    await until(g.p, () => window.wvp.getScene().ship.position.join() === '5,5,-5');
    assert.deepEqual(await g.p.evaluate(() => window.wvp.notice()), {
      text: 'Loaded the scene dropped.json',
      problem: false,
    });
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('text view', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.p = await g.page();
    await g.p.goto(`${g.app.url}?theme=light`);
    await waitForFirstFrame(g.p);
    await settle(g.p);
    await clickAt(g.p, AT_1280.textView);
    await until(g.p, () => document.getElementById('wvp-text-view')?.hidden === false);
  });

  it('shows the stage table as an HTML table, with the app\'s rounding', async () => {
    g.ready();
    const table = await g.p.evaluate(() => {
      const t = document.querySelector('#wvp-text-view table.stages');
      const heads = [...t.querySelectorAll('thead th')].map((th) => th.textContent);
      const column = heads.indexOf('A');
      // A stage is a row group: its heading row, then one row per coordinate.
      const rowsOf = (stage) => {
        const body = [...t.tBodies].find((b) => b.querySelector('.stage-name')?.textContent.endsWith(stage));
        return [...body.rows].filter((r) => !r.querySelector('th.stage')).map((r) => r.cells[column].textContent);
      };
      return { heads, pixel: rowsOf('Pixel coordinates (y down)'), closest: rowsOf('Closest pixel (y down)') };
    });
    assert.deepEqual(table.heads, ['Coordinate', 'A', 'B', 'C', 'D']);
    assert.deepEqual(table.pixel, ['343.16', '274.55']);
    assert.deepEqual(table.closest, ['343', '275']);
  });

  it('shows every matrix', async () => {
    g.ready();
    const matrices = await g.p.evaluate(() =>
      [...document.querySelectorAll('#wvp-text-view section.matrix')].map((m) => ({
        title: m.querySelector('h3').textContent,
        cells: [...m.querySelectorAll('td')].map((td) => td.textContent),
      })),
    );
    const trace = JSON.parse(await g.p.evaluate(() => window.wvp.trace()));
    assert.equal(matrices.length, Object.keys(trace.matrices).length);
    const wvp = matrices.find((m) => m.title.startsWith('M_WVP '));
    assert.ok(wvp, `no M_WVP among ${matrices.map((m) => m.title)}`);
    const expected = trace.matrices.clip_from_object.rows.flat().map((x) => {
      const s = x.toFixed(2);
      return (/^-0\.00$/.test(s) ? s.slice(1) : s).replace('-', '−');
    });
    assert.deepEqual(wvp.cells, expected);
  });

  it('is text a person can find, select and print', async () => {
    g.ready();
    const view = await g.p.evaluate(() => {
      const v = document.getElementById('wvp-text-view');
      return {
        focused: document.activeElement?.id,
        selectable: getComputedStyle(v).userSelect,
        appInert: document.getElementById('wvp-app').inert,
        label: document.getElementById(v.getAttribute('aria-labelledby'))?.textContent,
      };
    });
    assert.equal(view.focused, 'wvp-text-view-title', 'the focus is not on the text view');
    assert.notEqual(view.selectable, 'none');
    assert.ok(view.appInert, 'the canvas stays reachable behind the text view');
    assert.equal(view.label, 'Text view');
    await g.p.emulateMedia({ media: 'print' });
    const printed = await g.p.evaluate(() => ({
      canvas: getComputedStyle(document.getElementById('wvp-app')).display,
      view: getComputedStyle(document.getElementById('wvp-text-view')).position,
    }));
    await g.p.emulateMedia({ media: 'screen' });
    assert.deepEqual(printed, { canvas: 'none', view: 'static' }, 'the printout is not the tables');
    await g.p.screenshot({ path: join(DIST_DIR, 'text-view.png'), fullPage: true });
  });

  it('closes with Esc and gives the focus back to the explorer', async () => {
    g.ready();
    await g.p.keyboard.press('Escape');
    await until(g.p, () => document.getElementById('wvp-text-view').hidden);
    assert.equal(await g.p.evaluate(() => document.activeElement?.id), 'wvp-canvas');
    assert.equal(await g.p.evaluate(() => document.getElementById('wvp-app').inert), false);
  });

  it('shows the matrices that stand when the scene has no trace, and says why the rest are missing', async () => {
    g.ready();
    // Another query, so that this is a new page rather than a change of the fragment.
    await g.p.goto(`${g.app.url}?theme=dark#camera.projection.perspective.near=0`);
    await waitForFirstFrame(g.p);
    await settle(g.p);
    await clickAt(g.p, AT_1280.textView);
    await until(g.p, () => document.getElementById('wvp-text-view')?.hidden === false);
    const view = await g.p.evaluate(() => ({
      errors: [...document.querySelectorAll('#wvp-text-view .text-view-error')].map((e) => e.textContent),
      titles: [...document.querySelectorAll('#wvp-text-view section.matrix h3')].map((h) => h.textContent),
    }));
    assert.match(view.errors[0], /^This scene has no trace: .*near must be greater than 0/);
    assert.ok(view.errors.some((e) => /^M_P cannot be built: .*near must be greater than 0/.test(e)), view.errors.join(' | '));
    // Step I's T and Step II's T(−c) are both titled T.
    assert.equal(view.titles.filter((t) => t.startsWith('T · ')).length, 2, `${view.titles}`);
    for (const symbol of ['Ry', 'M_W', 'M_V']) {
      assert.ok(view.titles.some((t) => t.startsWith(`${symbol} · `)), `no ${symbol} among ${view.titles}`);
    }
    assert.ok(!view.titles.some((t) => t.startsWith('M_WVP ')), 'M_WVP shown without a projection');
    await g.p.keyboard.press('Escape');
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('one file for an LMS, and a strict CSP', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve(DIST_DIR, { headers: { 'Content-Security-Policy': STRICT_CSP } });
    // Screenshots are decoded on a page of its own: the policy forbids the data: image.
    g.decoder = await g.browser.context.newPage();
  });

  it('runs from a single file opened from disk, asking for nothing', async () => {
    g.ready();
    const page = await g.page();
    const requested = [];
    page.on('request', (r) => requested.push(r.url()));
    const file = pathToFileURL(join(DIST_DIR, 'wvp-explorer.html')).href;
    await page.goto(`${file}#ship.position=1,2,3`);
    assert.ok((await waitForFirstFrame(page)) > 0);
    assert.deepEqual(await page.evaluate(() => window.wvp.getScene().ship.position), [1, 2, 3]);
    const trace = JSON.parse(await page.evaluate(() => window.wvp.trace()));
    assert.ok(trace.vertices.length === 4);
    const fetched = requested.filter(
      (url) => url !== file && !url.startsWith('blob:') && !url.startsWith('data:'),
    );
    assert.deepEqual(fetched, [], 'the single file fetched something');
    const { share } = await inkOf(page, await page.screenshot());
    assert.ok(share > MIN_INK_SHARE, 'blank canvas');
    await page.close();
  });

  it('runs under the strict policy, with no violation', async () => {
    g.ready();
    const page = await g.page();
    await page.addInitScript(() => {
      window.violations = [];
      document.addEventListener('securitypolicyviolation', (e) =>
        window.violations.push(`${e.violatedDirective}: ${e.blockedURI}`),
      );
    });
    const response = await page.goto(g.app.url);
    assert.equal(response.headers()['content-security-policy'], STRICT_CSP);
    assert.ok((await waitForFirstFrame(page)) > 0);
    await settle(page);
    assert.deepEqual(await page.evaluate(() => window.violations), []);
    const trace = JSON.parse(await page.evaluate(() => window.wvp.trace()));
    assertClose(trace.vertices.find((v) => v.name === 'A').pixel, EXPECTED_A.pixel, 0.01, 'A.pixel');
    await page.close();
  });

  it('shows the example course page with its three explorers', async () => {
    g.ready();
    const page = await g.page();
    await page.goto(`${g.app.url}web/course.html`);
    const frames = page.locator('iframe.embed');
    assert.equal(await frames.count(), 3);
    const states = [];
    for (let i = 0; i < 3; i++) {
      // Chromium renders no frame out of view: scroll to each, as a reader does.
      await frames.nth(i).scrollIntoViewIfNeeded();
      const frame = await (await frames.nth(i).elementHandle()).contentFrame();
      assert.ok((await waitForFirstFrame(frame)) > 0);
      await settle(frame);
      const shot = await frames.nth(i).screenshot();
      const { share } = await inkOf(g.decoder, shot);
      assert.ok(share > MIN_INK_SHARE, `explorer ${i + 1} is blank`);
      states.push((await frame.evaluate(() => window.wvp.state())).split('&'));
    }
    assert.deepEqual(states[0], ['']);
    assert.ok(states[1].includes('tab=quaternions'), states[1].join('&'));
    for (const pair of ['compact=true', 'readonly=true', 'ship.rotation.euler.yaw_deg=90']) {
      assert.ok(states[2].includes(pair), `${states[2].join('&')} lacks ${pair}`);
    }
    await page.close();
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});
