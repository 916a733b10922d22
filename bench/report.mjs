// Writes the measured tables of BENCHMARKS.md from a Google Benchmark JSON file:
//   node bench/report.mjs RESULTS.json BENCHMARKS.md
// Replaces what lies between the "generated" markers; the prose around them is kept.
import { readFileSync, writeFileSync } from 'node:fs';

const [resultsFile, markdownFile] = process.argv.slice(2);
if (!resultsFile || !markdownFile) {
  console.error('usage: node bench/report.mjs RESULTS.json BENCHMARKS.md');
  process.exit(2);
}
const results = JSON.parse(readFileSync(resultsFile, 'utf8'));
const runs = new Map(results.benchmarks.filter((b) => b.run_type === 'iteration').map((b) => [b.name, b]));
const get = (name) => {
  const b = runs.get(name);
  if (!b) throw new Error(`${resultsFile}: no benchmark named ${name}`);
  return b;
};

const toMs = { ns: 1e-6, us: 1e-3, ms: 1, s: 1e3 };
const us = (v) => (v >= 1000 ? `${(v / 1000).toFixed(2)} ms` : v >= 10 ? `${v.toFixed(0)} µs` : `${v.toFixed(2)} µs`);
const ms = (v) => us(v * 1000);
const n = (v) => (v >= 1e6 ? `${(v / 1e6).toFixed(2)} M` : v >= 1e4 ? `${(v / 1e3).toFixed(1)} k` : `${Math.round(v)}`);
const ratio = (a, b) => `${(a / b).toFixed(1)}×`;
const table = (head, rows) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
const met = (ok) => (ok ? 'met' : '**missed**');

const out = [];
const c = results.context;
out.push(`Measured ${c.date} on \`${c.host_name}\`: ${c.num_cpus} CPUs at ${c.mhz_per_cpu} MHz, load average ${c.load_avg.map((x) => x.toFixed(2)).join(' / ')} at the start; `
  + 'one core per benchmark. Times are wall time per iteration: median (p50), p99, max, and Google Benchmark\'s mean.');

// Submodules
out.push('\n### Per submodule (10 mm grid; the CMU walk at 30 Hz, one joint lost per frame; the real UR5 Movement_No1, 35.8 s)\n');
const sub = [
  ['BM_FilterAndRepair', '§3.2 filter + §3.4 repair of one frame'],
  ['BM_BoundaryCurves', '§3.3 boundary curves of one frame'],
  ['BM_HumanSweepTwoFrames/caps:1/dense:1', '§3.5 sweep of two frames 33 ms apart, caps, dense box index (the monitor\'s path)'],
  ['BM_HumanSweepTwoFrames/caps:1/dense:0', 'the same through the hash table only'],
  ['BM_HumanSweepTwoFrames/caps:0/dense:1', 'the same without caps'],
  ['BM_CollisionCheck/mask:1', '§4 check of such a sweep against the robot sweep, masks and time slabs (the monitor\'s path)'],
  ['BM_CollisionCheck/mask:0', 'the same through hash lookups only'],
];
out.push(table(['benchmark', 'what', 'p50', 'p99', 'max', 'mean', 'work'], sub.map(([name, what]) => {
  const b = get(name);
  const work = b.samples ? `${n(b.samples)} samples → ${n(b.voxels)} voxels` : b.robot_voxels ? `robot ${n(b.robot_voxels)} voxels` : '';
  return [`\`${name.replace('BM_', '')}\``, what, us(b.p50_us), us(b.p99_us), us(b.max_us), us(b.mean_us), work];
})));

// Whole cycles, check-driven (the monitor's path) beside the full sweep on the same frames
const cycleRows = (b) => [
  ['filter + repair', b.filter_p50_us, b.filter_p99_us, b.filter_max_us],
  ['boundary curves', b.curves_p50_us, b.curves_p99_us, b.curves_max_us],
  ['surface sweep', b.sweep_p50_us, b.sweep_p99_us, b.sweep_max_us],
  ['collision check', b.check_p50_us, b.check_p99_us, b.check_max_us],
  ['**whole `Monitor::process`**', b.p50_us, b.p99_us, b.max_us],
];
const cycleTable = (driven, full, paper) => table(
  ['submodule', 'check-driven p50', 'p99', 'max', '`FullSweep` p50', 'p99', 'max', 'full / check-driven (p50; p99)', ...(paper ? ['paper, Table II mean'] : [])],
  cycleRows(driven).map((r, k) => {
    const f = cycleRows(full)[k];
    return [r[0], us(r[1]), us(r[2]), us(r[3]), us(f[1]), us(f[2]), us(f[3]), `${ratio(f[1], r[1])} ; ${ratio(f[2], r[2])}`, ...(paper ? [paper[k]] : [])];
  }));

