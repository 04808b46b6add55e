// Accessibility in headless Chromium (issue 19): axe-core on every tab in both themes, on the
// text view and on the course page; the DevTools Protocol's accessibility tree against the
// mirrored DOM layer (`?a11y=on`); the explorer driven only through the mirrored elements, as a
// screen reader drives it; the Tab order from a host page; the text view of every tab; and the
// transcript of the Starship pipeline tab (transcripts/starship.txt, kept in git).
// Build first: scripts/build-web.sh. Run: node --test a11y.test.mjs (in this folder).
import assert from 'node:assert/strict';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { describe, it } from 'node:test';
import { fileURLToPath } from 'node:url';

import { AT_1280, FIXTURES, clickAt, group, inHostPage, settle, until, waitForFirstFrame } from './harness.mjs';

const require = createRequire(import.meta.url);
/** axe-core, pinned in package.json; evaluated through the DevTools Protocol (no CSP applies). */
const AXE_SOURCE = await readFile(require.resolve('axe-core/axe.min.js'), 'utf8');
/** WCAG 2.0 and 2.1, levels A and AA: what the conformance report claims. */
const WCAG_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
const TABS = ['pipeline', 'quaternions', 'euler', 'exercises', 'notes'];
const THEMES = ['light', 'dark'];
const TRANSCRIPT = fileURLToPath(new URL('./transcripts/starship.txt', import.meta.url));
/** The mirrored elements: those egui-a11y-dom puts in its layer, each with an id of its own. */
const MIRRORED = '.eguia11y-layer [id]';
/** The DevTools Protocol's name of an ARIA role, where the two differ. */
const CDP_ROLE = { img: 'image' };

// --- Helpers -------------------------------------------------------------------------------------

/** Loads `query` + `fragment` of the explorer in `page` and waits for its first quiet frame. */
async function open(page, url) {
  // A new document each time: a URL that differs only in its fragment would not reload.
  await page.goto('about:blank');
  await page.goto(url);
  await waitForFirstFrame(page);
  await settle(page);
}

