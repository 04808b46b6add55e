// The pointer, touch and keyboard of issue 19 (items 3 and 4) in headless Chromium, on the built
// page (dist/): the wheel over a 3D view in a scrolling host page (another origin, and the same
// origin on web/course.html) scrolls the host and leaves the view's zoom, Ctrl + wheel zooms it;
// a vertical swipe over a number input and over a view on a touch phone scrolls the page and
// changes nothing; Esc then Tab leaves the frame to the host's next element; the keyboard focus
// shows (a pixel check). Build first: scripts/build-web.sh. Run: node --test pointer.test.mjs.

import assert from 'node:assert/strict';
import { describe, it } from 'node:test';

import { FIXTURES, group, inHostPage, settle, waitForFirstFrame } from './harness.mjs';

/** The explorer's state as its link has it (what differs from the defaults). */
const stateOf = (target) => target.evaluate(() => window.wvp.state());

/** Where the rings' view of the Euler tab is in an 800 × 600 frame (dark theme), a spot on it
 * away from the rings: measured on a screenshot. */
const RINGS_VIEW_AT = { x: 40, y: 175 };

/** The observer view of the pipeline tab in web/course.html's first (960 × 640) frame. */
const OBSERVER_AT = { x: 350, y: 230 };

/** Wheel notches of 100 pixels at the pointer, each left to run its course. */
async function notches(page, n, dy = 100) {
  for (let i = 0; i < n; i += 1) {
    await page.mouse.wheel(0, dy);
    await page.waitForTimeout(60);
  }
  await page.waitForTimeout(400);
}

/** Opens `host.html` (another origin) with the explorer at `fragment` in its 800 × 600 frame. */
async function hostPage(g, fragment) {
  const page = await g.page();
  const frame = await inHostPage(page, g.host, `${g.app.url}index.html#${fragment}`);
  return { page, frame };
}

