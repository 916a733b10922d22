// sweepwatch viewer: the live page (polling the sweepwatch process that serves it) and the run
// report (the same page with a finished run's data inlined as window.SWEEPWATCH_REPORT).
// World frame: metres, z up. Times: seconds on the monitor clock.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import uPlot from 'uplot';
import uplotCss from 'uplot/dist/uPlot.min.css';

const style = document.createElement('style');
style.textContent = uplotCss;
document.head.appendChild(style);

const $ = (id) => document.getElementById(id);
const report = window.SWEEPWATCH_REPORT || null;

// ---------------------------------------------------------------- colours
// Viridis, sampled: time runs dark purple → yellow. Red is kept for collisions.
const VIRIDIS = [[0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
  [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
  [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144]];
function viridis(u, out, o) {
  const x = Math.min(Math.max(u, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2);
  const f = x - i;
  for (let c = 0; c < 3; ++c) out[o + c] = VIRIDIS[i][c] * (1 - f) + VIRIDIS[i + 1][c] * f;
}
const VERDICT_COLOUR = { clear: '#1f6f3a', slow: '#b07a12', stop: '#b3261e' };
// Several people: a colour per person (by the person's index in the events), none of them the
// red, orange or grey above.
const PERSON_COLOURS = ['#4fc3f7', '#aed581', '#f48fb1', '#ba68c8', '#4db6ac', '#fff176', '#9fa8da', '#bcaaa4'];
const personColour = (id) => PERSON_COLOURS[id % PERSON_COLOURS.length];
const SKELETON_COLOUR = 0xe8eaed;  // one person's skeleton

// ---------------------------------------------------------------- scene
const view = $('view');
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x14161a);
const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
camera.up.set(0, 0, 1);
camera.position.set(3.2, -3.2, 2.6);
let renderer = null;
let controls = null;
let dirty = true;  // drawn only when something changed: a software-rendered page must not eat the monitor's CPU
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.insertBefore(renderer.domElement, view.firstChild);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0.4, 0, 0.9);
  controls.addEventListener('change', () => { dirty = true; });
  controls.update();
} catch (e) {
  renderer = null;
  $('message').textContent = 'No WebGL in this browser: the 3D view is off; verdicts and plots still update.';
  console.warn('sweepwatch: WebGL unavailable:', e.message);
}
scene.add(new THREE.AmbientLight(0xffffff, 0.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.2);
sun.position.set(2, -3, 5);
scene.add(sun);
const floor = new THREE.GridHelper(6, 24, 0x3a3f47, 0x262a30);
floor.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the cell's floor is x-y
floor.name = 'floor';
scene.add(floor);
const axes = new THREE.AxesHelper(0.3);
axes.name = 'axes';
scene.add(axes);

function pointsObject(name, size, opacity) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute([], 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute([], 3));
  const material = new THREE.PointsMaterial({ size, vertexColors: true, sizeAttenuation: true, transparent: opacity < 1, opacity,
    depthWrite: opacity >= 1 });
  const p = new THREE.Points(geometry, material);
  p.name = name;
  p.frustumCulled = false;
  scene.add(p);
  return p;
}
function linesObject(name, colour, opacity = 1) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute([], 3));
  const l = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity }));
  l.name = name;
  l.frustumCulled = false;
  scene.add(l);
  return l;
}
function setPoints(obj, positions, colours) {
  dirty = true;
  obj.geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  if (colours) obj.geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
  obj.geometry.computeBoundingSphere();
}

const layers = {
  robotSweep: pointsObject('robot-sweep', 0.02, 0.12),
  robotNow: pointsObject('robot-sweep-window', 0.02, 0.55),
  humanSweep: pointsObject('human-sweep', 0.02, 0.6),
  collisions: pointsObject('collision-points', 0.045, 1),
  sensed: pointsObject('skeleton-sensed', 0.035, 1),
  repairedJoints: pointsObject('repaired-joints', 0.06, 1),
  skeleton: linesObject('skeleton', SKELETON_COLOUR),
  curves: linesObject('boundary-curves', 0xf6c177, 0.9),
  predicted: linesObject('predicted-curves', 0xc4a7e7, 0.6),
  robot: new THREE.Group(),
};
layers.robot.name = 'robot';
scene.add(layers.robot);
const LAYER_NAMES = { robotSweep: 'robot sweep', robotNow: 'robot in window', humanSweep: 'human sweep', collisions: 'collisions',
  sensed: 'as sensed', repairedJoints: 'repaired', skeleton: 'skeleton', curves: 'curves', predicted: 'prediction', robot: 'robot' };