/** axe-core's violations in `target` (a page or a frame), each in one readable line. */
async function axeViolations(target, context = 'document') {
  if (!(await target.evaluate(() => typeof window.axe === 'object'))) {
    await target.evaluate(AXE_SOURCE);
  }
  const violations = await target.evaluate(
    async ({ tags, context }) => {
      const root = context === 'document' ? document : document.querySelector(context);
      const r = await window.axe.run(root, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] });
      return r.violations.map((v) => ({
        id: v.id,
        impact: v.impact,
        help: v.help,
        nodes: v.nodes.map((n) => `${n.target.join(' ')}: ${n.failureSummary?.split('\n').slice(1).join(' ')}`),
      }));
    },
    { tags: WCAG_TAGS, context },
  );
  return violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 3).join(' | ')}`);
}

/** The page's accessibility tree through the DevTools Protocol (a frame's with `frameId`). */
async function axTree(page, frameId) {
  const cdp = await page.context().newCDPSession(page);
  try {
    await cdp.send('Accessibility.enable');
    const { nodes } = await cdp.send('Accessibility.getFullAXTree', frameId ? { frameId } : {});
    return nodes;
  } finally {
    await cdp.detach();
  }
}

/**
 * Chromium's DevTools Protocol hands some strings (valuetext) over as UTF-8 bytes read as
 * Latin-1 ("120Â°" for "120°", on a plain page too): read them back as UTF-8.
 */
const latin1 = (s) => Buffer.from(s, 'latin1').toString('utf8');

const text = (v) => (v?.value === undefined || v?.value === null ? '' : String(v.value)).trim();

/**
 * The tree in reading order (depth first, as a screen reader's virtual cursor walks it): one
 * entry per node that a screen reader speaks (not ignored; not a nameless generic container;
 * not text that only repeats its parent's name), with role, name and value.
 */
function readingOrder(nodes) {
  const byId = new Map(nodes.map((n) => [n.nodeId, n]));
  const root = nodes.find((n) => !n.parentId);
  const out = [];
  const silent = new Set(['none', 'generic', 'GenericContainer', 'InlineTextBox', 'LineBreak', 'RootWebArea']);
  const walk = (n, parent) => {
    if (!n) {
      return;
    }
    const role = text(n.role);
    const name = text(n.name);
    // A screen reader says a value's text where there is one ("120°", not 120).
    const valuetext = n.properties?.find((p) => p.name === 'valuetext')?.value.value;
    const value = valuetext ? latin1(String(valuetext)) : text(n.value);
    const repeats = role === 'StaticText' && (!name || name === parent.name || name === parent.value);
    const spoken = !n.ignored && !(silent.has(role) && !name) && !repeats && role !== 'InlineTextBox';
    if (spoken) {
      out.push({ role, name, value, description: text(n.description), backendDOMNodeId: n.backendDOMNodeId });
    }
    for (const id of n.childIds ?? []) {
      walk(byId.get(id), spoken && role !== 'StaticText' ? { name, value } : parent);
    }
  };
  walk(root, { name: '', value: '' });
  return out;
}

/** One line as a screen reader would say it: "role: name = value (description)". */
const say = (e) => `${e.role}: ${e.name}${e.value ? ` = ${e.value}` : ''}${e.description ? ` (${e.description})` : ''}`;

/** A number as the explorer shows it with 2 decimals: real minus sign, "−0.00" as "0.00". */
function shown(x, decimals = 2) {
  const s = x.toFixed(decimals);
  return (/^-0\.0*$/.test(s) ? s.slice(1) : s).replace('-', '−');
}

/** The mirrored element with ARIA `role` (or one of `roles`) and accessible name `name`. */
function mirrored(target, roles, name) {
  return target.evaluateHandle(
    ({ roles, name, selector }) => {
      const implicit = (el) => {
        if (el.getAttribute('role')) {
          return el.getAttribute('role');
        }
        if (el.tagName === 'BUTTON') {
          return 'button';
        }
        if (el.tagName === 'INPUT') {
          return { number: 'spinbutton', range: 'slider', checkbox: 'checkbox' }[el.type] ?? 'textbox';
        }
        return '';
      };
      const nameOf = (el) =>
        (el.getAttribute('aria-label') ??
          (el.getAttribute('aria-labelledby') || '')
            .split(' ')
            .map((id) => document.getElementById(id)?.textContent ?? '')
            .join(' ')) ||
        el.textContent;
      return (
        [...document.querySelectorAll(selector)].find(
          (el) => roles.includes(implicit(el)) && nameOf(el).trim() === name,
        ) ?? null
      );
    },
    { roles: [roles].flat(), name, selector: MIRRORED },
  );
}

/** A mirrored element that must exist. */
async function need(target, roles, name) {
  const h = await mirrored(target, roles, name);
  if (!(await h.evaluate((el) => el !== null))) {
    throw new Error(`no mirrored ${[roles].flat().join('/')} named "${name}"`);
  }
  return h;
}

/** What a screen reader does to activate an element: a DOM click (no pointer). */
async function activate(target, roles, name) {
  const h = await need(target, roles, name);
  const before = await target.evaluate(() => window.wvp.frameCount);
  await h.evaluate((el) => {
    el.focus();
    el.click();
  });
  await target.waitForFunction((n) => window.wvp.frameCount > n, before, { timeout: 5000 }).catch(() => {});
  await settle(target);
}

/** What a screen reader does to type a value into a field: focus, set, input, change, Enter. */
async function setValue(target, page, roles, name, value) {
  const h = await need(target, roles, name);
  await h.evaluate((el, value) => {
    el.focus();
    el.value = value;
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }, value);
  await page.keyboard.press('Enter');
  await settle(target);
}

/** Opens the text view: the mirrored "Text view" button when the layer is on, else a click. */
async function openTextView(page) {
  const h = await mirrored(page, 'button', 'Text view');
  if (await h.evaluate((el) => el !== null)) {
    await h.evaluate((el) => el.click());
  } else {
    await clickAt(page, AT_1280.textView);
  }
  await until(page, () => document.getElementById('wvp-text-view')?.hidden === false);
}

/** The text view's outline: headings, tables (caption, header scopes), list items. */
function textViewOutline(page) {
  return page.evaluate(() => {
    const v = document.getElementById('wvp-text-view');
    const tables = [...v.querySelectorAll('table')];
    return {
      tab: v.dataset.tab,
      headings: [...v.querySelectorAll('h1, h2, h3')].map((h) => `${h.tagName} ${h.textContent}`),
      tables: tables.map((t) => t.caption?.textContent ?? ''),
      uncaptioned: tables.filter((t) => !t.caption?.textContent.trim()).length,
      unscoped: [...v.querySelectorAll('th')].filter((th) => !['row', 'col', 'rowgroup'].includes(th.scope)).length,
      inputs: Object.fromEntries(
        [...v.querySelectorAll('table.inputs tbody tr')].map((r) => [r.cells[0].textContent, r.cells[1].textContent]),
      ),
      errors: [...v.querySelectorAll('.text-view-errors .text-view-error')].map((e) => e.textContent),
      noErrors: v.querySelector('.text-view-errors p')?.textContent ?? null,
      text: v.innerText,
    };
  });
}

/** A row of the text view's table captioned `caption`: its header cell `head`, its data cells. */
function textViewRow(page, caption, head) {
  return page.evaluate(
    ({ caption, head }) => {
      const t = [...document.querySelectorAll('#wvp-text-view table')].find((t) => t.caption?.textContent === caption);
      const r = t && [...t.tBodies[0].rows].find((r) => r.cells[0].textContent === head);
      return r ? [...r.cells].slice(1).map((c) => c.textContent) : null;
    },
    { caption, head },
  );
}

// --- The text view of every tab ------------------------------------------------------------------

describe('text view of every tab', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.p = await g.page();
  });
  const show = async (fragment, query = '?theme=light') => {
    await open(g.p, `${g.app.url}${query}#${fragment}`);
    await openTextView(g.p);
    return textViewOutline(g.p);
  };

  it('Starship pipeline: the inputs with their values, no errors, the stage table and every matrix', async () => {
    g.ready();
    const v = await show('tab=pipeline');
    assert.equal(v.tab, 'pipeline');
    assert.equal(v.inputs['Yaw (Ship)'], '120°');
    assert.equal(v.inputs['Position px (Ship)'], '3');
    assert.equal(v.inputs['Position pz (Ship)'], '-5', 'as the field shows it');
    assert.equal(v.inputs['Alpha (yaw) (Camera)'], '-45°');
    assert.equal(v.inputs['Near (Projection)'] !== undefined, true, JSON.stringify(v.inputs));
    assert.equal(v.inputs['Width (Screen)'], '960');
    assert.equal(v.noErrors, 'None: every input is accepted');
    for (const h of ['H2 Inputs', 'H2 Errors', 'H2 Stage table', 'H2 Matrices', 'H3 M_W · World matrix']) {
      assert.ok(v.headings.some((x) => x.startsWith(h)), `no "${h}" among ${v.headings}`);
    }
    assert.ok(v.headings.includes('H3 Observer view'), `${v.headings}`);
    assert.match(v.text, /Observer, world space: the camera at \(0, 3, 0\) looks along/);
    assert.match(v.text, /Camera image, 960 × 540 pixels, y down: A at \(343, 275\)/);
    assert.equal(v.uncaptioned, 0, 'a table without a caption');
    assert.equal(v.unscoped, 0, 'a header cell without a scope');
  });

  it('Starship pipeline with an error: the messages the tab shows, in the editor\'s words', async () => {
    g.ready();
    const v = await show('tab=pipeline&camera.projection.perspective.near=0', '?theme=dark');
    assert.equal(v.inputs['Near (Projection)'], '0');
    assert.ok(v.errors.some((e) => /^M_P cannot be built: .*near must be greater than 0/.test(e)), v.errors.join(' | '));
    assert.ok(
      v.errors.some((e) => /^M_WVP and the vertices' stages are missing: needs M_P/.test(e)),
      v.errors.join(' | '),
    );
  });

  it('Quaternions: inputs, the algebra with the page\'s decimal comma, the basis, the rotation, slerp', async () => {
    g.ready();
    const v = await show('tab=quaternions&decimal=comma');
    assert.equal(v.tab, 'quaternions');
    assert.equal(v.inputs['q1 a'], '0,707');
    assert.equal(v.inputs['Angle'], '90°');
    assert.equal(v.inputs.t, '0,500');
    for (const h of [
      'H2 Quaternion algebra',
      'H2 Products of the basis',
      'H2 Rotation from axis and angle',
      'H2 Slerp versus matrix lerp',
    ]) {
      assert.ok(v.headings.includes(h), `no "${h}" among ${v.headings}`);
    }
    // q1 + q2 = (0.707 + 0.966) + (0.612 − 0.259)i + 0.354j + 0k, 3 decimals as the tab has.
    assert.deepEqual(await textViewRow(g.p, 'Results for q1 and q2', 'q1 + q2'), ['1,673 + 0,353i + 0,354j + 0,000k']);
    assert.deepEqual(await textViewRow(g.p, 'Row times column: the row\'s unit on the left', 'i'), ['i', '−1', 'k', '−j']);
    assert.equal(v.uncaptioned, 0);
    assert.equal(v.unscoped, 0);
    assert.equal(v.noErrors, 'None: every input is accepted');
  });

  it('Quaternions with q1 = 0: the undefined results and their messages', async () => {
    g.ready();
    await show('tab=quaternions&quaternions.q1.a=0&quaternions.q1.b=0&quaternions.q1.c=0');
    const v = await textViewOutline(g.p);
    assert.deepEqual(await textViewRow(g.p, 'Results for q1 and q2', 'inverse q1⁻¹'), ['undefined (see Errors)']);
    assert.ok(v.errors.some((e) => e.startsWith('inverse q1⁻¹: ')), v.errors.join(' | '));
    assert.ok(v.errors.some((e) => e.startsWith('normalize(q1): ')), v.errors.join(' | '));
  });

  it('Euler angles: the gimbal lock at pitch 90° in words, R, q, the angles back and the two copies', async () => {
    g.ready();
    const v = await show('tab=euler&euler.angles_deg=120,90,30');
    assert.equal(v.tab, 'euler');
    assert.equal(v.inputs.Pitch, '90°');
    assert.match(
      v.text,
      /Gimbal lock: at pitch = 90° the yaw and roll rings are coplanar, so one degree of freedom is lost/,
    );
    assert.match(v.text, /Gimbal lock: pitch = ±90°, only yaw − roll = 90(\.00)?° is determined/);
    assert.ok(v.tables.includes('R = Ry(yaw) · Rx(pitch) · Rz(roll)'), `${v.tables}`);
    // The views in words, as their images' descriptions.
    assert.ok(v.headings.includes("H3 Gimbal rings in the course's order"), `${v.headings}`);
    assert.match(v.text, /Gimbal rings, R = Ry\(yaw\) · Rx\(pitch\) · Rz\(roll\): yaw 120°, pitch 90°, roll 30°; gimbal lock/);
    assert.ok(v.tables.includes('The two copies after the steps'), `${v.tables}`);
    assert.equal(v.uncaptioned, 0);
    assert.equal(v.unscoped, 0);
  });

  it('Seed notes: every note under its severity, with its evidence as a captioned table', async () => {
    g.ready();
    const v = await show('tab=notes');
    assert.equal(v.tab, 'notes');
    const severities = v.headings.filter((h) => /^H2 (changes numbers|clarification|notation) \(\d+\)$/.test(h));
    assert.equal(severities.length, 3, `${v.headings}`);
    const counted = severities.reduce((sum, h) => sum + Number(/\((\d+)\)$/.exec(h)[1]), 0);
    const notes = await g.p.evaluate(() => document.querySelectorAll('#wvp-text-view section.seed-note').length);
    assert.equal(notes, counted);
    assert.ok(notes >= 5, `${notes} notes`);
    assert.ok(v.tables.some((c) => c.startsWith('Evidence: ')));
    assert.equal(v.uncaptioned, 0);
  });

  it('Exercises: the topics before one is picked; then the statement, the givens and each part', async () => {
    g.ready();
    let v = await show('tab=exercises');
    assert.ok(v.headings.includes('H2 Pick a topic'), `${v.headings}`);
    v = await show('ex=world_matrix&seed=3');
    assert.equal(v.tab, 'exercises');
    assert.ok(v.headings.some((h) => /^H2 .* · variant 3$/.test(h)), `${v.headings}`);
    assert.ok(v.tables.includes('The givens'), `${v.tables}`);
    const question = JSON.parse(JSON.stringify(await g.p.evaluate(() => window.wvp.exercise?.question?.() ?? null)));
    assert.ok(question?.parts?.length > 0, 'window.wvp.exercise.question() has no parts');
    for (const part of question.parts) {
      assert.ok(v.headings.includes(`H3 ${part.label}`), `no part "${part.label}" among ${v.headings}`);
    }
    assert.match(v.text, /Nothing entered yet/);
    assert.equal(v.uncaptioned, 0);
    assert.equal(v.unscoped, 0);
    // A check, as the Check button makes it: the entered cells and the marks in words.
    await g.p.keyboard.press('Escape');
    const id = await g.p.evaluate(() => {
      const part = window.wvp.exercise.question().parts[0];
      window.wvp.exercise.submit({ [part.id]: Array(part.shape.matrix.rows * part.shape.matrix.cols).fill(7) });
      return part.id;
    });
    await settle(g.p);
    await openTextView(g.p);
    v = await textViewOutline(g.p);
    const label = question.parts.find((p) => p.id === id).label;
    const cells = await g.p.evaluate(
      (caption) =>
        [...document.querySelectorAll('#wvp-text-view table')]
          .find((t) => t.caption?.textContent === caption)
          ?.querySelectorAll('td').length ?? 0,
      `Entered for ${label}`,
    );
    assert.equal(cells, 16, 'the 16 entered cells of the first part');
    assert.match(v.text, /All 16 cells are wrong|is wrong/);
    assert.match(v.text, /Score \d+(\.\d+)? of \d+/);
  });

  it('follows an edit while it is open', async () => {
    g.ready();
    await show('tab=euler&euler.angles_deg=120,45,30');
    await g.p.evaluate(() => {
      location.hash = 'tab=euler&euler.angles_deg=120,90,30';
    });
    await until(g.p, () => document.getElementById('wvp-text-view').innerText.includes('Gimbal lock: at pitch = 90°'));
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

// --- axe-core ------------------------------------------------------------------------------------

describe('axe-core: no WCAG 2.1 A or AA violation', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.p = await g.page();
  });

  for (const theme of THEMES) {
    for (const tab of TABS) {
      it(`the ${tab} tab, ${theme} theme, layer on`, async () => {
        g.ready();
        await open(g.p, `${g.app.url}?a11y=on&theme=${theme}#tab=${tab}`);
        assert.deepEqual(await axeViolations(g.p), []);
      });
      it(`the text view of the ${tab} tab, ${theme} theme`, async () => {
        g.ready();
        await open(g.p, `${g.app.url}?theme=${theme}#tab=${tab}`);
        await openTextView(g.p);
        assert.deepEqual(await axeViolations(g.p), []);
      });
    }
  }

  it('web/course.html and its three embedded explorers', async () => {
    g.ready();
    await g.p.goto(`${g.app.url}web/course.html`);
    const frames = g.p.frames().filter((f) => f !== g.p.mainFrame());
    assert.equal(frames.length, 3, 'three embeds');
    for (const f of frames) {
      await waitForFirstFrame(f);
      await settle(f);
    }
    const found = [...(await axeViolations(g.p))];
    for (const f of frames) {
      found.push(...(await axeViolations(f)).map((v) => `${f.url()}: ${v}`));
    }
    assert.deepEqual(found, []);
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

// --- The accessibility tree against the layer ----------------------------------------------------

describe('the accessibility tree, with the layer on', () => {
  const g = group({}, async (g) => {
    g.app = await g.serve();
    g.p = await g.page();
  });

  it('has, for every mirrored widget with a role, a node with the same role, name and value', async () => {
    g.ready();
    for (const tab of TABS) {
      await open(g.p, `${g.app.url}?a11y=on&theme=light#tab=${tab}`);
      const cdp = await g.p.context().newCDPSession(g.p);
      try {
        await cdp.send('Accessibility.enable');
        const { nodes } = await cdp.send('Accessibility.getFullAXTree');
        const byElement = new Map(nodes.filter((n) => n.backendDOMNodeId).map((n) => [n.backendDOMNodeId, n]));
        // What the layer says of each egui node with a role, from its element's ARIA: the role,
        // the name (its label, or its text where the role takes the name from the content) and
        // the value (valuetext, valuenow or an input's value).
        const { result } = await cdp.send('Runtime.evaluate', {
          expression: `[...document.querySelectorAll(${JSON.stringify(MIRRORED)})].filter(
            (el) => el.getAttribute('role') || el.tagName === 'BUTTON' || el.tagName === 'INPUT')`,
        });
        const { result: items } = await cdp.send('Runtime.getProperties', { objectId: result.objectId, ownProperties: true });
        const fromContent = new Set(['button', 'tab', 'heading', 'cell', 'columnheader', 'rowheader', 'link', 'checkbox', 'radio', 'menuitem', 'option']);
        const checked = {};
        const missing = [];
        for (const item of items.filter((i) => /^\d+$/.test(i.name))) {
          const { node } = await cdp.send('DOM.describeNode', { objectId: item.value.objectId });
          const { result: e } = await cdp.send('Runtime.callFunctionOn', {
            objectId: item.value.objectId,
            returnByValue: true,
            functionDeclaration: `function () {
              const role = this.getAttribute('role') ?? (this.tagName === 'BUTTON' ? 'button' : 'textbox');
              return {
                role,
                label: this.getAttribute('aria-label'),
                text: this.textContent.trim(),
                valuetext: this.getAttribute('aria-valuetext'),
                valuenow: this.getAttribute('aria-valuenow'),
                input: this.tagName === 'INPUT' ? this.value : null,
              };
            }`,
          });
          const want = e.value;
          const name = want.label ?? (fromContent.has(want.role) ? want.text : null);
          const ax = byElement.get(node.backendNodeId);
          const prop = (n) => ax?.properties?.find((p) => p.name === n)?.value.value;
          const valuetext = latin1(String(prop('valuetext') ?? ''));
          const got = { role: text(ax?.role), name: text(ax?.name), value: text(ax?.value), valuetext };
          const ok =
            ax &&
            !ax.ignored &&
            got.role === (CDP_ROLE[want.role] ?? want.role) &&
            (name === null || got.name === name) &&
            (want.valuetext === null || got.valuetext === want.valuetext) &&
            // Chromium keeps valuenow as a 32-bit float (0.707 reads 0.7070000171661377).
            (want.valuenow === null ||
              Math.abs(Number(got.value) - Number(want.valuenow)) <= 1e-6 * Math.max(1, Math.abs(Number(want.valuenow)))) &&
            (want.input === null || want.valuenow !== null || got.value === want.input);
          checked[want.role] = (checked[want.role] ?? 0) + 1;
          if (!ok) {
            missing.push({ want: { ...want, name }, got });
          }
        }
        const total = Object.values(checked).reduce((a, b) => a + b, 0);
        console.log(`# ${tab}: ${total} mirrored widgets with a role, ${nodes.length} AX nodes, ${missing.length} without their node; ${JSON.stringify(checked)}`);
        assert.ok(total > 10, `${tab}: only ${total} mirrored widgets`);
        assert.deepEqual(missing.slice(0, 10), [], `${tab}: ${missing.length} mirrored widgets without their AX node`);
      } finally {
        await cdp.detach();
      }
    }
  });

  it('drives the explorer through the mirrored elements: Euler tab, pitch 90, the lock message', async () => {
    g.ready();
    await open(g.p, `${g.app.url}?a11y=on&theme=light`);
    await activate(g.p, 'tab', 'Euler angles');
    assert.match(await g.p.evaluate(() => window.wvp.state()), /tab=euler/);
    await setValue(g.p, g.p, ['spinbutton', 'textbox', 'slider'], 'Pitch', '90');
    assert.match(await g.p.evaluate(() => window.wvp.state()), /euler\.angles_deg=120,90,30/);
    const lines = readingOrder(await axTree(g.p)).map(say);
    assert.ok(
      lines.some((l) => l.includes('Gimbal lock: at pitch = 90° the yaw and roll rings are coplanar')),
      'no lock message in the tree',
    );
  });

  it('sets the yaw on the Starship tab and finds the new pixels; "Reset to the slide\'s values" brings them back', async () => {
    g.ready();
    await open(g.p, `${g.app.url}?a11y=on&theme=light`);
    await activate(g.p, 'tab', 'Starship pipeline');
    await setValue(g.p, g.p, ['spinbutton', 'textbox', 'slider'], 'Yaw', '30');
    const scene = await g.p.evaluate(() => window.wvp.getScene());
    assert.equal(scene.ship.rotation.euler.yaw_deg, 30);
    const trace = JSON.parse(await g.p.evaluate(() => window.wvp.trace()));
    const a = trace.vertices.find((v) => v.name === 'A');
    const [x, y] = a.pixel;
    const lines = readingOrder(await axTree(g.p)).map(say);
    for (const px of [shown(x), shown(y)]) {
      assert.ok(lines.some((l) => l.includes(px)), `the new pixel ${px} of A is not in the tree`);
    }
    await activate(g.p, 'button', "Reset to the slide's values");
    const reset = await g.p.evaluate(() => window.wvp.getScene());
    assert.equal(reset.ship.rotation.euler.yaw_deg, 120);
    const after = readingOrder(await axTree(g.p)).map(say);
    assert.ok(after.some((l) => l.includes('343.16')), "the slide's pixel 343.16 of A is not back in the tree");
  });

  it('writes the transcript of the Starship pipeline tab, with the values of M_W', async () => {
    g.ready();
    await open(g.p, `${g.app.url}?a11y=on&theme=light#tab=pipeline`);
    const lines = readingOrder(await axTree(g.p)).map(say);
    const trace = JSON.parse(await g.p.evaluate(() => window.wvp.trace()));
    await mkdir(join(TRANSCRIPT, '..'), { recursive: true });
    await writeFile(
      TRANSCRIPT,
      `# What a screen reader says on the Starship pipeline tab (?a11y=on, 1280 × 800), in reading\n` +
        `# order: role: name = value (description). Written by tests/browser/a11y.test.mjs; do not edit.\n${lines.join('\n')}\n`,
    );
    assert.ok(lines.length > 50, `only ${lines.length} lines`);
    const at = lines.findIndex((l) => l.includes('M_W'));
    assert.ok(at >= 0, 'M_W is never named');
    const rest = lines.slice(at).join('\n');
    for (const v of new Set(trace.matrices.world_from_object.rows.flat().map((x) => shown(x)))) {
      assert.ok(rest.includes(v), `the M_W value ${v} is not in the transcript`);
    }
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});

// --- The Tab order from a host page --------------------------------------------------------------

describe('Tab from the top of a host page', () => {
  const g = group({ width: 1000, height: 900 }, async (g) => {
    const app = await g.serve();
    const host = await g.serve(FIXTURES);
    g.host = await g.page();
    g.frame = await inHostPage(g.host, host, `${app.url}index.html`);
  });

  /** Where the focus is: on the host (its id) or in the frame (role and name of the element). */
  const where = async () => {
    const host = await g.host.evaluate(() => ({
      frame: document.activeElement?.tagName === 'IFRAME',
      id: document.activeElement?.id || document.activeElement?.tagName,
    }));
    if (!host.frame) {
      return { in: 'host', id: host.id };
    }
    const el = await g.frame.evaluate(() => {
      const e = document.activeElement;
      return {
        role: e?.getAttribute('role') ?? e?.tagName.toLowerCase(),
        name: (e?.getAttribute('aria-label') ?? e?.textContent ?? '').trim(),
        id: e?.id ?? '',
        mirrored: Boolean(e?.closest('.eguia11y-layer')),
      };
    });
    return { in: 'frame', ...el };
  };

  it('reaches "Turn on screen reader support", then every control in order, then leaves the frame', async () => {
    g.ready();
    await g.host.evaluate(() => {
      document.activeElement?.blur();
      window.scrollTo(0, 0);
    });
    await g.host.keyboard.press('Tab');
    assert.deepEqual(await where(), { in: 'host', id: 'before' });
    await g.host.keyboard.press('Tab');
    const first = await where();
    assert.equal(first.in, 'frame');
    assert.equal(first.name, 'Turn on screen reader support');
    await g.host.keyboard.press('Enter');
    await settle(g.frame);
    assert.equal(await g.frame.evaluate(() => window.wvp.a11y?.isOn?.()), true, 'the layer did not turn on');
    const stops = [];
    for (let i = 0; i < 400; i++) {
      const w = await where();
      if (w.in === 'host') {
        stops.push(w);
        break;
      }
      stops.push(w);
      await g.host.keyboard.press('Tab');
    }
    const last = stops.at(-1);
    assert.deepEqual(last, { in: 'host', id: 'after' }, `the focus did not leave the frame after ${stops.length} stops`);
    const inFrame = stops.filter((s) => s.in === 'frame');
    console.log(`# ${inFrame.length} Tab stops in the frame: ${inFrame.map((s) => `${s.role} "${s.name}"`).join(', ')}`);
    // Every problem at once, so that one run names them all.
    const problems = inFrame
      .filter((s) => !s.mirrored || !s.name || ['span', 'div'].includes(s.role))
      .map((s) => `a stop that is no named mirrored control with a role: ${s.role} "${s.name}" (${s.id})`);
    // In order: the stops follow the layer's DOM order (egui's order, which is the visual one).
    const order = await g.frame.evaluate(
      (selector) => [...document.querySelectorAll(selector)].map((e) => e.id),
      MIRRORED,
    );
    const positions = inFrame.map((s) => order.indexOf(s.id)).filter((p) => p >= 0);
    positions.forEach((p, i) => {
      if (i > 0 && p < positions[i - 1]) {
        problems.push(`stop ${i} comes before stop ${i - 1} in the layer's order`);
      }
    });
    for (const name of ['Starship pipeline', 'Euler angles', 'Yaw', 'Text view', "Reset to the slide's values"]) {
      if (!inFrame.some((s) => s.name === name)) {
        problems.push(`Tab never reaches "${name}"`);
      }
    }
    assert.deepEqual(problems, []);
  });

  it('logs no errors', () => {
    g.ready();
    assert.deepEqual(g.problems, []);
  });
});