describe('the wheel in a scrolling host page', () => {
  const g = group({ width: 1000, height: 900 }, async (g) => {
    g.app = await g.serve();
    g.host = await g.serve(FIXTURES);
  });

  it('scrolls the host page over an unfocused view (other origin) and leaves its zoom', async () => {
    g.ready();
    const { page, frame } = await hostPage(g, 'tab=euler&theme=dark');
    const box = await page.locator('iframe#explorer').boundingBox();
    await page.mouse.move(box.x + RINGS_VIEW_AT.x, box.y + RINGS_VIEW_AT.y);
    await settle(frame);
    const before = await stateOf(frame);
    await notches(page, 25);
    const scrolled = await page.evaluate(() => window.scrollY);
    assert.ok(scrolled > 100, `the host page scrolled by ${scrolled} px only`);
    const after = await stateOf(frame);
    assert.ok(!/zoom=/.test(after), `a view zoomed: ${after}`);
    assert.equal(after, before, 'the wheel changed the state');
    await page.close();
  });

  it('zooms the view with Ctrl + wheel, and the host page stays', async () => {
    g.ready();
    const { page, frame } = await hostPage(g, 'tab=euler&theme=dark');
    const box = await page.locator('iframe#explorer').boundingBox();
    await page.mouse.move(box.x + RINGS_VIEW_AT.x, box.y + RINGS_VIEW_AT.y);
    await settle(frame);
    await page.keyboard.down('Control');
    await notches(page, 3, -100);
    await page.keyboard.up('Control');
    await settle(frame);
    const state = await stateOf(frame);
    assert.match(state, /views\.gimbal\.zoom=/, `the rings' view did not zoom: ${state}`);
    assert.equal(await page.evaluate(() => window.scrollY), 0, 'the host page scrolled');
    await page.close();
  });

  it('scrolls the course page (same origin) over a view and leaves its zoom', async () => {
    g.ready();
    const page = await g.page();
    await page.goto(`${g.app.url}web/course.html`);
    const first = page.locator('iframe.embed').first();
    const frame = await (await first.elementHandle()).contentFrame();
    await waitForFirstFrame(frame);
    await settle(frame);
    const box = await first.boundingBox();
    await page.mouse.move(box.x + OBSERVER_AT.x, box.y + OBSERVER_AT.y);
    await settle(frame);
    // The explorer's own column scrolls first, to its end; then the course page.
    await notches(page, 60);
    const scrolled = await page.evaluate(() => window.scrollY);
    assert.ok(scrolled > 100, `the course page scrolled by ${scrolled} px only`);
    const state = await stateOf(frame);
    assert.ok(!/zoom=/.test(state), `a view zoomed: ${state}`);
    await page.close();
  });

  it('lets Esc then Tab leave the frame for the next element of the host page', async () => {
    g.ready();
    const { page, frame } = await hostPage(g, 'tab=euler&theme=dark');
    const hostFocus = () =>
      page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
    await page.focus('#before');
    for (const key of ['Tab', 'Tab', 'Tab', 'Tab', 'Tab']) {
      await page.keyboard.press(key);
      await settle(frame, { quietMs: 150 });
    }
    assert.equal(await hostFocus(), 'explorer', 'Tab went into the explorer');
    await page.keyboard.press('Escape');
    await settle(frame, { quietMs: 150 });
    await page.keyboard.press('Tab');
    assert.equal(await hostFocus(), 'after', 'Esc then Tab should reach the link after the frame');
    await page.close();
  });

  it('shows the keyboard focus on the tab bar and on the skip links', async () => {
    g.ready();
    const { page, frame } = await hostPage(g, 'tab=euler&theme=dark');
    const el = page.locator('iframe#explorer');
    // The accent of the dark theme, #8cc4ff: the focus ring.
    const ringPixels = async (clip) => {
      const png = await el.screenshot();
      return frame.evaluate(
        async ({ base64, clip }) => {
          const img = new Image();
          img.src = `data:image/png;base64,${base64}`;
          await img.decode();
          const c = document.createElement('canvas');
          c.width = img.width;
          c.height = img.height;
          const ctx = c.getContext('2d');
          ctx.drawImage(img, 0, 0);
          const d = ctx.getImageData(clip.x, clip.y, clip.width, clip.height).data;
          let n = 0;
          for (let i = 0; i < d.length; i += 4) {
            const near = (v, w) => Math.abs(v - w) <= 10;
            if (near(d[i], 0x8c) && near(d[i + 1], 0xc4) && near(d[i + 2], 0xff)) {
              n += 1;
            }
          }
          return n;
        },
        { base64: png.toString('base64'), clip },
      );
    };
    // The selected tab, "Euler angles", at about (390..487, 3..26) of the frame.
    const tabClip = { x: 380, y: 0, width: 118, height: 32 };
    const skipClip = { x: 0, y: 0, width: 240, height: 50 };
    const unfocused = await ringPixels(tabClip);
    await page.focus('#before');
    // The screen reader layer's "Turn on" button (the frame's first stop), into the canvas, the
    // three skip links, then the tab bar.
    await page.keyboard.press('Tab');
    assert.equal(
      await frame.evaluate(() => document.activeElement?.textContent),
      'Turn on screen reader support',
    );
    await page.keyboard.press('Tab');
    await settle(frame, { quietMs: 150 });
    await page.keyboard.press('Tab');
    await settle(frame, { quietMs: 150 });
    const onSkip = await ringPixels(skipClip);
    assert.ok(onSkip > 150, `the focused skip link shows no ring (${onSkip} px)`);
    for (let i = 0; i < 3; i += 1) {
      await page.keyboard.press('Tab');
      await settle(frame, { quietMs: 150 });
    }
    const focused = await ringPixels(tabClip);
    assert.ok(
      focused > unfocused + 150,
      `the focused tab looks like the unfocused one (${unfocused} → ${focused} ring px)`,
    );
    await page.close();
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

describe('one finger on a touch phone', () => {
  const g = group({ width: 390, height: 844, mobile: true }, async (g) => {
    g.app = await g.serve();
  });

  /** A one-finger swipe from (x, y) by dy through the DevTools Protocol, in steps. */
  async function swipe(page, cdp, x, y, dy) {
    const at = (py) => [{ x, y: py }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(y) });
    const steps = 12;
    for (let i = 1; i <= steps; i += 1) {
      await cdp.send('Input.dispatchTouchEvent', {
        type: 'touchMove',
        touchPoints: at(y + (dy * i) / steps),
      });
      await page.waitForTimeout(16);
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await settle(page);
  }

  it('scrolls the page over a number input and over a view, changing nothing', async () => {
    g.ready();
    const page = await g.page();
    await page.goto(`${g.app.url}index.html#tab=euler&theme=dark`);
    await waitForFirstFrame(page);
    await settle(page);
    const cdp = await page.context().newCDPSession(page);
    const before = await stateOf(page);
    const shot0 = await page.screenshot();
    // Upwards from 4 px below the Pitch field (169..245, 163..185): the "sy" case.
    await swipe(page, cdp, 207, 189, -120);
    assert.equal(await stateOf(page), before, 'the swipe changed an input');
    const shot1 = await page.screenshot();
    assert.ok(!shot0.equals(shot1), 'the page did not scroll');
    // On the field itself, downwards: the page scrolls back, the field keeps its value.
    await swipe(page, cdp, 207, 174 - 120 + 40, 100);
    assert.equal(await stateOf(page), before, 'the swipe on the field changed it');
    // Over the rings' view (about 8..382, 305..575 at the top of the page).
    await swipe(page, cdp, 200, 200, 150);
    const top = await page.screenshot();
    await swipe(page, cdp, 40, 420, -200);
    assert.equal(await stateOf(page), before, 'the swipe orbited the view');
    assert.ok(!top.equals(await page.screenshot()), 'the page did not scroll over the view');
    await page.close();
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});