for (const [key, obj] of Object.entries(layers)) {
  const label = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = true;
  box.addEventListener('change', () => { obj.visible = box.checked; dirty = true; });
  label.append(box, ' ' + LAYER_NAMES[key]);
  $('layers').appendChild(label);
}

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  if (renderer) renderer.setSize(w, h);
  dirty = true;
}
window.addEventListener('resize', resize);

// ---------------------------------------------------------------- state → scene
let sceneInfo = null;
let lastFrame = null;
let robotCells = null;  // Float32Array of cell centres, with their intervals

function cellCentres(cloud) {
  const n = cloud.cells.length / cloud.stride;
  const pos = new Float32Array(3 * n), t0 = new Float32Array(n), t1 = new Float32Array(n);
  const c = cloud.cell_m;
  for (let i = 0; i < n; ++i) {
    const o = i * cloud.stride;
    pos[3 * i] = (cloud.cells[o] + 0.5) * c;
    pos[3 * i + 1] = (cloud.cells[o + 1] + 0.5) * c;
    pos[3 * i + 2] = (cloud.cells[o + 2] + 0.5) * c;
    t0[i] = cloud.t0 + 1e-3 * cloud.cells[o + 3];
    t1[i] = cloud.t0 + 1e-3 * cloud.cells[o + 4];
  }
  return { pos, t0, t1, n, cell: c };
}

function applyScene(info) {
  sceneInfo = info;
  $('scenario').textContent = `${info.scenario} (${info.robot}, ${info.prediction} ${info.prediction_shift_s} s, grid ${info.grid_spacing_m * 1000} mm)`;
  robotCells = cellCentres(info.robot_sweep);
  const span = Math.max(info.t_end - info.t_begin, 1e-6);
  const col = new Float32Array(3 * robotCells.n);
  for (let i = 0; i < robotCells.n; ++i) viridis((robotCells.t0[i] - info.t_begin) / span, col, 3 * i);
  setPoints(layers.robotSweep, robotCells.pos, col);
  layers.robotSweep.material.size = robotCells.cell;
  layers.robotNow.material.size = robotCells.cell;
}

// The commanded speed scale beside the verdict: SLOW 40 % (stop is 0 %, clear 100 %).
function verdictText(v) { return v.verdict === 'slow' ? `SLOW ${Math.round(100 * v.speed_scale)} %` : v.verdict.toUpperCase(); }
// The reason, or the predicted contact: when, which body part and which link.
function verdictDetail(v) {
  if (!v.collision) return v.reason.replaceAll('_', ' ');
  const ttc = v.time_to_contact === null ? '?' : v.time_to_contact.toFixed(2);
  return `contact in ${ttc} s (at ${v.collision.t.toFixed(3)} s): ${v.collision.body_part.replaceAll('_', ' ')} and link ${v.collision.link}` +
    `, ${v.collision.voxels} voxels`;
}

// Several people (frames of schema 2): every person in f.people, the cell's verdict at the top.
// One person: the frame is that person's.
function framePeople(f) { return f.people || [f]; }

// Several people: each person's verdict in the panel, the cell's decider marked.
function showPeopleList(f) {
  const table = $('people');
  table.replaceChildren();
  table.style.display = f.people ? '' : 'none';
  if (!f.people) return;
  for (const p of f.people) {
    const row = document.createElement('tr');
    row.className = `person ${p.verdict}`;
    row.dataset.person = String(p.person);
    const swatch = document.createElement('td');
    swatch.className = 'swatch';
    swatch.style.background = personColour(p.person);
    const name = document.createElement('td');
    name.className = 'name';
    name.textContent = `person ${p.person}` + (p.person === f.person ? ' (cell)' : '');
    const verdict = document.createElement('td');
    verdict.className = `verdict ${p.verdict}`;
    verdict.textContent = verdictText(p);
    const detail = document.createElement('td');
    detail.className = 'detail';
    detail.textContent = verdictDetail(p);
    row.append(swatch, name, verdict, detail);
    table.appendChild(row);
  }
}

