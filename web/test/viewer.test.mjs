// The viewer in a real browser: Debian's Chromium, headless, driven by playwright-core, against a
// running sweepwatch (live) and against a report file opened from disk. Screenshots are saved in
// SWEEPWATCH_TEST_OUTPUT. Run by ctest (viewer.browser) with:
//   SWEEPWATCH_BIN      the sweepwatch program
//   SWEEPWATCH_SCENARIOS the bundled scenarios folder
//   SWEEPWATCH_TEST_OUTPUT where screenshots and reports go
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchChromium, summary, waitForSummary } from './browser.mjs';

const bin = process.env.SWEEPWATCH_BIN;
const scenarios = process.env.SWEEPWATCH_SCENARIOS;
const out = process.env.SWEEPWATCH_TEST_OUTPUT;
assert.ok(bin && scenarios && out, 'SWEEPWATCH_BIN, SWEEPWATCH_SCENARIOS and SWEEPWATCH_TEST_OUTPUT must be set');
mkdirSync(out, { recursive: true });
const collisionScenario = path.join(scenarios, 'fig7-still-robot-touched.yaml');
const clearScenario = path.join(scenarios, 'task3-walks-out-of-the-way-clear.yaml');

let browser;
before(async () => { browser = await launchChromium(); });
after(async () => { await browser?.close(); });

// A page that records console errors, uncaught exceptions and every request it makes.
async function openPage(url) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 850 } });
  const problems = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`exception: ${e.message}`));
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(url);
  await page.waitForFunction(() => window.sweepwatch && window.sweepwatch.ready, null, { timeout: 20000 });
  return { page, problems, requests };
}

