// End-to-end tests of `servolab lab` in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core). Each run starts the built binary ($SERVOLAB_BIN, or
// target/release/servolab, else target/debug/servolab) on a free port in the repository root and checks the page as a
// student uses it; screenshots of every panel go to target/lab-screenshots/.
//
//   node --test web/tests/        (web/run-e2e.sh builds the CLI first)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync, spawnSync } from 'node:child_process';
import { createServer } from 'node:net';
import { mkdirSync, mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const bin = process.env.SERVOLAB_BIN
  ?? [join(root, 'target', 'release', 'servolab'), join(root, 'target', 'debug', 'servolab')].find((p) => existsSync(p))
  ?? join(root, 'target', 'release', 'servolab');
const shots = join(root, 'target', 'lab-screenshots');
mkdirSync(shots, { recursive: true });

let server;
let browser;
let page;
let url;
const consoleErrors = [];

function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

/** `servolab ARGS… --json` as a subprocess, parsed. */
function cli(...args) {
  return JSON.parse(execFileSync(bin, args, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
}

/** Count of distinct RGBA values in a canvas (WebGL ones need preserveDrawingBuffer). */
async function canvasColors(selector) {
  return page.evaluate((sel) => {
    const src = document.querySelector(sel);
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 7) seen.add((d[i] << 24) | (d[i + 1] << 16) | (d[i + 2] << 8) | d[i + 3]);
    return seen.size;
  }, selector);
}

const canvasData = (selector) => page.evaluate((sel) => document.querySelector(sel).toDataURL('image/png'), selector);
const text = (id) => page.getByTestId(id).textContent();
const seq = () => page.evaluate(() => Number(document.body.dataset.designSeq ?? 0));
async function settled(before) {
  await page.waitForFunction((b) => Number(document.body.dataset.designSeq ?? 0) > b, before);
  await page.waitForTimeout(60); // a trailing debounced update, if any
  const s = await seq();
  await page.waitForFunction((b) => Number(document.body.dataset.designSeq ?? 0) >= b, s);
}

before(async () => {
  assert.ok(existsSync(bin), `no servolab binary at ${bin}: build it (cargo build -p servolab-cli) or set SERVOLAB_BIN`);
  const port = await freePort();
  server = spawn(bin, ['lab', 'builtin:puma560', '--port', String(port)], { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  url = await new Promise((ok, fail) => {
    const t = setTimeout(() => fail(new Error(`servolab lab printed no URL in 20 s: ${out}`)), 20000);
    const read = (b) => {
      out += b;
      const m = out.match(/servolab lab: (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) { clearTimeout(t); ok(m[1]); }
    };
    server.stdout.on('data', read);
    server.stderr.on('data', read);
    server.on('exit', (c) => fail(new Error(`servolab lab exited (${c}): ${out}`)));
  });
  assert.equal(url, `http://127.0.0.1:${port}/`);
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
  page = await ctx.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(`page error: ${e.message}`));
});

after(async () => {
  await browser?.close();
  if (server && server.exitCode === null) {
    server.kill('SIGINT');
    await new Promise((ok) => { server.once('exit', ok); setTimeout(ok, 3000); });
  }
});

test('the page loads with no console error', async () => {
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 20000 });
  await page.waitForFunction(() => Number(document.body.dataset.designSeq ?? 0) > 0);
  assert.deepEqual(consoleErrors, []);
  assert.equal(await page.title(), 'servolab lab');
});

test('moving the ω slider sets K_p = ω² J / K, as tune --json says, and redraws the step plot', async () => {
  // a bare plant K / (J s² + B s): J = 0.01 kg·m², B = 0.1 N·m·s/rad, K = 1 N·m/V
  let s = await seq();
  await page.getByTestId('source').selectOption('plant');
  await settled(s);
  s = await seq();
  await page.getByTestId('inertia').fill('0.01');
  await page.getByTestId('damping').fill('0.1');
  await page.getByTestId('gain').fill('1');
  await page.getByTestId('step').fill('1');
  await page.getByTestId('omega').fill('20');
  await settled(s);
  const before = await canvasData('[data-testid=step-plot] canvas');
  const kp20 = Number(await text('kp'));
  assert.ok(Math.abs(kp20 - (20 ** 2 * 0.01) / 1) < 1e-9, `K_p at ω = 20: ${kp20}`);

  // the slider moved by the keyboard: 20 → 25 in five steps of 1 rad/s (its step attribute)
  await page.getByTestId('omega').evaluate((e) => { e.step = '1'; });
  s = await seq();
  await page.getByTestId('omega').focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await settled(s);
  assert.equal(await page.getByTestId('omega').inputValue(), '25');
  const kp = Number(await text('kp'));
  const kd = Number(await text('kd'));
  const kiMax = Number(await text('ki-max'));
  const ref = cli('tune', '--inertia', '0.01', '--damping', '0.1', '--gain', '1', '--omega', '25', '--step', '1', '--json');
  // K_p = ω² J / K = 625 · 0.01 / 1 = 6.25 V/rad; K_d = (2 ζ ω J − B) / K = 0.4 V·s/rad (ζ = 1)
  assert.ok(Math.abs(kp - 6.25) < 1e-9, `K_p ${kp}`);
  assert.ok(Math.abs(kp - ref.kp) <= 1e-9 * ref.kp, `K_p ${kp} vs tune --json ${ref.kp}`);
  assert.ok(Math.abs(kd - ref.kd) <= 1e-9 * Math.abs(ref.kd), `K_d ${kd} vs tune --json ${ref.kd}`);
  assert.ok(Math.abs(kd - 0.4) < 1e-9, `K_d ${kd}`);
  assert.ok(Math.abs(kiMax - ref.ki_max) <= 1e-9 * ref.ki_max, `K_i bound ${kiMax} vs ${ref.ki_max}`);
  const after = await canvasData('[data-testid=step-plot] canvas');
  assert.notEqual(after, before, 'the step plot did not change with ω');
  assert.ok(await canvasColors('[data-testid=step-plot] canvas') > 3);
  await page.getByTestId('design-panel').screenshot({ path: join(shots, 'design-plant.png') });
  assert.deepEqual(consoleErrors, []);
});

test('a run of the designed Puma joint 2 completes and its plot appears', async () => {
  let s = await seq();
  await page.getByTestId('source').selectOption('builtin:puma560');
  await settled(s);
  s = await seq();
  await page.getByTestId('joint').selectOption('2');
  await page.getByTestId('step').fill('0.05');
  await page.getByTestId('omega').fill('40');
  await settled(s);
  // the lecture's shoulder design, as tune --json has it
  const ref = cli('tune', 'builtin:puma560', '--joint', '2', '--omega', '40', '--step', '0.05', '--json');
  assert.ok(Math.abs(Number(await text('kp')) - ref.kp) <= 1e-9 * ref.kp);
  const blank = await canvasColors('[data-testid=run-plot] canvas');
  const n = await page.evaluate(() => Number(document.body.dataset.runDone ?? 0));
  await page.getByTestId('run').click();
  await page.waitForFunction((k) => Number(document.body.dataset.runDone ?? 0) > k, n, { timeout: 60000 });
  assert.match(await text('run-summary'), /^completed/);
  assert.ok(await canvasColors('[data-testid=run-plot] canvas') > blank, 'the run plot stayed blank');
  assert.ok(await canvasColors('[data-testid=volt-plot] canvas') > 3);
  await page.getByTestId('design-panel').screenshot({ path: join(shots, 'design-puma-run.png') });
  assert.deepEqual(consoleErrors, []);
});

test('the 3D view renders the arm and animates the run', async () => {
  const view = '[data-testid=arm-view] canvas';
  assert.ok(await canvasColors(view) > 20, 'the 3D view is blank');
  await page.getByTestId('anim-play').click();
  await page.waitForFunction(() => document.body.dataset.animReady === '1', null, { timeout: 60000 });
  const f0 = await page.evaluate(() => Number(document.body.dataset.armFrames));
  await page.getByTestId('scrubber').fill('0');
  await page.waitForTimeout(100);
  const start = await canvasData(view);
  await page.getByTestId('scrubber').fill('1000');
  await page.waitForTimeout(100);
  const end = await canvasData(view);
  assert.notEqual(start, end, 'the arm at t = 0 and at the end of the run look the same');
  assert.ok(await page.evaluate(() => Number(document.body.dataset.armFrames)) > f0, 'no frame rendered');
  await page.getByTestId('robot-panel').screenshot({ path: join(shots, 'robot.png') });
  assert.deepEqual(consoleErrors, []);
});

test('taught points are saved as a program that servolab playback runs', async () => {
  await page.getByTestId('jog-1+').click();
  await page.getByTestId('jog-1+').click();
  await page.getByTestId('point-name').fill('first');
  await page.getByTestId('record').click();
  await page.getByTestId('jog-2-').click();
  await page.getByTestId('record').click();
  assert.equal(await page.getByTestId('program-point').count(), 2);
  const dl = page.waitForEvent('download');
  await page.getByTestId('save-program').click();
  const d = await dl;
  assert.equal(d.suggestedFilename(), 'PROGRAM.toml');
  const dir = mkdtempSync(join(tmpdir(), 'servolab-lab-e2e-'));
  const file = join(dir, 'PROGRAM.toml');
  await d.saveAs(file);
  const prog = readFileSync(file, 'utf8');
  assert.match(prog, /name = "first"/);
  const r = spawnSync(bin, ['playback', file, '--out', join(dir, 'out')], { cwd: root, encoding: 'utf8' });
  assert.equal(r.status, 0, `servolab playback: ${r.stderr}`);
  // the same program played back in the page: one row per point
  await page.getByTestId('playback').click();
  await page.waitForFunction(() => document.querySelectorAll('[data-testid=playback-table] tr').length === 3, null, { timeout: 60000 });
  // the tool jogged 10 mm down (through /api/ik from the current q)
  const z = async () => Number((await text('tool-pos')).match(/z (-?[\d.e-]+) m/)[1]);
  const z0 = await z();
  await page.getByTestId('tool-z-').click();
  await page.waitForFunction((b) => !document.querySelector('[data-testid=tool-pos]').textContent.includes(`z ${b} m`), String(z0));
  assert.ok(Math.abs(z0 - (await z()) - 0.01) < 1e-3, `tool z ${z0} → ${await z()}`);
  await page.getByTestId('robot-panel').screenshot({ path: join(shots, 'robot-program.png') });
  assert.deepEqual(consoleErrors, []);
});

test('a sweep fills the family plots as its variants stream in', async () => {
  // the lecture's K_d study on the bare plant J = B = K = 1 (plant-kd-sweep.toml): ζ = (1 + K_d) / 20
  await page.getByTestId('sweep-scenario').fill('examples/scenarios/plant-kd-sweep.toml');
  await page.getByTestId('sweep-key').fill('controller.kd');
  await page.getByTestId('sweep-values').fill('5,13,19');
  await page.getByTestId('sweep-joint').fill('1');
  const blank = await canvasColors('[data-testid=sweep-q] canvas');
  await page.getByTestId('sweep-start').click();
  await page.waitForFunction(() => document.body.dataset.sweepFinished === '1' || document.querySelector('[data-testid=sweep-error]').textContent !== '', null, { timeout: 120000 });
  assert.equal(await page.getByTestId('sweep-error').textContent(), '');
  assert.equal(await page.getByTestId('sweep-progress').evaluate((e) => [e.value, e.max].join('/')), '3/3');
  assert.equal(await page.getByTestId('sweep-error').textContent(), '');
  assert.ok(await canvasColors('[data-testid=sweep-q] canvas') > blank);
  // three variants in the table; K_d = 5 (ζ = 0.3) overshoots, K_d = 19 (ζ = 1) does not
  const rows = await page.locator('[data-testid=sweep-table] tr').count();
  assert.equal(rows, 4);
  // K_d = 13: ζ = 0.7, overshoot e^(−πζ/√(1−ζ²)) = 4.599 % (the loop is exactly second order, no zero)
  const over = Number(await page.locator('[data-testid=sweep-table] tr').nth(2).locator('td').nth(3).textContent());
  const exact = 100 * Math.exp((-Math.PI * 0.7) / Math.sqrt(1 - 0.49));
  assert.ok(Math.abs(over - exact) < 0.05, `overshoot at K_d = 13: ${over} %, exact ${exact} %`);
  await page.getByTestId('sweep-panel').screenshot({ path: join(shots, 'sweep.png') });
  assert.deepEqual(consoleErrors, []);
});

test('compare overlays the errors and voltages of the controllers', async () => {
  await page.getByTestId('cmp-scenario').fill('examples/tracking.toml');
  await page.getByTestId('cmp-controllers').fill('pid,pd-gravity,computed-torque');
  await page.getByTestId('cmp-run').click();
  await page.waitForFunction(() => document.body.dataset.compareDone === '1' || document.querySelector('[data-testid=cmp-error]').textContent !== '', null, { timeout: 180000 });
  assert.equal(await page.getByTestId('cmp-error').textContent(), '');
  assert.equal(await page.locator('[data-testid=cmp-table] tr').count(), 4);
  assert.ok(await canvasColors('[data-testid=cmp-e] canvas') > 3);
  await page.getByTestId('compare-panel').screenshot({ path: join(shots, 'compare.png') });
  assert.deepEqual(consoleErrors, []);
});

test('cancel stops a sweep: the fetch is aborted and the server cancels the rest', async () => {
  await page.getByTestId('sweep-scenario').fill('examples/scenarios/puma-kd-sweep.toml');
  await page.getByTestId('sweep-key').fill('controller.tune.zeta');
  // enough variants that the sweep cannot finish between its first line and the click (40 did
  // on a fast machine: the click then met a finished stream and nothing was left to cancel)
  const values = Array.from({ length: 400 }, (_, i) => (0.2 + 0.01 * i).toFixed(2));
  await page.getByTestId('sweep-values').fill(values.join(','));
  await page.getByTestId('sweep-joint').fill('2');
  await page.evaluate(() => { delete document.body.dataset.sweepDone; delete document.body.dataset.sweepFinished; });
  await page.getByTestId('sweep-start').click();
  await page.waitForFunction(() => Number(document.body.dataset.sweepDone ?? 0) >= 1, null, { timeout: 120000 });
  await page.getByTestId('sweep-cancel').click();
  await page.waitForFunction(() => document.querySelector('[data-testid=sweep-error]').textContent === 'cancelled');
  const done = await page.getByTestId('sweep-progress').evaluate((e) => e.value);
  assert.ok(done < values.length, `all ${done} variants ran`);
  assert.notEqual(await page.evaluate(() => document.body.dataset.sweepFinished), '1');
  // the server's counters (GET /api/status), where it has them
  const r = await fetch(new URL('/api/status', url));
  if (r.ok) {
    let s = await r.json();
    for (let i = 0; i < 50 && s.sweeps_running > 0; i++) {
      await new Promise((ok) => setTimeout(ok, 100));
      s = await (await fetch(new URL('/api/status', url))).json();
    }
    assert.ok(s.sweeps_cancelled >= 1, JSON.stringify(s));
    assert.equal(s.sweeps_running, 0);
  }
  assert.deepEqual(consoleErrors, []);
});