function applyFrame(f) {
  lastFrame = f;
  const verdict = $('verdict');
  verdict.textContent = verdictText(f);
  verdict.className = f.verdict;
  if (f.people) {
    // The cell's verdict is its deciding person's: say whose, and that person's contact.
    const decider = f.people.find((p) => p.person === f.person);
    const who = f.person === null ? `${f.people.length} people` : `person ${f.person}`;
    $('detail').textContent = `${who}: ${decider ? verdictDetail(decider) : f.reason.replaceAll('_', ' ')}`;
  } else {
    $('detail').textContent = verdictDetail(f);
  }
  showPeopleList(f);
  $('now').textContent = `${f.t.toFixed(3)} s`;
  $('frames').textContent = `${f.frames} (${f.frames_rejected})`;
  $('window').textContent = `${f.window[0].toFixed(3)} – ${f.window[1].toFixed(3)} s`;
  $('cycle').textContent = `${f.timing.total.toFixed(3)} ms (sweep ${f.timing.sweep.toFixed(3)}, check ${f.timing.check.toFixed(3)})`;

  // Skeleton: as sensed (grey points), as repaired (lines: one person's light grey, several
  // people's each in its colour, labelled), repaired joints orange.
  const people = framePeople(f);
  const several = Boolean(f.people);
  const sensed = [], sensedCol = [], rep = [], repCol = [], repairedNames = [], bones = [], boneCol = [];
  const curves = [], predicted = [], sweepPos = [], sweepCol = [], collisionPoints = [];
  let sweepCell = 0;
  personDrawn = [];
  for (const p of people) {
    const prefix = several ? `${p.person}: ` : '';
    for (let j = 0; j < p.joints.length; ++j) {
      const jv = p.joints[j];
      if (jv.sensed) { sensed.push(...jv.sensed); sensedCol.push(0.6, 0.62, 0.65); }
      if (jv.status === 'repaired' && jv.position) {
        rep.push(...jv.position); repCol.push(1.0, 0.55, 0.1);
        repairedNames.push(`${prefix}${sceneInfo.joints[j]}→${jv.mapped_to}`);
      }
    }
    const colour = several ? new THREE.Color(personColour(p.person)) : null;
    let personBones = 0;
    for (const [a, b] of sceneInfo.bones) {
      const pa = p.joints[a].position, pb = p.joints[b].position;
      if (pa && pb && p.joints[a].status !== 'missing' && p.joints[b].status !== 'missing') {
        bones.push(...pa, ...pb);
        if (colour) boneCol.push(colour.r, colour.g, colour.b, colour.r, colour.g, colour.b);
        ++personBones;
      }
    }
    if (several) personDrawn.push({ person: p.person, bones: personBones, colour: personColour(p.person), anchor: labelAnchor(p.joints) });
    curves.push(...curveSegments(p.curves));
    predicted.push(...curveSegments(p.predicted_curves));
    // Each person's sweep coloured over that person's window.
    const hs = cellCentres(p.human_sweep);
    const w0 = p.window[0], span = Math.max(p.window[1] - w0, 1e-6), c = [0, 0, 0];
    for (let i = 0; i < hs.n; ++i) {
      sweepPos.push(hs.pos[3 * i], hs.pos[3 * i + 1], hs.pos[3 * i + 2]);
      viridis((hs.t0[i] - w0) / span, c, 0);
      sweepCol.push(c[0], c[1], c[2]);
    }
    sweepCell = sweepCell || hs.cell;
    if (p.collision) collisionPoints.push(...p.collision.points);
  }
  setPoints(layers.sensed, sensed, sensedCol);
  setPoints(layers.repairedJoints, rep, repCol);
  $('repaired').textContent = repairedNames.length ? repairedNames.join(', ') : 'none';
  const skeletonMaterial = layers.skeleton.material;
  if (skeletonMaterial.vertexColors !== several) {
    skeletonMaterial.vertexColors = several;
    skeletonMaterial.color.set(several ? 0xffffff : SKELETON_COLOUR);
    skeletonMaterial.needsUpdate = true;
  }
  setPoints(layers.skeleton, bones, several ? boneCol : null);
  showPersonLabels();
  setPoints(layers.curves, curves);
  setPoints(layers.predicted, predicted);

  // Human sweeps coloured over their windows; the robot's cells occupied within the frame's window, likewise.
  const w0 = f.window[0], w1 = f.window[1], span = Math.max(w1 - w0, 1e-6);
  setPoints(layers.humanSweep, sweepPos, sweepCol);
  layers.humanSweep.material.size = sweepCell || 0.02;
  if (robotCells) {
    const pos = [], col = [], c = [0, 0, 0];
    for (let i = 0; i < robotCells.n; ++i) {
      if (robotCells.t1[i] < w0 || robotCells.t0[i] > w1) continue;
      pos.push(robotCells.pos[3 * i], robotCells.pos[3 * i + 1], robotCells.pos[3 * i + 2]);
      viridis((Math.max(robotCells.t0[i], w0) - w0) / span, c, 0);
      col.push(c[0], c[1], c[2]);
    }
    setPoints(layers.robotNow, pos, col);
  }
  setPoints(layers.collisions, collisionPoints, collisionPoints.map((_, i) => (i % 3 === 0 ? 1 : 0.05)));

  // Robot at the event's time: a cylinder per link piece.
  const links = layers.robot;
  while (links.children.length > f.robot.length) links.remove(links.children[links.children.length - 1]);
  const up = new THREE.Vector3(0, 1, 0);
  f.robot.forEach((seg, i) => {
    if (!seg.a || !seg.b) return;
    const a = new THREE.Vector3(...seg.a), b = new THREE.Vector3(...seg.b);
    const len = a.distanceTo(b);
    let mesh = links.children[i];
    if (!mesh) {
      mesh = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 20), new THREE.MeshStandardMaterial({ color: 0x8fa3b8, metalness: 0.2, roughness: 0.6 }));
      links.add(mesh);
    }
    const r = sceneInfo.link_radius_m[seg.link - 1];
    mesh.scale.set(r, Math.max(len, 1e-4), r);
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    mesh.quaternion.setFromUnitVectors(up, b.clone().sub(a).normalize());
    mesh.name = `link-${seg.link}`;
  });
}

