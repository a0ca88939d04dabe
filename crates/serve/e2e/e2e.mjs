// End-to-end test of the web planner in a real browser: Debian's chromium driven by
// playwright-core. Needs a running `rcpso serve` (RCPSO_URL, default
// http://127.0.0.1:8080); writes screenshots to E2E_OUT (default target/e2e).
//
//   node e2e.mjs            (from crates/serve/e2e, after `npm ci`)
//
// Opens the page on the paper's map, adds an obstacle with the mouse across the path,
// plans, checks that the path and its length appear and change, drags the obstacle and
// checks that the path is replanned while it moves, watches a run to its end, measures
// the round trip of a replan, and looks at a phone-sized viewport.
import { chromium } from 'playwright-core';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import assert from 'node:assert/strict';

const url = process.env.RCPSO_URL || 'http://127.0.0.1:8080';
const out = resolve(process.env.E2E_OUT || '../../../target/e2e');
mkdirSync(out, { recursive: true });
const profile = mkdtempSync(join(tmpdir(), 'rcpso-e2e-'));

const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
  viewport: { width: 1280, height: 800 },
});

let passed = 0, failed = 0;
const problems = [];
async function step(name, f) {
  const t = Date.now();
  try {
    await f();
    passed += 1;
    console.log(`ok ${name} (${Date.now() - t} ms)`);
  } catch (e) {
    failed += 1;
    console.log(`FAILED ${name}: ${e.stack || e}`);
  }
}

const page = context.pages()[0] || await context.newPage();
page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
page.on('requestfailed', (r) => {
  if (!r.url().includes('/api/run')) problems.push(`request failed: ${r.url()}`);
});
// Nothing but the server itself may be asked for anything.
page.on('request', (r) => { if (!r.url().startsWith(url)) problems.push(`outside request: ${r.url()}`); });

const length = async () => Number(await page.textContent('#len-optimizer'));
const pathPoints = () => page.getAttribute('#path-optimizer', 'points');
// Map coordinates to the page's pixels.
const toScreen = (p) => page.evaluate(([x, y]) => {
  const m = document.getElementById('world').getScreenCTM();
  const q = new DOMPoint(x, y).matrixTransform(m);
  return [q.x, q.y];
}, p);

let first, withObstacle;
await step('the page loads the paper map and plans it', async () => {
  await page.goto(url);
  await page.waitForFunction(() => !Number.isNaN(Number(document.getElementById('len-optimizer').textContent)));
  first = await length();
  assert.ok(Math.abs(first - 439.0011) < 1e-3, `RCPSO on the paper map: ${first}`);
  assert.equal(Number(await page.textContent('#len-dijkstra')).toFixed(3), '507.692');
  assert.equal(Number(await page.textContent('#len-global')).toFixed(3), '437.770');
  assert.ok((await page.locator('#layer-links line').count()) >= 23);
  await page.screenshot({ path: join(out, '01-paper.png') });
});

let square;
await step('an obstacle drawn with the mouse changes the path and its length', async () => {
  // A small square across the optimizer's path, halfway along it.
  const points = (await pathPoints()).split(' ').map((s) => s.split(',').map(Number));
  const a = points[Math.floor(points.length / 2) - 1], b = points[Math.floor(points.length / 2)];
  const c = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const h = 6;
  square = [[c[0] - h, c[1] - h], [c[0] + h, c[1] - h], [c[0] + h, c[1] + h], [c[0] - h, c[1] + h]];
  await page.click('#tool-draw');
  for (const p of square) {
    const [x, y] = await toScreen(p);
    await page.mouse.click(x, y);
  }
  await page.keyboard.press('Enter');
  await page.click('#plan');
  await page.waitForFunction((before) => {
    const v = Number(document.getElementById('len-optimizer').textContent);
    return !Number.isNaN(v) && v !== before;
  }, first);
  withObstacle = await length();
  assert.ok(withObstacle > first, `${withObstacle} after the obstacle, ${first} before`);
  assert.equal(await page.locator('#layer-given polygon').count(), 7);
  await page.screenshot({ path: join(out, '02-obstacle.png') });
});

