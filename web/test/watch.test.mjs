// The viewer served by `sweepwatch watch` (a live cell) in Debian's headless Chromium, driven by
// playwright-core: `play` sends the collision scenario into the cell while the page watches; the
// page must load without errors, show the played person and robot with a verdict watch
// published, and, once play is done, watch's `no data` stop (the oracle: watch's events file). Run by ctest (viewer.browser_watch) with the
// environment of viewer.test.mjs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { launchChromium, waitForSummary } from './browser.mjs';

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
before(async () => { browser = await launchChromium(); });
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

// The page's verdict is one watch published: the same time, verdict, reason and speed scale.
function expectPublished(published, s) {
  const same = published.filter((e) => e.t === s.time && e.verdict === s.verdict && e.reason === s.reason && e.speed_scale === s.speedScale);
  assert.ok(same.length >= 1, `the page's ${s.verdict} (${s.reason}) at t = ${s.time} is not one of watch's ${published.length} verdicts`);
}

// A starved browser may poll past the collision's second of stops (the page shows the latest
// verdict, not each): what it must show is a played frame with its verdict, and, once the sender
// is gone, the heartbeats' stop for `no data`.
test('watch serves the viewer: the played person and robot with a verdict watch published, then no data', { timeout: 150000 }, async () => {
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
    const playing = await waitForSummary(page, (x) => x.sensedJoints >= 13 && x.skeletonBones >= 12 && x.time > 0,
      'a played frame', 60000);
    assert.equal(playing.mode, 'live');
    assert.equal(playing.scenario, 'task3-stays-in-the-way-cell');
    assert.ok(playing.robotLinks >= 6 && playing.robotSweepPoints > 100, `the robot drawn: ${JSON.stringify(playing)}`);
    await page.screenshot({ path: path.join(out, 'watch-playing.png') });
    assert.equal(await playExit, 0);
    const blind = await waitForSummary(page, (x) => x.reason === 'no data' && x.time > playing.time, 'the heartbeats\' no data', 30000);
    assert.equal(blind.verdict, 'stop');
    assert.equal(blind.speedScale, 0);
    assert.equal(await page.textContent('#verdict'), 'STOP');
    await page.screenshot({ path: path.join(out, 'watch-no-data.png') });
    assert.deepEqual(problems, []);
    await page.close();
    watch.kill('SIGTERM');
    assert.equal(await watchExit, 0);
    const published = readFileSync(events, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    expectPublished(published, playing);
    expectPublished(published, blind);
  } finally {
    watch.kill('SIGTERM');
  }
});