// Several people: a label over each person's skeleton, "person N" in the person's colour.
let personDrawn = [];  // [{ person, bones, colour, anchor: [x, y, z] or null }] of the frame shown
function labelAnchor(joints) {
  const order = ['head', 'nose', 'neck'].map((n) => sceneInfo.joints.indexOf(n)).filter((i) => i >= 0);
  for (const i of order) if (joints[i] && joints[i].position) return joints[i].position;
  const any = joints.find((j) => j.position);
  return any ? any.position : null;
}
function showPersonLabels() {
  const box = $('labels');
  while (box.children.length > personDrawn.length) box.removeChild(box.lastChild);
  personDrawn.forEach((p, i) => {
    let label = box.children[i];
    if (!label) {
      label = document.createElement('div');
      label.className = 'person-label';
      box.appendChild(label);
    }
    label.textContent = `person ${p.person}`;
    label.dataset.person = String(p.person);
    label.style.color = p.colour;
    label.style.display = p.anchor ? '' : 'none';
  });
  placePersonLabels();
}
// Each label just above its person's head, where the camera sees it (after any camera move).
function placePersonLabels() {
  const box = $('labels');
  const w = view.clientWidth, h = view.clientHeight, v = new THREE.Vector3();
  personDrawn.forEach((p, i) => {
    const label = box.children[i];
    if (!label || !p.anchor) return;
    v.set(p.anchor[0], p.anchor[1], p.anchor[2] + 0.25).project(camera);
    const visible = v.z < 1;
    label.style.visibility = visible ? 'visible' : 'hidden';
    label.style.left = `${((v.x + 1) / 2) * w}px`;
    label.style.top = `${((1 - v.y) / 2) * h}px`;
  });
}

function curveSegments(curves) {
  const out = [];
  for (const c of curves) {
    const p = c.points, n = p.length / 3;
    const last = c.closed ? n : n - 1;
    for (let i = 0; i < last; ++i) {
      const k = (i + 1) % n;
      out.push(p[3 * i], p[3 * i + 1], p[3 * i + 2], p[3 * k], p[3 * k + 1], p[3 * k + 2]);
    }
  }
  return out;
}