// Starts `sweepwatch run` with the live viewer on a free port; resolves with the process and port.
function startLive(scenario, extra = []) {
  const child = spawn(bin, ['run', scenario, '--realtime', '--viewer', '--viewer-port', '0', '--viewer-hold', '60', ...extra],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  return new Promise((resolve, reject) => {
    let err = '';
    const timer = setTimeout(() => reject(new Error(`no viewer address from sweepwatch: ${err}`)), 20000);
    child.stderr.on('data', (d) => {
      err += d;
      const m = /sweepwatch viewer: http:\/\/127\.0\.0\.1:(\d+)\//.exec(err);
      if (m) { clearTimeout(timer); resolve({ child, port: Number(m[1]) }); }
    });
    child.on('exit', (code) => reject(new Error(`sweepwatch exited (${code}): ${err}`)));
  });
}

// A raw GET (the path sent exactly as given, no normalisation of '..').
function rawGet(port, rawPath) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: '127.0.0.1', port, path: rawPath, method: 'GET' }, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => resolve({ status: res.statusCode, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

test('live viewer: scene, skeleton, sweeps, robot; the collision shows red points and STOP', { timeout: 90000 }, async () => {
  const { child, port } = await startLive(collisionScenario);
  try {
    const url = `http://127.0.0.1:${port}/`;
    const { page, problems, requests } = await openPage(url);
    let s = await waitForSummary(page, (x) => x.humanSweepPoints > 0, 'a human sweep', 30000);
    assert.equal(s.mode, 'live');
    assert.equal(s.webgl, true, 'WebGL (SwiftShader) must be available for the 3D view');
    assert.ok(s.robotSweepPoints > 100, `robot sweep drawn (${s.robotSweepPoints} cells)`);
    assert.ok(s.sensedJoints >= 13, `sensed joints drawn (${s.sensedJoints})`);
    assert.ok(s.skeletonBones >= 12, `skeleton bones drawn (${s.skeletonBones})`);
    assert.ok(s.curveSegments > 50, `boundary curves drawn (${s.curveSegments} segments)`);
    assert.ok(s.robotLinks >= 6, `robot links drawn (${s.robotLinks})`);
    await page.screenshot({ path: path.join(out, 'live-before-contact.png') });

    // Three more clients at once: each gets frames too.
    const others = await Promise.all([1, 2, 3].map(() => openPage(url)));
    for (const o of others) await waitForSummary(o.page, (x) => x.humanSweepPoints > 0, 'a human sweep on another page', 30000);

    // fig7: the still robot is touched at ~6.4 s; a stop for the predicted collision comes first.
    s = await waitForSummary(page, (x) => x.verdict === 'stop' && x.collisionPoints > 0, 'STOP with collision points', 60000);
    assert.ok(s.collisionPoints > 0);
    assert.equal(await page.textContent('#verdict'), 'STOP');
    assert.equal(s.speedScale, 0);
    assert.match(await page.textContent('#detail'), /contact in \d+\.\d\d s .*link \d/);
    const red = await page.evaluate(() => {
      const c = window.sweepwatch.summary();
      return c.verdictColour;
    });
    assert.equal(red, '#b3261e');
    await waitForSummary(page, (x) => x.historyRows > 20, 'timing history', 20000);
    await page.screenshot({ path: path.join(out, 'live-stop.png') });
    for (const o of others) assert.deepEqual(o.problems, []);
    assert.deepEqual(problems, []);
    assert.ok(requests.every((r) => r.startsWith(url)), `only the viewer's own server is asked: ${requests.filter((r) => !r.startsWith(url))}`);
    await Promise.all(others.map((o) => o.page.close()));
    await page.close();
  } finally {
    child.kill('SIGTERM');
  }
});

test('viewer serves only its own files: traversal, unknown paths and other methods are refused', { timeout: 60000 }, async () => {
  const { child, port } = await startLive(collisionScenario);
  try {
    for (const p of ['/../CMakeLists.txt', '/..%2f..%2fetc%2fpasswd', '/%2e%2e/%2e%2e/etc/passwd', '/viewer.js/../../README.md',
      '//etc/passwd', '/index.html/..', '/api/../../scenarios/fig7-still-robot-touched.yaml', '/scenarios/fig7-still-robot-touched.yaml']) {
      const r = await rawGet(port, p);
      assert.equal(r.status, 404, `${p} → ${r.status}`);
      assert.equal(r.body, 'not found\n', `${p} must not return a file`);
    }
    assert.equal((await rawGet(port, '/')).status, 200);
    assert.equal((await rawGet(port, '/api/frame?after=x')).status, 400);
    const post = await fetch(`http://127.0.0.1:${port}/api/frame`, { method: 'POST', body: 'x' });
    assert.equal(post.status, 405);
  } finally {
    child.kill('SIGTERM');
  }
});

test('run report: opens from disk, nothing from the network, scrubs to the stop with red points', { timeout: 90000 }, async () => {
  const html = path.join(out, 'fig7-report.html');
  execFileSync(bin, ['run', collisionScenario, '--report', html], { stdio: 'ignore' });
  const { page, problems, requests } = await openPage(pathToFileURL(html).href);
  let s = await summary(page);
  assert.equal(s.mode, 'report');
  assert.equal(s.webgl, true);
  // It opens at the first stop for a predicted collision.
  assert.equal(s.verdict, 'stop');
  assert.ok(s.collisionPoints > 0);
  assert.ok(s.humanSweepPoints > 0 && s.robotSweepPoints > 100 && s.robotLinks >= 6 && s.skeletonBones >= 12, JSON.stringify(s));
  assert.equal(await page.textContent('#verdict'), 'STOP');
  await page.screenshot({ path: path.join(out, 'report-stop.png') });
  // Scrubbing to the start: no collision yet at t = 0.
  s = await page.evaluate(() => window.sweepwatch.showKeyframe(0));
  assert.equal(s.collisionPoints, 0);
  assert.ok(s.time < 0.5);
  await page.screenshot({ path: path.join(out, 'report-start.png') });
  assert.ok(s.historyRows > 100, `timing plot rows (${s.historyRows})`);
  assert.deepEqual(problems, []);
  assert.ok(requests.every((r) => r.startsWith('file:') || r.startsWith('data:')), `requests: ${requests}`);
  await page.close();
});

test('run report of a clear scenario: never a collision point, never a reaction to one; the speed scale shown', { timeout: 90000 }, async () => {
  const html = path.join(out, 'clear-report.html');
  execFileSync(bin, ['run', clearScenario, '--report', html], { stdio: 'ignore' });
  const { page, problems } = await openPage(pathToFileURL(html).href);
  const all = await page.evaluate(() => {
    const seen = [];
    for (let i = 0; i < window.sweepwatch.keyframes; ++i) seen.push(window.sweepwatch.showKeyframe(i));
    return seen;
  });
  assert.ok(all.length >= 10, `${all.length} keyframes`);
  for (const s of all) {
    assert.equal(s.collisionPoints, 0, `t = ${s.time}`);
    assert.notEqual(s.reason, 'collision predicted', `t = ${s.time}`);
    // The verdict box and the speed scale agree: stop 0, clear 1, slow in between and shown in %.
    if (s.verdict === 'stop') assert.equal(s.speedScale, 0, `t = ${s.time}`);
    if (s.verdict === 'clear') assert.equal(s.speedScale, 1, `t = ${s.time}`);
    if (s.verdict === 'slow') {
      assert.ok(s.speedScale > 0 && s.speedScale < 1, `t = ${s.time}: ${s.speedScale}`);
      assert.equal(s.verdictText, `SLOW ${Math.round(100 * s.speedScale)} %`);
    }
  }
  assert.ok(all.some((s) => s.verdict === 'clear'));
  await page.screenshot({ path: path.join(out, 'report-clear.png') });
  assert.deepEqual(problems, []);
  await page.close();
});

// ---------------------------------------------------------------- several people (issue 13)
const peopleScenario = path.join(scenarios, 'people', 'two-walkers-pass-ur5.yaml');
// One walks past while the other touches the still robot: their verdicts differ.
const touchScenario = path.join(scenarios, 'people', 'passer-by-and-toucher-ur5.yaml');

// The oracle: `sweepwatch run --events` of the same scenario (deterministic: the frames, the
// closed loop's robot and the verdicts do not depend on the wall clock). Each cell event by its
// seq, with every person's last event before it.
function cellEvents(scenario, name) {
  const file = path.join(out, `${name}.events.jsonl`);
  execFileSync(bin, ['run', scenario, '--events', file], { stdio: 'ignore' });
  const cells = new Map(), last = {};
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    if (!line) continue;
    const e = JSON.parse(line);
    if (e.kind === 'cell') cells.set(e.seq, { cell: e, persons: { ...last } });
    else last[e.person] = e;
  }
  return cells;
}
const verdictBoxText = (e) => (e.verdict === 'slow' ? `SLOW ${Math.round(100 * e.speed_scale)} %` : e.verdict.toUpperCase());

// Every expected person's skeleton drawn and labelled with its id, a colour each, the cell's
// verdict in the box, each person's in its row (for a person seen within the last 0.1 s: one
// unseen longer may already count as no data).
function assertPeopleShown(s, oracle) {
  const entry = oracle.get(s.seq);
  assert.ok(entry, `a cell event with seq ${s.seq}`);
  const { cell, persons } = entry;
  assert.equal(s.time, cell.t);
  assert.equal(s.people.length, cell.people, `people drawn at ${cell.t}: ${JSON.stringify(s.people)}`);
  assert.equal(new Set(s.people.map((p) => p.colour)).size, s.people.length, 'a colour per person');
  for (const p of s.people) {
    assert.ok(p.person in persons, `person ${p.person} shown at ${cell.t} has had events`);
    assert.equal(p.label, `person ${p.person}`);
    assert.ok(p.bones >= 12, `person ${p.person}: ${p.bones} bones drawn`);
  }
  assert.equal(s.skeletonBones, s.people.reduce((n, p) => n + p.bones, 0));
  assert.equal(s.verdict, cell.verdict, `cell verdict at ${cell.t}`);
  assert.equal(s.speedScale, cell.speed_scale);
  assert.equal(s.verdictText, verdictBoxText(cell));
  assert.equal(s.cellPerson, cell.person);
  assert.equal(s.peopleRows.length, s.people.length);
  s.people.forEach((p, i) => {
    const e = persons[p.person];
    if (cell.t - e.t > 0.1) return;
    assert.equal(p.verdict, e.verdict, `person ${p.person} at ${cell.t}`);
    assert.ok(s.peopleRows[i].includes(verdictBoxText(e)), `${s.peopleRows[i]} shows ${verdictBoxText(e)}`);
  });
}

// A report's keyframes, each shown and summarised.
async function everyKeyframe(page) {
  return page.evaluate(() => {
    const seen = [];
    for (let i = 0; i < window.sweepwatch.keyframes; ++i) seen.push(window.sweepwatch.showKeyframe(i));
    return seen;
  });
}

test('live viewer, two people: two labelled skeletons, the cell verdict in the box, each person listed', { timeout: 90000 }, async () => {
  const oracle = cellEvents(peopleScenario, 'two-walkers');
  const { child, port } = await startLive(peopleScenario);
  try {
    const { page, problems } = await openPage(`http://127.0.0.1:${port}/`);
    const s = await waitForSummary(page, (x) => x.people.length === 2 && x.people.every((p) => p.bones >= 12), 'two skeletons', 30000);
    assert.deepEqual(s.people.map((p) => p.person), [0, 1]);
    assertPeopleShown(s, oracle);
    const labels = await page.$$eval('#labels .person-label', (els) => els.map((e) => [e.textContent, e.style.visibility]));
    assert.deepEqual(labels, [['person 0', 'visible'], ['person 1', 'visible']]);
    await page.screenshot({ path: path.join(out, 'live-two-people.png') });
    assert.deepEqual(problems, []);
    await page.close();
  } finally {
    child.kill('SIGTERM');
  }
});

test('run report, two people: every keyframe draws both, the box shows the cell verdict', { timeout: 90000 }, async () => {
  const oracle = cellEvents(peopleScenario, 'two-walkers');
  const html = path.join(out, 'two-walkers-report.html');
  execFileSync(bin, ['run', peopleScenario, '--report', html], { stdio: 'ignore' });
  const { page, problems } = await openPage(pathToFileURL(html).href);
  const all = await everyKeyframe(page);
  assert.ok(all.length >= 10, `${all.length} keyframes`);
  for (const s of all) {
    assert.deepEqual(s.people.map((p) => p.person), [0, 1]);
    assertPeopleShown(s, oracle);
  }
  // The plots hold the cell's verdicts: one row per cell event.
  assert.equal(all[0].historyRows, oracle.size);
  await page.screenshot({ path: path.join(out, 'report-two-people.png') });
  assert.deepEqual(problems, []);
  await page.close();
});

test('run report, one person touches while the other walks past: the box shows the cell, not the last person', { timeout: 120000 }, async () => {
  const oracle = cellEvents(touchScenario, 'passer-by-and-toucher');
  const html = path.join(out, 'passer-by-and-toucher-report.html');
  execFileSync(bin, ['run', touchScenario, '--report', html], { stdio: 'ignore' });
  const { page, problems } = await openPage(pathToFileURL(html).href);
  const all = await everyKeyframe(page);
  let differing = 0;
  for (const s of all) {
    assertPeopleShown(s, oracle);
    // Where the two people's verdicts differ, the box shows the cell's: the more severe.
    if (s.people.length === 2 && s.people[0].verdict !== s.people[1].verdict) {
      ++differing;
      assert.ok(s.people.some((p) => p.verdict !== s.verdict), `t = ${s.time}`);
    }
  }
  assert.ok(differing > 0, 'keyframes where the two people disagree');
  assert.ok(all.some((s) => s.people.length === 1), 'the passer-by, gone beyond leave_distance, is no longer drawn');
  assert.ok(all.some((s) => s.verdict === 'stop' && s.collisionPoints > 0), 'the toucher\'s predicted contact, in red');
  await page.screenshot({ path: path.join(out, 'report-passer-by-and-toucher.png') });
  assert.deepEqual(problems, []);
  await page.close();
});
