// Time from navigation start to the explorer's first rendered frame (`window.wvp.firstFrameMs`),
// each load in a new browser with an empty profile (nothing cached, nothing compiled). Prints one line per load,
// then a JSON summary line that scripts/measure.sh reads.
//
//   node first-frame.mjs [loads=5]

import { launch, serve, waitForFirstFrame } from './harness.mjs';

const loads = Number(process.argv[2] ?? 5);
const server = await serve();
const results = [];
try {
  for (let i = 0; i < loads; i++) {
    const browser = await launch();
    try {
      const page = await browser.context.newPage();
      // Let the freshly started browser settle first: a visitor's browser is already running,
      // and on 2 cores its start-up work would otherwise compete with the page's.
      await page.goto('about:blank');
      await page.waitForTimeout(1000);
      await page.goto(server.url);
      const firstFrame = await waitForFirstFrame(page);
      const marks = await page.evaluate(() =>
        Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name, m.startTime])),
      );
      const wasm = await page.evaluate(
        () => performance.getEntriesByType('resource').find((r) => r.name.endsWith('.wasm'))?.responseEnd,
      );
      const phases = {
        boot: marks['wvp-boot'],
        wasmFetched: wasm,
        wasmReady: marks['wvp-wasm-ready'],
        started: marks['wvp-started'],
        firstUi: marks['wvp-first-ui'],
        firstFrame,
      };
      results.push(phases);
      const fmt = (x) => (x === undefined ? '?' : x.toFixed(0));
      console.log(
        `load ${i + 1}: first frame ${fmt(firstFrame)} ms ` +
          `(script ${fmt(phases.boot)}, wasm fetched ${fmt(wasm)}, compiled ${fmt(phases.wasmReady)}, ` +
          `start() resolved ${fmt(phases.started)}, first UI ${fmt(phases.firstUi)})`,
      );
    } finally {
      await browser.close();
    }
  }
} finally {
  await server.close();
}

const sorted = results.map((r) => r.firstFrame).sort((a, b) => a - b);
const median = sorted[Math.floor(sorted.length / 2)];
console.log(JSON.stringify({ loads, firstFrameMs: sorted, medianMs: median }));