// ---------------------------------------------------------------- plots (Figs 11–12)
const history = { t: [], filter_repair: [], curves: [], sweep: [], check: [], total: [], frames_rejected: [], stop: [], speed_scale: [], seq: -1 };
let timingPlot = null, rejectedPlot = null, cursorTime = null;
function plotWidth() { return Math.max($('panel').clientWidth - 30, 200); }
function makePlots() {
  const axesStyle = { stroke: '#9aa0a6', grid: { stroke: '#2a2d33' }, ticks: { stroke: '#2a2d33' } };
  const cursorLine = (u) => {
    if (cursorTime === null) return;
    const x = u.valToPos(cursorTime, 'x', true);
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = '#ffffff';
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  };
  timingPlot = new uPlot({ width: plotWidth(), height: 180, hooks: { draw: [cursorLine] },
    scales: { x: { time: false } }, axes: [axesStyle, axesStyle],
    series: [{ label: 't (s)' },
      { label: 'filter+repair', stroke: '#8ab4f8', points: { show: false } },
      { label: 'curves', stroke: '#f6c177', points: { show: false } },
      { label: 'sweep', stroke: '#81c995', points: { show: false } },
      { label: 'check', stroke: '#c58af9', points: { show: false } },
      { label: 'total', stroke: '#e8eaed', width: 1.5, points: { show: false } }] },
  [[], [], [], [], [], []], $('timing'));
  rejectedPlot = new uPlot({ width: plotWidth(), height: 150, hooks: { draw: [cursorLine] },
    scales: { x: { time: false }, stop: { range: [0, 1.05] } },
    axes: [axesStyle, axesStyle, { ...axesStyle, scale: 'stop', side: 1, values: (u, v) => v.map((x) => (x === 1 ? '1 / stop' : x === 0 ? '0' : '')) }],
    series: [{ label: 't (s)' },
      { label: 'rejected', stroke: '#f28b82', points: { show: false } },
      { label: 'stop', scale: 'stop', stroke: '#b3261e', fill: 'rgba(179,38,30,0.25)', points: { show: false } },
      { label: 'speed scale', scale: 'stop', stroke: '#f6c177', width: 1.5, points: { show: false } }] },
  [[], [], [], []], $('rejected'));
}
function resetHistory() {
  for (const k of ['t', 'filter_repair', 'curves', 'sweep', 'check', 'total', 'frames_rejected', 'stop', 'speed_scale']) history[k] = [];
  history.seq = -1;
}
function appendHistory(h) {
  for (let i = 0; i < h.seq.length; ++i) {
    if (h.seq[i] <= history.seq) continue;
    history.seq = h.seq[i];
    history.t.push(h.t[i]);
    for (const k of ['filter_repair', 'curves', 'sweep', 'check', 'total']) history[k].push(h.accepted[i] ? h[k][i] : null);
    history.frames_rejected.push(h.frames_rejected[i]);
    history.stop.push(h.verdict[i] === 'stop' ? 1 : 0);
    history.speed_scale.push(h.speed_scale[i]);
  }
  timingPlot.setData([history.t, history.filter_repair, history.curves, history.sweep, history.check, history.total]);
  rejectedPlot.setData([history.t, history.frames_rejected, history.stop, history.speed_scale]);
}

// ---------------------------------------------------------------- render loop
function frameLoop() {
  if (renderer && dirty) {
    dirty = false;
    renderer.render(scene, camera);
    placePersonLabels();
  }
  requestAnimationFrame(frameLoop);
}

