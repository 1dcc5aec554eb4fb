// The dashboard's pure logic: values, series, slider ranges, poses, the graph model, the stack.

import test from 'node:test';
import assert from 'node:assert/strict';
import {random, requireDashboard} from './harness.mjs';
import {formatNumber, parseArgument, parseSeriesPath, pick} from '../../../web/dashboard/src/lib/values.js';
import {Series, align, toCsv} from '../../../web/dashboard/src/lib/series.js';
import {isNonNegative, sliderRange, schemaFor} from '../../../web/dashboard/src/lib/ranges.js';
import {fromHomogeneous, quaternionFromRpy, robotPose} from '../../../web/dashboard/src/lib/pose.js';
import {graphKey, search, toElk} from '../../../web/dashboard/src/lib/graph_model.js';
import {errorNormSignal, pushCandidates, solverView, stackRows, statusWords} from '../../../web/dashboard/src/lib/stack_model.js';
import {drawable} from '../../../web/dashboard/src/lib/view_model.js';

test('series paths name a signal and an element', () => {
  assert.deepEqual(parseSeriesPath('dynamic.com[2]'), {signal: 'dynamic.com', index: [2]});
  assert.deepEqual(parseSeriesPath(' sot.jacobian:hand[1][30] '), {signal: 'sot.jacobian:hand', index: [1, 30]});
  assert.deepEqual(parseSeriesPath('hand.errorNorm'), {signal: 'hand.errorNorm', index: []});
  assert.throws(() => parseSeriesPath('errorNorm'), /is not "entity.signal"/);
  assert.throws(() => parseSeriesPath('a.b[x]'), /is not/);
});

test('pick reads numbers out of values and nothing else', () => {
  assert.equal(pick([[1, 2], [3, 4]], [1, 0]), 3);
  assert.equal(pick(true, []), 1);
  assert.equal(pick([1, 2], [5]), null);
  assert.equal(pick('text', []), null);
  assert.equal(pick(null, [0]), null);
});

test('command arguments are read as their declared types', () => {
  assert.equal(parseArgument(' 3 ', 'int'), 3);
  assert.throws(() => parseArgument('3.5', 'int'), /not an integer/);
  assert.equal(parseArgument('2.5e-1', 'double'), 0.25);
  assert.throws(() => parseArgument('', 'double'), /not a number/);
  assert.equal(parseArgument('false', 'bool'), false);
  assert.equal(parseArgument(' keep spaces ', 'string'), ' keep spaces ');
  assert.deepEqual(parseArgument('[1, 2]', 'vector'), [1, 2]);
  assert.throws(() => parseArgument('[1,', 'vector'), /not JSON for a vector/);
  assert.equal(formatNumber(0.000012345), '1.234e-5');
  assert.equal(formatNumber(12.3456789), '12.346');
});

test('a series keeps one sample per tick within its window', () => {
  const s = new Series('x');
  for (let k = 0; k <= 100; k++) s.push(k, k * 0.1, k);
  assert.equal(s.push(100, 10, 0), false, 'a repeated tick is not added');
  s.trim(2.0);
  // Samples at t >= 10 - 2 stay: ticks 80..100 (floating-point: 8.0 may read 8.000000000000002).
  assert.ok(s.length === 21 || s.length === 20, `length ${s.length}`);
  assert.equal(s.times().at(-1), 10);
  assert.equal(s.received, 101);
  s.clear();
  assert.equal(s.length, 0);
});

test('a smaller tick (a restarted server) starts the series again', () => {
  const s = new Series('x');
  for (let k = 100; k < 110; k++) s.push(k, k * 0.01, k);
  assert.equal(s.push(3, 0.03, -1), true);
  assert.deepEqual([s.times(), s.values()], [[0.03], [-1]]);
  assert.equal(s.push(4, 0.04, -2), true);
});

