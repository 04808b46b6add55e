// The SCORM 1.2 package (dist/wvp-explorer-scorm12.zip) in an LMS: the zip is unpacked and its
// SCO served inside a host page whose `window.API` is scorm-again's SCORM 1.2 runtime, an
// LMS-side implementation. Build first: scripts/build-web.sh --scorm. Run: node --test
// scorm.test.mjs (in this folder).
//
// The test answers through `window.wvp.exercise` (the page's API for host pages). A build whose
// page has no such API yet (the exercises tab not merged) is tested against a stub of it, so the
// SCORM side can be tested alone: the log says which ran.

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { copyFile, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { homedir, tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, describe, it } from 'node:test';
import { fileURLToPath } from 'node:url';

import { DIST_DIR, beforeAll, launch, serve, waitForFirstFrame, watch } from './harness.mjs';

const ZIP = join(DIST_DIR, 'wvp-explorer-scorm12.zip');

/** scorm-again's browser build, which defines the global `Scorm12API`. */
function scormAgainFile() {
  const root = fileURLToPath(new URL('./node_modules/scorm-again/', import.meta.url));
  for (const name of ['dist/scorm12.min.js', 'dist/scorm12.js']) {
    if (existsSync(join(root, name))) {
      return join(root, name);
    }
  }
  throw new Error(`no SCORM 1.2 browser build in ${root}/dist`);
}

/** The host page: an LMS's frame around the SCO. `lms(setup)` starts an attempt. */
const HOST_PAGE = `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>LMS</title>
<link rel="icon" href="data:,">
<script src="scorm-again.js"></script>
<script>
  window.lms = function (setup) {
    window.API = new Scorm12API({ autocommit: false, lmsCommitUrl: false, logLevel: 5 });
    if (setup.cmi) {
      window.API.loadFromJSON(setup.cmi);
    }
    window.sets = [];
    window.calls = [];
    window.API.on("LMSSetValue.cmi.*", function (element, value) {
      window.sets.push([element, value]);
    });
    ["LMSInitialize", "LMSCommit", "LMSFinish"].forEach(function (name) {
      window.API.on(name, function () {
        window.calls.push(name);
      });
    });
    var frame = document.createElement("iframe");
    frame.id = "sco";
    frame.style.cssText = "width:1200px;height:760px;border:0";
    frame.src = setup.launch;
    document.body.appendChild(frame);
  };
  // The last value the SCO set for each element: what the LMS stores.
  window.stored = function () {
    var out = {};
    window.sets.forEach(function (s) { out[s[0]] = s[1]; });
    return out;
  };
</script></head><body></body></html>
`;

/** Stands in for `window.wvp.exercise` where the page has none: parts a and b, keys 1 and 2. */
const STUB = () => {
  const listeners = [];
  let current = null;
  const topics = [
    'quaternion_algebra', 'axis_angle', 'quaternion_to_matrix', 'rotate_vector',
    'euler_to_quaternion', 'gimbal_lock', 'world_local', 'world_matrix', 'view_matrix',
    'projection', 'vertex_pipeline', 'clip_planes',
  ];
  const exercise = {
    stub: true,
    topics: () => topics.map((id) => ({ id, title: id })),
    start(topic, seed) {
      if (!topics.includes(topic)) {
        return { ok: false, error: `unknown topic ${topic}` };
      }
      current = { topic, seed };
      return { ok: true };
    },
    question: () => current && { ...current, parts: [{ id: 'a' }, { id: 'b' }] },
    submit(answer) {
      const part = (id, value) => {
        const right = JSON.stringify(answer[id]) === JSON.stringify([value]);
        return { id, answered: id in answer, right, cells: [right], mistakes: [], notes: [],
          consistent_with_previous: false, score: right ? 1 : 0, max: 1 };
      };
      const parts = [part('a', 1), part('b', 2)];
      const score = parts.reduce((s, p) => s + p.score, 0);
      const report = { topic: current.topic, seed: current.seed, parts, score, max: 2,
        first_wrong: parts.find((p) => !p.right)?.id ?? null };
      listeners.forEach((f) => f(report));
      return report;
    },
    on(name, f) {
      listeners.push(f);
      return () => listeners.splice(listeners.indexOf(f), 1);
    },
  };
  let wvp;
  Object.defineProperty(window, 'wvp', {
    configurable: true,
    get: () => wvp,
    set(v) {
      wvp = v;
      if (v && !v.exercise) {
        v.exercise = exercise;
      }
    },
  });
};

/** The `wvp` binary that scripts/test.sh has built, for the real page's keys. */
function wvpBinary() {
  const target = process.env.CARGO_TARGET_DIR ?? join(homedir(), '.cache', 'wvp-explorer', 'target');
  return process.env.WVP_BIN ?? join(target, 'debug', 'wvp');
}

/** An answer that scores full marks. */
function keyOf(stubbed, topic, seed) {
  if (stubbed) {
    return { a: [1], b: [2] };
  }
  const key = JSON.parse(
    execFileSync(wvpBinary(), ['exercise', 'key', '--topic', topic, '--seed', String(seed), '--format', 'json'],
      { encoding: 'utf8' }),
  );
  return key.values;
}

describe('SCORM 1.2 package in an LMS (scorm-again)', () => {
  let dir;
  let server;
  let browser;
  let page;
  let manifest;
  let stubbed;
  const problems = [];

  const ready = beforeAll(setup);

  async function setup() {
    assert.ok(existsSync(ZIP), `${ZIP} is missing: run scripts/build-web.sh --scorm`);
    dir = await mkdtemp(join(tmpdir(), 'wvp-scorm-'));
    execFileSync('python3', ['-m', 'zipfile', '-e', ZIP, dir]);
    manifest = await readFile(join(dir, 'imsmanifest.xml'), 'utf8');
    await copyFile(scormAgainFile(), join(dir, 'scorm-again.js'));
    await writeFile(join(dir, 'host.html'), HOST_PAGE);
    server = await serve(dir);
    browser = await launch({ width: 1280, height: 800 });
    // Does this build's page have the exercise API? Probe once without the stub.
    const probe = await browser.context.newPage();
    await probe.goto(`${server.url}wvp-explorer.html`);
    await waitForFirstFrame(probe, 60_000);
    stubbed = !(await probe.evaluate(() => typeof window.wvp?.exercise?.submit === 'function'));
    await probe.close();
    console.log(`# window.wvp.exercise: ${stubbed ? 'a stub (the page has none)' : 'the page\'s own'}`);
    if (stubbed) {
      // In the SCO page itself, before everything else: an init script may come too late for a
      // frame that a page creates at once.
      await writeFile(join(dir, 'exercise-stub.js'), `(${STUB})();\n`);
      const sco = join(dir, 'wvp-explorer.html');
      const html = await readFile(sco, 'utf8');
      const withStub = html.replace('<meta charset="utf-8">', '<meta charset="utf-8"><script src="exercise-stub.js"></script>');
      assert.notEqual(withStub, html);
      await writeFile(sco, withStub);
    }
    page = watch(await browser.context.newPage(), problems);
    if (process.env.WVP_DEBUG) {
      page.on('console', (msg) => console.log(`# console: ${msg.text()}`));
    }
  }

  after(async () => {
    await browser?.close();
    await server?.close();
    if (dir) {
      await rm(dir, { recursive: true, force: true });
    }
  });

  it('has a well-formed SCORM 1.2 manifest with one SCO and a mastery score', () => {
    ready();
    execFileSync('xmllint', ['--noout', join(dir, 'imsmanifest.xml')]);
    assert.match(manifest, /xmlns="http:\/\/www\.imsproject\.org\/xsd\/imscp_rootv1p1p2"/);
    assert.match(manifest, /xmlns:adlcp="http:\/\/www\.adlnet\.org\/xsd\/adlcp_rootv1p2"/);
    assert.match(manifest, /<schemaversion>1\.2<\/schemaversion>/);
    assert.match(manifest, /<adlcp:masteryscore>80<\/adlcp:masteryscore>/);
    assert.equal(manifest.match(/adlcp:scormtype="sco"/g)?.length, 1);
    for (const file of manifest.matchAll(/<file href="([^"]+)"/g)) {
      assert.ok(existsSync(join(dir, file[1])), `${file[1]} is listed but not in the zip`);
    }
    const href = /<resource [^>]*href="([^"]+)"/.exec(manifest)[1];
    assert.ok(href.startsWith('wvp-explorer.html'), href);
  });

  it('packages another assignment without a build, and refuses a malformed one', async () => {
    ready();
    const script = fileURLToPath(new URL('../../scripts/scorm-package.sh', import.meta.url));
    const out = join(dir, 'other.zip');
    execFileSync('bash', [script, '--exercises', 'world_matrix:3,projection', '--mastery', '70',
      '--title', 'Lecture 5 & the matrices', '--out', out], { stdio: 'pipe' });
    const other = join(dir, 'other');
    execFileSync('python3', ['-m', 'zipfile', '-e', out, other]);
    execFileSync('xmllint', ['--noout', join(other, 'imsmanifest.xml')]);
    const xml = await readFile(join(other, 'imsmanifest.xml'), 'utf8');
    assert.match(xml, /href="wvp-explorer\.html\?exercises=world_matrix:3,projection&amp;mastery=70"/);
    assert.match(xml, /<adlcp:masteryscore>70<\/adlcp:masteryscore>/);
    assert.match(xml, /<title>Lecture 5 &amp; the matrices<\/title>/);
    for (const bad of [['--exercises', 'World Matrix'], ['--mastery', '101'], ['--frobnicate']]) {
      assert.throws(() => execFileSync('bash', [script, ...bad, '--out', out], { stdio: 'pipe' }),
        (err) => err.status === 1 && /error: /.test(err.stderr.toString()), bad.join(' '));
    }
  });

  /** Starts an attempt and waits until the shim has begun the assignment. */
  async function attempt(cmi, query) {
    await page.goto(`${server.url}host.html`);
    await page.evaluate((setup) => window.lms(setup), { cmi, launch: `wvp-explorer.html${query}` });
    const frame = page.frameLocator('#sco');
    await page
      .waitForFunction(() => document.getElementById('sco')?.contentWindow?.wvpScorm?.state?.ready, undefined, {
        timeout: 60_000,
        polling: 100,
      })
      .catch(async (err) => {
        // What the SCO shows usually says why it did not start.
        const shown = await page.evaluate(() => {
          const w = document.getElementById('sco')?.contentWindow;
          return JSON.stringify({
            url: w?.location.href,
            status: w?.document.getElementById('wvp-status')?.innerText,
            wvp: typeof w?.wvp,
            exercise: typeof w?.wvp?.exercise,
            stub: w?.wvp?.exercise?.stub,
            descriptor: String(Object.getOwnPropertyDescriptor(w, 'wvp')?.set),
            firstFrame: w?.wvp?.firstFrameMs,
            scorm: typeof w?.wvpScorm,
          });
        });
        throw new Error(`${err.message}\nthe SCO: ${shown}\n${problems.join('\n')}`);
      });
    await frame.locator('#wvp-scorm').waitFor();
    return page.frames().find((f) => f.url().includes('wvp-explorer.html'));
  }

  /** The attempt's end: the LMS removes the SCO's frame. */
  async function leave() {
    await page.evaluate(() => document.getElementById('sco').remove());
    await page.waitForFunction(() => window.calls.includes('LMSFinish'), undefined, { timeout: 5000 });
    return page.evaluate(() => ({ stored: window.stored(), calls: window.calls }));
  }

  /**
   * What the LMS has stored once the shim has reported a check (the page may tell its listeners
   * after `submit` has returned): waits until suspend_data is `expected`.
   */
  async function storedWhen(expected) {
    await page
      .waitForFunction((data) => window.stored()['cmi.suspend_data'] === data, expected, { timeout: 10_000 })
      .catch(() => {});
    return page.evaluate(() => window.stored());
  }

  async function answer(frame, topic, seed, values) {
    return frame.evaluate(([t, s, v]) => {
      const started = window.wvp.exercise.start(t, s);
      if (!started.ok) {
        throw new Error(started.error);
      }
      return window.wvp.exercise.submit(v);
    }, [topic, seed, values]);
  }

  it('reports the score and status, keeps progress and resumes from suspend_data', async () => {
    ready();
    const query = '?exercises=world_matrix:3,view_matrix:7';
    const cmi = { core: { student_id: 's-1', student_name: 'Student, A', entry: 'ab-initio' },
      student_data: { mastery_score: '80' } };
    let frame = await attempt(cmi, query);
    assert.equal(await frame.evaluate(() => window.wvpScorm.connected), true);
    // The shim took its parameters off the address, so the explorer does not list them.
    assert.equal(await frame.evaluate(() => location.search), '');
    assert.match(await frame.locator('#wvp-scorm').innerText(), /Exercise 1 of 2/);
    assert.match(await frame.locator('#wvp-scorm').innerText(), /records each check/);

    // The first exercise right, the second left blank: 50 of 100, one of two still unchecked.
    const first = await answer(frame, 'world_matrix', 3, keyOf(stubbed, 'world_matrix', 3));
    assert.equal(first.score, first.max, JSON.stringify(first));
    let stored = await storedWhen('1;0;world_matrix:3:100:1');
    assert.equal(stored['cmi.core.score.raw'], '50');
    assert.equal(stored['cmi.core.score.min'], '0');
    assert.equal(stored['cmi.core.score.max'], '100');
    assert.equal(stored['cmi.core.lesson_status'], 'incomplete');
    assert.equal(stored['cmi.suspend_data'], '1;0;world_matrix:3:100:1');
    const second = await answer(frame, 'view_matrix', 7, {});
    assert.equal(second.score, 0);
    stored = await storedWhen('1;1;world_matrix:3:100:1,view_matrix:7:0:1');
    assert.equal(stored['cmi.core.score.raw'], '50');
    assert.equal(stored['cmi.core.lesson_status'], 'failed');
    assert.equal(stored['cmi.suspend_data'], '1;1;world_matrix:3:100:1,view_matrix:7:0:1');
    assert.ok((await page.evaluate(() => window.calls)).includes('LMSCommit'));
    // The LMS took every value (the bar would name one it refused).
    const bar = await frame.locator('#wvp-scorm').innerText();
    assert.match(bar, /score 50 of 100, failed/);
    assert.doesNotMatch(bar, /did not take/);

    let end = await leave();
    assert.match(end.stored['cmi.core.session_time'], /^\d{4}:\d{2}:\d{2}\.\d{2}$/);
    assert.equal(end.stored['cmi.core.exit'], 'suspend');
    assert.deepEqual(end.calls.filter((c) => c === 'LMSInitialize'), ['LMSInitialize']);

    // The student comes back: the LMS hands the SCO its suspend_data, and the progress is there.
    const back = { core: { ...cmi.core, entry: 'resume', lesson_status: 'failed', score: { raw: '50' } },
      student_data: cmi.student_data, suspend_data: end.stored['cmi.suspend_data'] };
    frame = await attempt(back, query);
    const state = await frame.evaluate(() => window.wvpScorm.state);
    assert.equal(state.current, 1);
    assert.deepEqual(state.set.map((e) => [e.topic, e.seed, e.percent, e.tries]),
      [['world_matrix', 3, 100, 1], ['view_matrix', 7, 0, 1]]);
    assert.match(await frame.locator('#wvp-scorm').innerText(), /Exercise 2 of 2/);
    // Now the second one right too: passed, 100.
    await answer(frame, 'view_matrix', 7, keyOf(stubbed, 'view_matrix', 7));
    stored = await storedWhen('1;1;world_matrix:3:100:1,view_matrix:7:100:2');
    assert.equal(stored['cmi.core.score.raw'], '100');
    assert.equal(stored['cmi.core.lesson_status'], 'passed');
    assert.equal(stored['cmi.suspend_data'], '1;1;world_matrix:3:100:1,view_matrix:7:100:2');
    end = await leave();
    assert.match(end.stored['cmi.core.session_time'], /^\d{4}:\d{2}:\d{2}\.\d{2}$/);
    assert.deepEqual(problems, []);
  });

  it('keeps the largest assignment within 4,096 characters of suspend_data', async () => {
    ready();
    const frame = await attempt({ core: { student_id: 's-2' } },
      `?exercises=${Array.from({ length: 100 }, (_, i) => `quaternion_to_matrix:${999999900 + i}`).join(',')}`);
    const { longest, length, full } = await frame.evaluate(() => {
      const ids = window.wvp.exercise.topics().map((t) => t.id);
      const longestId = ids.reduce((a, b) => (b.length > a.length ? b : a));
      const set = Array.from({ length: 100 }, () => ({ topic: longestId, seed: 999999999, percent: 100, tries: 99 }));
      return { longest: longestId, length: window.wvpScorm.encode({ current: 99, set }).length,
        full: window.wvpScorm.state.set.length };
    });
    assert.equal(full, 100);
    assert.ok(length <= 4096, `${longest}: ${length} characters`);
    // Every exercise checked once: all 100 entries stored, and the LMS accepted it.
    for (let i = 0; i < 100; i += 1) {
      await answer(frame, 'quaternion_to_matrix', 999999900 + i, {});
    }
    await page.waitForFunction(
      () => (window.stored()['cmi.suspend_data'] ?? '').split(',').length === 100, undefined, { timeout: 20_000 },
    );
    const stored = await page.evaluate(() => window.stored());
    const data = stored['cmi.suspend_data'];
    assert.ok(data.length <= 4096, `${data.length}`);
    assert.equal(data.split(';')[2].split(',').length, 100);
    assert.equal(await page.evaluate(() => window.API.cmi.suspend_data), data);
    assert.equal(stored['cmi.core.lesson_status'], 'failed');
    await leave();
  });

  it('works without an LMS and says that nothing is recorded', async () => {
    ready();
    const alone = await browser.context.newPage();
    await alone.goto(`${server.url}wvp-explorer.html?exercises=world_matrix:1,no_such_topic:2`);
    // The bar is there before the explorer has started the assignment ("Starting the exercises…").
    await alone.waitForFunction(() => window.wvpScorm?.state?.ready, undefined, { timeout: 90_000, polling: 100 });
    await alone.locator('#wvp-scorm', { hasText: 'Exercise 1 of 1' }).waitFor({ timeout: 10_000 });
    const text = await alone.locator('#wvp-scorm').innerText();
    assert.match(text, /nothing is recorded/);
    assert.match(text, /Exercise 1 of 1/);
    assert.match(text, /Not an exercise of this explorer: no_such_topic:2/);
    const report = await answer(alone, 'world_matrix', 1, keyOf(stubbed, 'world_matrix', 1));
    assert.equal(report.score, report.max);
    await alone.waitForFunction(() => window.wvpScorm.state.set[0].percent === 100, undefined, { timeout: 10_000 });
    assert.match(await alone.locator('#wvp-scorm').innerText(), /best 100 %/);
    assert.equal(await alone.evaluate(() => window.wvpScorm.timespan(3723456)), '0001:02:03.46');
    await alone.close();
  });
});
