// The viewer served by `sweepwatch watch` (a live cell) in Debian's headless Chromium, driven by
// playwright-core: `play` sends the collision scenario into the cell while the page watches; the
// page must load without errors, show the played person and robot, and show the stop watch
// published (the oracle: watch's events file). Run by ctest (viewer.browser_watch) with the
// environment of viewer.test.mjs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';

const bin = process.env.SWEEPWATCH_BIN;
const scenarios = process.env.SWEEPWATCH_SCENARIOS;
const out = process.env.SWEEPWATCH_TEST_OUTPUT;
assert.ok(bin && scenarios && out, 'SWEEPWATCH_BIN, SWEEPWATCH_SCENARIOS and SWEEPWATCH_TEST_OUTPUT must be set');
mkdirSync(out, { recursive: true });
const cell = path.join(scenarios, 'cells', 'task3-stays-in-the-way.cell.yaml');
const collisionScenario = path.join(scenarios, 'task3-stays-in-the-way-collision.yaml');
const input = 'udp://127.0.0.1:17530';
const output = 'udp://127.0.0.1:17531';
const events = path.join(out, 'watch.events.jsonl');

let browser;
before(async () => {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});
after(async () => { await browser?.close(); });

// `sweepwatch watch` on the bundled cell with the viewer on a free port; resolves once it listens.
function startWatch() {
  const child = spawn(bin, ['watch', cell, '--input', input, '--output', output, '--events', events, '--viewer', '--viewer-port', '0'],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  return new Promise((resolve, reject) => {
    let err = '';
    const timer = setTimeout(() => reject(new Error(`watch did not start: ${err}`)), 60000);
    child.stderr.on('data', (d) => {
      err += d;
      const m = /sweepwatch viewer: http:\/\/127\.0\.0\.1:(\d+)\//.exec(err);
      if (m && err.includes('watching')) { clearTimeout(timer); resolve({ child, port: Number(m[1]) }); }
    });
    child.on('exit', (code) => reject(new Error(`sweepwatch watch exited (${code}): ${err}`)));
  });
}

const exited = (child) => new Promise((resolve) => child.on('exit', (code) => resolve(code)));

test('watch serves the viewer: the played person and robot, and the stop watch published', { timeout: 150000 }, async () => {
  const { child: watch, port } = await startWatch();
  const watchExit = exited(watch);
  try {
    const url = `http://127.0.0.1:${port}/`;
    const page = await browser.newPage({ viewport: { width: 1400, height: 850 } });
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`exception: ${e.message}`));
    await page.goto(url);
    await page.waitForFunction(() => window.sweepwatch && window.sweepwatch.ready, null, { timeout: 20000 });
    const play = spawn(bin, ['play', collisionScenario, '--to', input], { stdio: 'ignore' });
    const playExit = exited(play);
    // The collision scenario's stop, as the page shows it (polled, bounded).
    let s = null;
    const deadline = Date.now() + 60000;
    while (Date.now() < deadline) {
      s = await page.evaluate(() => window.sweepwatch.summary());
      if (s.verdict === 'stop' && s.reason === 'collision predicted' && s.collisionPoints > 0) break;
      await new Promise((r) => setTimeout(r, 200));
    }
    assert.equal(s.reason, 'collision predicted', `no collision stop shown; last summary: ${JSON.stringify(s)}`);
    assert.equal(s.mode, 'live');
    assert.equal(s.scenario, 'task3-stays-in-the-way-cell');
    assert.equal(await page.textContent('#verdict'), 'STOP');
    assert.ok(s.sensedJoints >= 13 && s.skeletonBones >= 12, `the played person drawn: ${JSON.stringify(s)}`);
    assert.ok(s.robotLinks >= 6 && s.robotSweepPoints > 100, `the robot drawn: ${JSON.stringify(s)}`);
    await page.screenshot({ path: path.join(out, 'watch-stop.png') });
    assert.equal(await playExit, 0);
    assert.deepEqual(problems, []);
    await page.close();
    watch.kill('SIGTERM');
    assert.equal(await watchExit, 0);
    // What the page showed is a verdict watch published.
    const published = readFileSync(events, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const same = published.filter((e) => e.t === s.time && e.verdict === s.verdict && e.reason === s.reason && e.speed_scale === s.speedScale);
    assert.equal(same.length, 1, `the page's stop at t = ${s.time} is not one of watch's ${published.length} verdicts`);
  } finally {
    watch.kill('SIGTERM');
  }
});
