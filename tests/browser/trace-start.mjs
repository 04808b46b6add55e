// Where the time to the first frame goes, for the explorer and the bare app: each page is loaded
// under Chromium's tracing (V8's wasm events, thread CPU time), alternating, and the figures of
// the trace up to 60 ms after the first UI pass (its paint) are printed, as means over the loads.
// A measurement, not a test (README, "Performance").
//
//   node trace-start.mjs --bare DIR [--loads 3] [--keep DIR]
//
// - CPU per thread group: where the two cores went (the renderer's main thread, its pool, where
//   V8's optimizing compiler runs, the GPU process, the browser).
// - lazy compiles on the main thread: V8 compiles each wasm function when it first runs; their
//   count, wall time and processor time (wall well above processor time: the thread waited for
//   a core).
// - optimizing compiles: V8's background recompilation of hot functions, processor time.
// With --keep, the traces are written there (open them in chrome://tracing or Perfetto).

import { writeFile } from 'node:fs/promises';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';

import { DIST_DIR, launch, serve } from './harness.mjs';

const { values: opts } = parseArgs({
  options: { bare: { type: 'string' }, loads: { type: 'string', default: '3' }, keep: { type: 'string' } },
});
if (!opts.bare) {
  console.error('usage: node trace-start.mjs --bare DIR [--loads 3] [--keep DIR]');
  process.exit(2);
}
const LOADS = Number(opts.loads);
const CATEGORIES = ['toplevel', 'v8.wasm', 'disabled-by-default-v8.wasm.detailed', 'blink.user_timing', 'devtools.timeline'];

/** One load of `url` under tracing; the trace's events. */
async function traced(url) {
  const browser = await launch({ width: 1280, height: 800 });
  try {
    const page = await browser.context.newPage();
    // The bare app reports its first UI pass in a global: make it a mark, as the explorer's.
    await page.addInitScript(() => {
      let value;
      Object.defineProperty(window, '__spike_first_ui_ms', {
        set(v) {
          value = v;
          performance.mark('wvp-first-ui');
        },
        get: () => value,
      });
    });
    await page.goto('about:blank');
    const cdp = await page.context().newCDPSession(page);
    const events = [];
    cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
    const complete = new Promise((ok) => cdp.once('Tracing.tracingComplete', ok));
    await cdp.send('Tracing.start', {
      traceConfig: { includedCategories: CATEGORIES, recordMode: 'recordAsMuchAsPossible' },
      transferMode: 'ReportEvents',
    });
    await page.goto(url);
    await page.waitForFunction(() => performance.getEntriesByName('wvp-first-ui').length > 0, null, {
      timeout: 30_000,
    });
    await page.waitForTimeout(300);
    await cdp.send('Tracing.end');
    await complete;
    return events;
  } finally {
    await browser.close();
  }
}

/** The figures of one trace, up to 60 ms after the first UI pass. */
function figures(events) {
  const nav = events.find((e) => e.name === 'navigationStart');
  const mark = events.find((e) => e.name === 'wvp-first-ui' && e.cat.includes('user_timing'));
  if (!nav || !mark) {
    throw new Error('the trace lacks navigationStart or the first UI mark');
  }
  const end = mark.ts + 60_000;
  const names = new Map();
  for (const e of events) {
    if (e.ph === 'M' && (e.name === 'thread_name' || e.name === 'process_name')) {
      names.set(`${e.name}:${e.pid}:${e.name === 'thread_name' ? e.tid : ''}`, e.args.name);
    }
  }
  const group = (e) =>
    `${names.get(`process_name:${e.pid}:`) ?? e.pid} / ${(names.get(`thread_name:${e.pid}:${e.tid}`) ?? String(e.tid)).replace(/\d+$/, '')}`;
  const f = { firstUi: (mark.ts - nav.ts) / 1000, cpu: {}, lazy: 0, lazyWall: 0, lazyCpu: 0, optimizingCpu: 0 };
  for (const e of events) {
    if (e.ph !== 'X' || e.ts > end || e.ts + (e.dur ?? 0) < nav.ts) {
      continue;
    }
    const cpu = (e.tdur ?? 0) / 1000;
    if (e.name === 'ThreadControllerImpl::RunTask' || e.name === 'ThreadPool_RunTask') {
      f.cpu[group(e)] = (f.cpu[group(e)] ?? 0) + cpu;
    } else if (e.name === 'wasm.CompileLazy' && e.pid === nav.pid && e.tid === nav.tid) {
      f.lazy += 1;
      f.lazyWall += e.dur / 1000;
      f.lazyCpu += cpu;
    } else if (e.name === 'wasm.TopTierCompilation') {
      f.optimizingCpu += cpu;
    }
  }
  return f;
}

const apps = { explorer: await serve(DIST_DIR), bare: await serve(resolve(opts.bare)) };
const sums = {};
try {
  for (let i = 0; i < LOADS; i++) {
    for (const [app, server] of Object.entries(apps)) {
      const events = await traced(`${server.url}index.html`);
      if (opts.keep) {
        await writeFile(join(opts.keep, `${app}-${i + 1}.json`), JSON.stringify(events));
      }
      const f = figures(events);
      const s = (sums[app] ??= { firstUi: 0, cpu: {}, lazy: 0, lazyWall: 0, lazyCpu: 0, optimizingCpu: 0 });
      for (const k of ['firstUi', 'lazy', 'lazyWall', 'lazyCpu', 'optimizingCpu']) {
        s[k] += f[k] / LOADS;
      }
      for (const [g, c] of Object.entries(f.cpu)) {
        s.cpu[g] = (s.cpu[g] ?? 0) + c / LOADS;
      }
      console.log(`load ${i + 1}, ${app}: first UI pass ends ${f.firstUi.toFixed(0)} ms after navigation start (traced)`);
    }
  }
} finally {
  for (const server of Object.values(apps)) {
    await server.close();
  }
}

const ms = (v) => `${v.toFixed(0)} ms`;
for (const [app, s] of Object.entries(sums)) {
  const total = Object.values(s.cpu).reduce((a, b) => a + b, 0);
  console.log(`\n${app}, mean of ${LOADS} traced loads, to 60 ms after the first UI pass (${ms(s.firstUi)}):`);
  console.log(`  processor time, all threads: ${ms(total)}`);
  for (const [g, c] of Object.entries(s.cpu).sort((a, b) => b[1] - a[1]).slice(0, 6)) {
    console.log(`    ${ms(c).padStart(7)}  ${g}`);
  }
  console.log(
    `  lazy compiles on the main thread: ${s.lazy.toFixed(0)}, ${ms(s.lazyWall)} wall, ${ms(s.lazyCpu)} processor`,
  );
  console.log(`  optimizing compiles (background): ${ms(s.optimizingCpu)} processor`);
}