const cyc = get('BM_FullCyclePaperSetting/CheckDriven/iterations:3');
const cycFull = get('BM_FullCyclePaperSetting/FullSweep/iterations:3');
out.push(`\n### Full cycle at the paper's setting (\`FullCyclePaperSetting\`: sweep between the last two frames, 10 mm, one person, a 10 s UR5 task of ${n(cyc.robot_voxels)} voxels; ${n(cyc.frames)} frames)\n`);
out.push(cycleTable(cyc, cycFull, ['–', ms(cyc.paper_curves_ms), ms(cyc.paper_sweep_ms), ms(cyc.paper_check_ms),
  `${ms(cyc.paper_total_without_outliers_ms)} (no outliers), ${ms(cyc.paper_total_ms)} raw`]));

const demo = get('BM_MonitorCycleDemoScenarios/CheckDriven/iterations:2');
const demoFull = get('BM_MonitorCycleDemoScenarios/FullSweep/iterations:2');
out.push(`\nThe bundled scenarios replayed twice (\`MonitorCycleDemoScenarios\`: constant-velocity prediction 0.5 s ahead, the robot's whole schedule, ${n(demo.frames)} frames):\n`);
out.push(cycleTable(demo, demoFull));

const pressed = get('BM_PressedAgainstTheArm/CheckDriven/iterations:2');
const pressedFull = get('BM_PressedAgainstTheArm/FullSweep/iterations:2');
out.push(`\nThe worst case, a person pressed against the moving arm (\`PressedAgainstTheArm\`: every frame's right wrist 3 cm outside the margin-grown forearm of the UR5 running Movement_No1, constant velocity 0.5 s ahead, ${n(pressed.frames)} frames, a contact predicted on ${(100 * pressed.contact_rate).toFixed(0)} % of them):\n`);
out.push(cycleTable(pressed, pressedFull));

// Peers
const sw = get('Peer/sweepwatch/iterations:20');
const peers = [
  ['Peer/sweepwatch/iterations:20', 'sweepwatch `CollisionChecker::check` (robot masks + time slabs)'],
  ['Peer/nanoflann/iterations:3', 'nanoflann KD-tree over the robot voxels (built once), radius search per human voxel + time check'],
  ['Peer/fcl_octree/iterations:2', 'FCL 0.7: human as OctoMap octree (built per frame) vs UR5 capsules at the sampled times'],
  ['Peer/brute_force/iterations:1', 'brute force, every human voxel × every robot voxel of the window ± 0.2 s (every 8th frame)'],
];
out.push(`\n### Peers on identical work (same human sweeps, same robot trajectory, same 10 mm grid, same question: contact in the window, and when)\n`);
out.push(table(['peer', 'p50', 'p99', 'mean', 'vs sweepwatch (p50 / mean)', 'verdicts agree', 'peer only', 'sweepwatch only', 'checks with contact'], peers.map(([name, what]) => {
  const b = get(name);
  return [what, us(b.p50_us), us(b.p99_us), us(b.mean_us), name.startsWith('Peer/sweepwatch') ? '1×' : `${ratio(b.p50_us, sw.p50_us)} / ${ratio(b.mean_us, sw.mean_us)}`,
    `${b.agree} of ${b.agree + b.peer_only + b.sweepwatch_only}`, b.peer_only, b.sweepwatch_only, b.contact_frames];
})));
const fcl = get('Peer/fcl_octree/iterations:2');
const kd = get('Peer/nanoflann/iterations:3');
out.push(`\nFCL's octree build alone: p50 ${us(fcl.octree_build_p50_us)} (${n(fcl.octree_nodes)} nodes), ${fcl.slices_per_frame.toFixed(1)} robot time slices per frame; `
  + `nanoflann's tree over ${n(get('BM_CollisionCheck/mask:1').robot_voxels)} robot voxels builds in ${kd.tree_build_ms.toFixed(0)} ms (offline), worst earliest-time difference ${kd.worst_time_error_s} s.`);

// Cost growth
const base = get('BM_CostGrowth/grid_mm:10/horizon:1/people:1/check_driven:1');
const growth = [[10, 1, 1], [5, 1, 1], [20, 1, 1], [10, 5, 1], [10, 15, 1], [10, 1, 2], [10, 1, 4]];
out.push('\n### Cost against work (`CostGrowth`: per cycle, every person\'s curves + sweep with caps + check, a 10 s UR5 task; check-driven beside `FullSweep`)\n');
out.push(table(['grid', 'horizon (frames)', 'people', 'voxels per person (check-driven / full)', 'robot sweep', 'p50', 'p99', '`FullSweep` p50', 'p99', 'full / check-driven (p99)', 'cost / base (p50)'], growth.map(([g, h, p]) => {
  const b = get(`BM_CostGrowth/grid_mm:${g}/horizon:${h}/people:${p}/check_driven:1`);
  const f = get(`BM_CostGrowth/grid_mm:${g}/horizon:${h}/people:${p}/check_driven:0`);
  return [`${g} mm`, h, p, `${n(b.voxels_per_person)} / ${n(f.voxels_per_person)}`, `${n(b.robot_voxels)} voxels, ${b.robot_MiB.toFixed(1)} MiB`, us(b.p50_us), us(b.p99_us),
    us(f.p50_us), us(f.p99_us), ratio(f.p99_us, b.p99_us), ratio(b.p50_us, base.p50_us)];
})));