test('trimming many samples compacts the buffer and keeps the newest', () => {
  const s = new Series('x');
  for (let k = 0; k < 20000; k++) {
    s.push(k, k * 0.001, Math.sin(k));
    s.trim(1.0);
  }
  assert.ok(s.t.length < 6000, `buffer holds ${s.t.length}`);
  assert.equal(s.values().at(-1), Math.sin(19999));
  assert.ok(Math.abs(s.times()[0] - 18.999) < 2e-3);
});

test('series are aligned on the union of their times, gaps as null, and exported as CSV', () => {
  const a = new Series('a.x');
  const b = new Series('b "y", z');
  a.push(1, 0.1, 1);
  a.push(3, 0.3, 3);
  b.push(2, 0.2, 20);
  b.push(3, 0.3, 30);
  assert.deepEqual(align([a, b]), [[0.1, 0.2, 0.3], [1, null, 3], [null, 20, 30]]);
  // Series fed by the same notifications share their times: aligned as they are.
  const c = new Series('c');
  const d = new Series('d');
  for (let k = 0; k < 5; k++) {
    c.push(k, k / 10, k);
    d.push(k, k / 10, -k);
  }
  c.trim(0.25);
  d.trim(0.25);
  assert.deepEqual(align([c, d]), [[0.2, 0.3, 0.4], [2, 3, 4], [-2, -3, -4]]);
  const csv = toCsv([a, b]);
  assert.equal(csv, 'time,a.x,"b ""y"", z"\n0.1,1,\n0.2,,20\n0.3,3,30\n');
});

test('slider ranges hold the value, keep gains non-negative and obey a schema', () => {
  const rand = random(7);
  for (let i = 0; i < 200; i++) {
    const v = (rand() - 0.5) * 10 ** (rand() * 6 - 3);
    const r = sliderRange('offset', v, null);
    assert.ok(r.min <= v && v <= r.max, `${v} in [${r.min}, ${r.max}]`);
    const g = sliderRange('controlGain', Math.abs(v), null);
    assert.equal(g.min, 0);
    assert.ok(Math.abs(v) <= g.max);
  }
  const r = sliderRange('mass', 2, {type: 'number', exclusiveMinimum: 0, maximum: 50});
  assert.deepEqual([r.max, r.exclusiveMin], [50, true]);
  assert.ok(r.min > 0 && r.min <= r.step, 'the slider stays off an excluded minimum');
  const e = sliderRange('x', 0.5, {exclusiveMaximum: 1});
  assert.ok(e.max < 1 && e.max >= 1 - e.step);
  assert.ok(isNonNegative('controlGain', null) && isNonNegative('x', {minimum: 0}));
  assert.ok(!isNonNegative('offset', null) && !isNonNegative('x', {minimum: -1}));
  const factory = [{type: 'Pendulum', params: {properties: {mass: {maximum: 5}}}}];
  assert.deepEqual(schemaFor(factory, 'Pendulum', 'mass'), {maximum: 5});
  assert.equal(schemaFor(factory, 'Pendulum', 'length'), null);
});

// R = Rz(yaw) Ry(pitch) Rx(roll), multiplied out as matrices: the convention of q.
function rotationFromRpy(r, p, y) {
  const mul = (A, B) => A.map((row) => B[0].map((_, j) => row.reduce((s, a, k) => s + a * B[k][j], 0)));
  const Rx = [[1, 0, 0], [0, Math.cos(r), -Math.sin(r)], [0, Math.sin(r), Math.cos(r)]];
  const Ry = [[Math.cos(p), 0, Math.sin(p)], [0, 1, 0], [-Math.sin(p), 0, Math.cos(p)]];
  const Rz = [[Math.cos(y), -Math.sin(y), 0], [Math.sin(y), Math.cos(y), 0], [0, 0, 1]];
  return mul(mul(Rz, Ry), Rx);
}

function rotationFromQuaternion({x, y, z, w}) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
  ];
}

function maxDifference(A, B) {
  return Math.max(...A.flatMap((row, i) => row.map((a, j) => Math.abs(a - B[i][j]))));
}