function summary() {
  const count = (obj) => obj.geometry.getAttribute('position').count;
  return {
    mode: report ? 'report' : 'live',
    scenario: sceneInfo ? sceneInfo.scenario : null,
    webgl: renderer !== null,
    verdict: lastFrame ? lastFrame.verdict : null,
    reason: lastFrame ? lastFrame.reason : null,
    speedScale: lastFrame ? lastFrame.speed_scale : null,
    verdictText: document.getElementById('verdict').textContent,
    time: lastFrame ? lastFrame.t : null,
    seq: lastFrame ? lastFrame.seq : null,
    robotSweepPoints: count(layers.robotSweep),
    robotWindowPoints: count(layers.robotNow),
    humanSweepPoints: count(layers.humanSweep),
    collisionPoints: count(layers.collisions),
    sensedJoints: count(layers.sensed),
    repairedJoints: count(layers.repairedJoints),
    skeletonBones: count(layers.skeleton) / 2,
    curveSegments: count(layers.curves) / 2,
    robotLinks: layers.robot.children.length,
    historyRows: history.t.length,
    verdictColour: lastFrame ? VERDICT_COLOUR[lastFrame.verdict] : null,
    // Several people: each skeleton drawn (its person, bones, colour, label) and each person's verdict.
    people: personDrawn.map((p, i) => {
      const shown = lastFrame.people.find((q) => q.person === p.person);
      const label = $('labels').children[i];
      return { person: p.person, bones: p.bones, colour: p.colour, label: label ? label.textContent : null,
        verdict: shown.verdict, speedScale: shown.speed_scale, reason: shown.reason };
    }),
    cellPerson: lastFrame && lastFrame.people ? lastFrame.person : null,
    peopleRows: Array.from(document.querySelectorAll('#people tr.person')).map((r) => r.textContent),
  };
}

// ---------------------------------------------------------------- live and report modes
async function getJson(url) {
  const r = await fetch(url, { cache: 'no-store' });
  if (r.status === 204) return null;
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r.json();
}

async function live() {
  applyScene(await getJson('api/scene'));
  let version = 0, lastHistory = 0, failures = 0;
  const poll = async () => {
    let f = null, h = null;
    try {
      f = await getJson(`api/frame?after=${version}&run=${sceneInfo.run}`);
      if (f && f.run !== sceneInfo.run) {  // the next scenario of a demo: a new scene, new numbering
        applyScene(await getJson('api/scene'));
        resetHistory();
      }
      const now = performance.now();
      if (now - lastHistory > 400) {
        lastHistory = now;
        h = await getJson(`api/history?from=${history.seq + 1}&run=${sceneInfo.run}`);
      }
      if (failures >= 3 && renderer) $('message').textContent = '';  // answering again
      failures = 0;
    } catch (e) {
      // The run may have ended and its server gone: say so, and never show a stale 'clear'.
      if (++failures === 3) {
        $('message').textContent = 'sweepwatch is not answering: the last verdict shown is stale.';
        const v = $('verdict');
        v.textContent = 'NO DATA';
        v.className = 'none';
      }
    }
    try {
      if (f) { version = f.version; applyFrame(f); }
      if (h) appendHistory(h);
    } catch (e) {
      console.error('sweepwatch viewer: cannot show a frame:', e);  // a fault of the page, not of the network
    }
    setTimeout(poll, 100);
  };
  poll();
}

function reportMode() {
  applyScene(report.scene);
  appendHistory(report.history);
  const keys = report.keyframes;
  const slider = $('time');
  $('scrub').style.display = 'flex';
  slider.max = String(keys.length - 1);
  const show = (i) => {
    const f = keys[i];
    applyFrame(f);
    cursorTime = f.t;
    timingPlot.redraw(false);
    rejectedPlot.redraw(false);
    $('timelabel').textContent = `${f.t.toFixed(2)} s`;
  };
  slider.addEventListener('input', () => show(Number(slider.value)));
  let playing = null;
  $('play').addEventListener('click', () => {
    if (playing) { clearInterval(playing); playing = null; $('play').textContent = 'play'; return; }
    $('play').textContent = 'pause';
    playing = setInterval(() => {
      const i = (Number(slider.value) + 1) % keys.length;
      slider.value = String(i);
      show(i);
    }, 100);
  });
  // Open at the first stop for a predicted collision, if there is one: that is what a report is read for.
  const firstStop = keys.findIndex((f) => f.verdict === 'stop' && framePeople(f).some((p) => p.collision));
  const start = firstStop >= 0 ? firstStop : 0;
  slider.value = String(start);
  show(start);
  window.sweepwatch.showKeyframe = (i) => { slider.value = String(i); show(i); return summary(); };
  window.sweepwatch.keyframes = keys.length;
}

window.sweepwatch = { summary, ready: false };
makePlots();
resize();
frameLoop();
(report ? Promise.resolve(reportMode()) : live())
  .then(() => { window.sweepwatch.ready = true; })
  .catch((e) => { $('message').textContent = `cannot load: ${e.message}`; console.error(e); });