// Robot precompute
const pre1 = get('BM_RobotSweepPrecompute/threads:1/iterations:3');
const pre = get('BM_RobotSweepPrecompute/threads:2/iterations:3');
out.push(`\n### Robot precompute (\`RobotSweepPrecompute\`: the first ${pre.trajectory_s.toFixed(1)} s of Movement_No1 at 10 mm)\n`);
out.push(`Two workers (both cores): ${pre.ms_per_trajectory_s.toFixed(1)} ms per second of trajectory (p50 ${us(pre.p50_us)} in all); one: ${pre1.ms_per_trajectory_s.toFixed(1)} ms (${ratio(pre1.p50_us, pre.p50_us)}); ${pre.MiB.toFixed(1)} MiB.`);

// Viewer
out.push('\n### The monitor with the viewer serving (`MonitorWithViewer`: `task2-hammering-in-front-collision` at 4× its pace, the loads interleaved over three rounds)\n');
const vb = get('BM_MonitorWithViewer/iterations:1/real_time');
const loads = [['none', 'nobody watching'], ['watched', 'watched (one look at the start), nobody reading'], ['polling1', '1 browser polling'],
  ['polling4', '4 browsers polling'], ['stalled4', '4 connections stalled mid-request']];
out.push(table(['load', 'process p50', 'process p99', 'process max', 'hand-over p50', 'hand-over p99', 'snapshots', 'skipped hand-overs', 'frames served'],
  loads.map(([k, what]) => [what, us(vb[`${k}_p50_us`]), us(vb[`${k}_p99_us`]), us(vb[`${k}_max_us`]), us(vb[`${k}_handover_p50_us`]),
    us(vb[`${k}_handover_p99_us`]), vb[`${k}_snapshots`], vb[`${k}_skipped`], vb[`${k}_frames_served`]])));

// Targets
const fclRatio = fcl.mean_us / sw.mean_us;
const kdRatio = kd.mean_us / sw.mean_us;
const five = get('BM_CostGrowth/grid_mm:5/horizon:1/people:1/check_driven:1');
const four = get('BM_CostGrowth/grid_mm:10/horizon:1/people:4/check_driven:1');
out.push('\n### Targets (issue 15; issue 6\'s peers)\n');
out.push(table(['target', 'measured', ''], [
  ['full cycle at the paper\'s setting, p50 ≤ 0.05 ms', us(cyc.p50_us), met(cyc.p50_us <= 50)],
  ['… p99 ≤ 0.5 ms', us(cyc.p99_us), met(cyc.p99_us <= 500)],
  ['bundled scenarios replayed, p50 ≤ 0.1 ms', us(demo.p50_us), met(demo.p50_us <= 100)],
  ['… p99 ≤ 1 ms', us(demo.p99_us), met(demo.p99_us <= 1000)],
  ['… max ≤ 2 ms', us(demo.max_us), met(demo.max_us <= 2000)],
  ['pressed against the moving arm, p99 ≤ 2 ms', us(pressed.p99_us), met(pressed.p99_us <= 2000)],
  ['5 mm grid, one person, p99 ≤ 2 ms', us(five.p99_us), met(five.p99_us <= 2000)],
  ['four people at 10 mm, p99 ≤ 2 ms', us(four.p99_us), met(four.p99_us <= 2000)],
  ['check ≥ 20× faster than the FCL route (mean; p50)', `${fclRatio.toFixed(1)}× ; ${ratio(fcl.p50_us, sw.p50_us)}`, met(fclRatio >= 20)],
  ['check ≥ 5× faster than the nanoflann route (mean; p50)', `${kdRatio.toFixed(1)}× ; ${ratio(kd.p50_us, sw.p50_us)}`, met(kdRatio >= 5)],
  ['robot precompute ≤ 20 ms per second of trajectory (2 cores)', `${pre.ms_per_trajectory_s.toFixed(1)} ms`, met(pre.ms_per_trajectory_s <= 20)],
  [`robot sweep of a 30 s task at 10 mm ≤ 64 MiB`, `${pre.MiB.toFixed(1)} MiB (${pre.trajectory_s.toFixed(1)} s)`, met(pre.MiB <= 64)],
]));

const md = readFileSync(markdownFile, 'utf8');
const begin = '<!-- generated by bench/report.mjs: begin -->';
const end = '<!-- generated by bench/report.mjs: end -->';
const a = md.indexOf(begin);
const b = md.indexOf(end);
if (a < 0 || b < a) throw new Error(`${markdownFile}: no "${begin}" … "${end}" section`);
writeFileSync(markdownFile, `${md.slice(0, a + begin.length)}\n${out.join('\n')}\n${md.slice(b)}`);
console.log(`wrote the measured tables into ${markdownFile}`);