test('the base quaternion is R = Rz(yaw) Ry(pitch) Rx(roll), and homogeneous matrices convert back', () => {
  const rand = random(11);
  for (let i = 0; i < 500; i++) {
    const [r, p, y] = [rand(), rand(), rand()].map((u) => (u - 0.5) * 2 * Math.PI);
    const R = rotationFromRpy(r, p, y);
    const q = quaternionFromRpy(r, p, y);
    assert.ok(maxDifference(rotationFromQuaternion(q), R) < 1e-12);
    const m = [[...R[0], 1], [...R[1], -2], [...R[2], 3], [0, 0, 0, 1]];
    const back = fromHomogeneous(m);
    assert.deepEqual(back.position, [1, -2, 3]);
    assert.ok(maxDifference(rotationFromQuaternion(back.quaternion), R) < 1e-12, `rpy ${r} ${p} ${y}`);
  }
});

test('q maps onto the base pose and the joints by name', () => {
  const pose = robotPose([1, 2, 3, 0, 0, Math.PI / 2, 0.5, -0.5], ['a', 'b']);
  assert.deepEqual(pose.position, [1, 2, 3]);
  assert.ok(Math.abs(pose.quaternion.z - Math.SQRT1_2) < 1e-15);
  assert.deepEqual(pose.joints, {a: 0.5, b: -0.5});
  assert.deepEqual(robotPose([0.1, 0.2], ['a', 'b']).joints, {a: 0.1, b: 0.2});
  assert.throws(() => robotPose([1, 2, 3], ['a', 'b']), /q has 3 values for 2 joints/);
});

const graph = {
  entities: [{name: 'robot', type: 'Device'}, {name: 'dyn', type: 'Dynamic'}, {name: 'sot', type: 'SOT'},
    {name: 'hand', type: 'Task'}],
  edges: [{from: 'robot.state', to: 'dyn.position'}, {from: 'dyn.Jhand', to: 'hand.jacobian'},
    {from: 'hand.task', to: 'sot.task:hand'}, {from: 'sot.control', to: 'robot.control'},
    {from: 'ghost.out', to: 'sot.in'}],
};

test('search finds entities by name, type and plugged signal', () => {
  assert.deepEqual([...search(graph, 'DYNAMIC')], ['dyn']);
  assert.deepEqual([...search(graph, 'task:hand')], ['sot']);
  assert.deepEqual([...search(graph, 'jhand')], ['dyn']);
  assert.equal(search(graph, '  ').size, 0);
  assert.notEqual(graphKey(graph), graphKey({...graph, edges: graph.edges.slice(1)}));
});

test('ELK lays the graph out in layers without overlaps', async () => {
  const ELK = requireDashboard('elkjs/lib/elk.bundled.js');
  const elkGraph = toElk(graph);
  assert.equal(elkGraph.edges.length, 4, 'the plug from an unknown entity is left out');
  const laid = await new ELK().layout(elkGraph);
  const boxes = laid.children;
  assert.equal(boxes.length, 4);
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const [a, b] = [boxes[i], boxes[j]];
      const apart = a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y;
      assert.ok(apart, `${a.id} and ${b.id} overlap`);
    }
  }
  // The loop robot -> dyn -> hand -> sot -> robot has one edge turned back; the others go right.
  const x = Object.fromEntries(boxes.map((b) => [b.id, b.x]));
  const rightwards = elkGraph.edges.filter((e) => x[e.targets[0]] > x[e.sources[0]]).length;
  assert.equal(rightwards, 3);
  for (const e of laid.edges) assert.ok(e.sections && e.sections.length > 0, `edge ${e.id} is routed`);
});