await step('dragging the obstacle replans the path as it moves', async () => {
  await page.click('#tool-select');
  const before = await pathPoints();
  const centre = [(square[0][0] + square[2][0]) / 2, (square[0][1] + square[2][1]) / 2];
  const [x, y] = await toScreen(centre);
  await page.mouse.move(x, y);
  await page.mouse.down();
  const seen = new Set();
  for (let k = 1; k <= 15; k++) {
    await page.mouse.move(x + 4 * k, y + 2 * k);
    await page.waitForTimeout(40);
    seen.add(await page.textContent('#len-optimizer'));
  }
  await page.mouse.up();
  await page.waitForFunction((p) => document.getElementById('path-optimizer')?.getAttribute('points') !== p, before);
  await page.waitForTimeout(300);
  assert.ok(seen.size >= 2, `lengths seen while dragging: ${[...seen].join(', ')}`);
  assert.notEqual(await pathPoints(), before);
  await page.screenshot({ path: join(out, '03-dragged.png') });
});

await step('undo puts the obstacle back', async () => {
  const moved = await page.getAttribute('#layer-given polygon:last-child', 'points');
  await page.click('#undo');
  assert.notEqual(await page.getAttribute('#layer-given polygon:last-child', 'points'), moved);
});

let roundTrip;
await step('a replan of the paper map takes under 50 ms there and back', async () => {
  roundTrip = await page.evaluate(async () => {
    const { spec } = await (await fetch('/api/maps/paper')).json();
    const times = [];
    for (let k = 0; k < 40; k++) {
      spec.obstacles[0][0][0] = 40 + (k % 5) * 0.5;
      spec.pinned_links = [];
      const t = performance.now();
      const r = await fetch('/api/plan', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ map: spec, view: true, settings: { global: true } }) });
      await r.json();
      times.push(performance.now() - t);
    }
    times.sort((a, b) => a - b);
    return { p50: times[20], p90: times[36], max: times[39] };
  });
  console.log(`round trip (paper map, plan + view): p50 ${roundTrip.p50.toFixed(1)} ms, p90 ${roundTrip.p90.toFixed(1)} ms, max ${roundTrip.max.toFixed(1)} ms`);
  assert.ok(roundTrip.p50 < 50, `median round trip ${roundTrip.p50} ms`);
});

await step('watching a run animates the swarm and the chart to the end', async () => {
  await page.selectOption('#map-select', 'paper');
  await page.waitForFunction(() => document.querySelectorAll('#layer-given polygon').length === 6);
  await page.click('#watch');
  await page.waitForFunction(() => document.querySelectorAll('#layer-swarm .particle').length > 0);
  await page.screenshot({ path: join(out, '04-swarm.png') });
  await page.waitForFunction(() => /Run done/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  assert.match(await page.textContent('#iteration'), /iteration 200 of 200/);
  assert.ok((await page.locator('#chart polyline').count()) === 3);
  await page.click('#replay');
  await page.waitForFunction(() => /seed 1\)/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  await page.screenshot({ path: join(out, '05-replay.png') });
});

await step('the keyboard selects and moves the start', async () => {
  await page.focus('#map');
  await page.keyboard.press('n');
  assert.match(await page.textContent('#status'), /Start selected/);
  const before = await page.getAttribute('#end-start', 'cx');
  await page.keyboard.press('Shift+ArrowRight');
  assert.notEqual(await page.getAttribute('#end-start', 'cx'), before);
});

await step('a navigation mesh opened as a file is drawn and planned', async () => {
  await page.setInputFiles('#map-file', resolve('../../../maps/l-corridor.mesh'));
  // Its L-shaped boundary, triangulated into convex cells, and planned (start and goal
  // where the server found free space, to be dragged apart).
  await page.waitForFunction(() => document.querySelectorAll('#layer-boundary polygon').length === 1);
  await page.waitForFunction(() => document.querySelectorAll('#layer-cells polygon').length >= 2);
  assert.ok(!(await page.getAttribute('#status', 'class') || '').includes('error'), await page.textContent('#status'));
  assert.equal(await page.locator('#layer-given polygon').count(), 0);
  await page.screenshot({ path: join(out, '06-mesh.png') });
});

await step('a phone-sized viewport shows the map and the panel without sideways scrolling', async () => {
  const phone = await context.newPage();
  await phone.setViewportSize({ width: 390, height: 844 });
  await phone.goto(url);
  await phone.waitForFunction(() => !Number.isNaN(Number(document.getElementById('len-optimizer').textContent)));
  const overflow = await phone.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `${overflow} px wider than the viewport`);
  await phone.screenshot({ path: join(out, '07-phone.png'), fullPage: true });
  await phone.close();
});

await step('no errors in the page and nothing fetched from elsewhere', async () => {
  assert.deepEqual(problems, []);
});

await context.close();
rmSync(profile, { recursive: true, force: true });
console.log(`e2e: ${passed} passed, ${failed} failed; screenshots in ${out}`);
process.exit(failed ? 1 : 0);