// A solver as the SOT describes itself: roles and properties, no type name needed.
const signal = (name, direction, roles = [], properties = {}, extra = {}) => ({name, direction, type: 'vector', time: 3, roles, properties, ...extra});
const solver = {
  name: 'sot', type: 'AnySolver', roles: ['solver'],
  properties: {list_command: 'list', push_command: 'push', up_command: 'raise', accepts: 'velocity_task'},
  signals: [
    signal('control', 'out'),
    signal('rk', 'out', ['level_report'], {label: 'rank'}),
    signal('res', 'out', ['level_report'], {label: 'residual'}),
    signal('flags', 'out', ['bitfield'], {bit0: 'a task is not met', bit2: 'the limits cannot be met', clear: 'all met'}),
    signal('bounds', 'out', ['report'], {label: 'rows at a bound'}),
    signal('rk', 'in', ['level_report']),
  ],
};

test('a solver is read from its roles and properties', () => {
  const v = solverView(solver);
  assert.deepEqual(v.commands, {list: 'list', push: 'push', remove: null, up: 'raise', down: null});
  assert.equal(v.accepts, 'velocity_task');
  assert.deepEqual(v.levelReports, [{signal: 'rk', label: 'rank'}, {signal: 'res', label: 'residual'}], 'outputs only, in order');
  assert.equal(v.status.signal, 'flags');
  assert.deepEqual(v.reports, [{signal: 'bounds', label: 'rows at a bound'}]);
  const bare = solverView({name: 's', signals: []});
  assert.equal(bare.status, null);
  assert.equal(bare.accepts, 'task');
});

test('stack rows join the list with the level reports; tasks are told by their roles', () => {
  const rows = stackRows(['feet', 'hand'], [[6, 3], [0, 0.5], [1]], {hand: 0.2});
  assert.deepEqual(rows[1], {name: 'hand', level: 2, errorNorm: 0.2, reports: [3, 0.5, null]});
  assert.equal(rows[0].errorNorm, null);
  assert.deepEqual(stackRows(['a'], [undefined], {})[0].reports, [null], 'no value yet');
  const task = (name, roles) => ({name, roles, signals: [signal('e', 'out', ['error_norm'])]});
  const ds = [task('a', ['velocity_task']), task('b', ['velocity_task']), task('c', ['task']), {name: 'd', signals: []}];
  assert.deepEqual(pushCandidates(ds, ['a'], 'velocity_task'), ['b']);
  assert.deepEqual(pushCandidates(ds, []), ['c'], 'the role "task" by default');
  assert.equal(errorNormSignal(ds[0]), 'e');
  assert.equal(errorNormSignal(ds[3]), null);
  assert.equal(errorNormSignal(null), null);
});

test('a bitfield reads as the meanings of its set bits', () => {
  const {properties} = solverView(solver).status;
  assert.equal(statusWords(0, properties), 'all met');
  assert.equal(statusWords(5, properties), 'a task is not met; the limits cannot be met');
  assert.equal(statusWords(4, properties), 'the limits cannot be met');
  assert.equal(statusWords(2, properties), 'status 2', 'a bit without a meaning');
  assert.equal(statusWords(0, {}), 'no flag set');
  const wide = {bit10: 'ten', bit1: 'one'};
  assert.equal(statusWords(2 ** 10 + 2, wide), 'one; ten', 'in bit order');
});

test('the 3D view draws what the roles say', () => {
  const s = (path, direction, type, roles, time = 5) => ({path, direction, type, roles, time});
  const signals = [
    s('dyn.hand', 'out', 'homogeneous', ['pose']),
    s('dyn.unused', 'out', 'homogeneous', ['pose'], null),
    s('dyn.com', 'out', 'vector', ['com']),
    s('dyn.Jhand', 'out', 'matrix', []),
    s('hand.reference', 'in', 'homogeneous', ['target'], null),
    s('com_feature.reference', 'in', 'vector', ['target']),
    s('other.pose', 'out', 'vector', ['pose']),
    {path: 'old.server', direction: 'out', type: 'homogeneous', time: 1},
  ];
  assert.deepEqual(drawable(signals), [
    {path: 'dyn.hand', kind: 'pose'},
    {path: 'dyn.com', kind: 'com'},
    {path: 'hand.reference', kind: 'target-frame'},
    {path: 'com_feature.reference', kind: 'target-point'},
  ]);
});
