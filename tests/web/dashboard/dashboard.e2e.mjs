// The dashboard in headless Chromium against a real `sot run` of the default deployment: every
// panel driven as a user would, each effect checked over the API. Screenshots go to the artefacts.

import test, {after, before} from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {artifacts, rpc, sleep, startSot, until} from './harness.mjs';
import {launch, watchErrors} from './browser.mjs';

const DEPLOYMENT = 'deploy/humanoid.json';
let server;
let browser;
let page;
let errors;

const shot = (name) => page.screenshot({path: path.join(artifacts, name)});
const dashboard = (fn, arg) => page.evaluate(fn, arg);
const list = async () => (await rpc(server, 'command.call', {entity: 'sot', command: 'list'})).result;
const get = async (signal, recompute = false) => (await rpc(server, 'signal.get', {signal, recompute})).value;

before(async () => {
  fs.mkdirSync(artifacts, {recursive: true});
  server = await startSot(DEPLOYMENT);
  browser = await launch();
  page = await browser.newPage({viewport: {width: 1280, height: 800}});
  errors = watchErrors(page);
  await page.goto(`${server.url}#token=${server.token}`);
  await page.waitForSelector('#connection[data-state=connected]');
  await page.waitForSelector('#auth[data-state=authenticated]');
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});

test('the graph shows every entity, and the inspector calls a command', async () => {
  const entities = (await rpc(server, 'entity.list')).map((e) => e.name).sort();
  await page.waitForFunction((n) => document.querySelectorAll('.graph-canvas .node').length === n, entities.length);
  const drawn = await page.$$eval('.graph-canvas .node', (nodes) => nodes.map((n) => n.dataset.name).sort());
  assert.deepEqual(drawn, entities);
  const plugs = (await rpc(server, 'graph.get')).edges.length;
  assert.equal(await page.locator('.graph-canvas path.edge').count() >= plugs, true, 'every plug is drawn');
  await page.fill('.toolbar input[type=search]', 'FeatureCom');
  assert.deepEqual(await page.$$eval('.graph-canvas .node.hit', (n) => n.map((x) => x.dataset.name)), ['com_feature']);
  await page.press('.toolbar input[type=search]', 'Enter');
  await page.waitForSelector('.inspector[data-entity=com_feature] tr[data-signal=error]');
  await page.waitForFunction(() => /\d/.test(document.querySelector('.inspector tr[data-signal=error] td.value').textContent));
  await page.fill('.toolbar input[type=search]', '');
  await page.click('.graph-canvas .node[data-name=sot]');
  const form = page.locator('.inspector[data-entity=sot] .command[data-command=list]');
  await form.locator('button[type=submit]').click();
  await until('list() shown', async () => /left_foot/.test(await form.locator('.result').textContent()));
  assert.deepEqual(JSON.parse(await form.locator('.result').textContent()), await list());
  const push = page.locator('.inspector .command[data-command=push]');
  await push.locator('input').fill('nobody');
  await push.locator('button[type=submit]').click();
  await until('the refusal shown', async () => /nobody/.test(await push.locator('.result.error').textContent()));
  await shot('graph.png');
});

test('a plot receives data at the stream rate', async () => {
  for (const [i, series] of ['right_hand.errorNorm', 'dynamic.com[0]'].entries()) {
    await page.fill('#panel-plots input[type=text]', series);
    await page.press('#panel-plots input[type=text]', 'Enter');
    await page.waitForFunction((n) => document.querySelectorAll('#panel-plots .chip').length === n, i + 1);
  }
  await page.fill('#panel-plots input[type=text]', 'dynamic.nothing');
  await page.press('#panel-plots input[type=text]', 'Enter');
  assert.match(await page.locator('#panel-plots .toolbar .error').textContent(), /no signal dynamic.nothing/);
  await page.fill('#panel-plots input[type=text]', 'dynamic.com');
  await page.press('#panel-plots input[type=text]', 'Enter');
  assert.match(await page.locator('#panel-plots .toolbar .error').textContent(), /dynamic.com is a vector: name one element, as dynamic.com\[0\]/);
  await page.fill('#panel-plots input[type=text]', 'dynamic.com[7]');
  await page.press('#panel-plots input[type=text]', 'Enter');
  await until('the out-of-range refusal', async () => /dynamic.com\[7\] is outside dynamic.com \(3 elements\)/.test(await page.locator('#panel-plots .toolbar .error').textContent()));
  await until('200 samples', () => dashboard(() => window.sotDashboard.panels.plots.series[0].length >= 200));
  const stats = await dashboard(() => window.sotDashboard.panels.plots.series.map((s) => {
    const t = s.times();
    const y = s.values();
    return {n: t.length, span: t.at(-1) - t[0], finite: y.every(Number.isFinite), distinct: new Set(y).size};
  }));
  for (const s of stats) {
    assert.ok(s.finite);
    assert.ok(s.distinct > 10, `the values change (${s.distinct} distinct)`);
    assert.ok((s.n - 1) / s.span >= 50, `${s.n} samples in ${s.span} s of stream time`);
  }
  const csv = await dashboard(() => window.sotDashboard.panels.plots.csv());
  const lines = csv.trim().split('\n');
  assert.equal(lines[0], 'time,right_hand.errorNorm,dynamic.com[0]');
  assert.ok(lines.length > 100);
  const com = lines.slice(1).map((l) => Number(l.split(',')[2]));
  assert.ok(com.every((x) => Math.abs(x - 0.022) < 0.05), 'the CoM x stays near its reference');
  await shot('plots.png');
});

test('a gain changed in the tuning panel changes on the server and sets the decay rate', async () => {
  await page.click('#tabs button[data-tab=tuning]');
  await page.fill('#panel-tuning input[type=search]', 'com.controlGain');
  const field = page.locator('input[aria-label="com.controlGain"]');
  await field.fill('4');
  await field.press('Enter');
  const status = page.locator('.tune-row[data-signal="com.controlGain"] .status');
  await until('the confirmation', async () => /applied at tick \d+/.test(await status.textContent()));
  assert.equal(await get('com.controlGain'), 4);
  await field.fill('-2');
  await field.press('Enter');
  await until('a negative gain refused', async () => /controlGain must be >= 0/.test(await status.textContent()));
  assert.equal(await get('com.controlGain'), 4);

  await page.click('#tabs button[data-tab=runtime]');
  await page.click('#panel-runtime button:has-text("Pause")');
  await until('paused', async () => (await rpc(server, 'runtime.info')).state === 'paused');
  const {period} = await rpc(server, 'runtime.info');
  const com = await get('dynamic.com', true);
  const reference = await get('com_feature.reference');
  await rpc(server, 'signal.set', {signal: 'com_feature.reference', value: [com[0] + 0.01, com[1] - 0.005, reference[2]]});
  const norms = [];
  for (let k = 0; k <= 20; k++) {
    norms.push(await get('com.errorNorm', true));
    await rpc(server, 'runtime.step', {ticks: 1});
  }
  assert.ok(Math.abs(norms[0] - Math.hypot(0.01, 0.005)) < 1e-4, `first error ${norms[0]}`);
  // J qdot = -gain e over one period: e shrinks by (1 - gain period) per tick.
  const rate = (1 - (norms[20] / norms[0]) ** (1 / 20)) / period;
  assert.ok(Math.abs(rate - 4) < 0.1, `decay rate ${rate} 1/s for a gain of 4`);
  await rpc(server, 'signal.set', {signal: 'com_feature.reference', value: reference});

  await page.click('#tabs button[data-tab=tuning]');
  await page.fill('#panel-tuning input[type=search]', 'com_feature.selec');
  const selec = page.locator('input[aria-label="com_feature.selec"]');
  await selec.fill('1x0');
  await selec.press('Enter');
  const refused = page.locator('.tune-row[data-signal="com_feature.selec"] .status.error');
  await until('the refusal', async () => (await refused.count()) === 1 && (await refused.textContent()).length > 0);
  assert.equal(await get('com_feature.selec'), '110');
  assert.equal(await selec.inputValue(), '110', 'the field is put back');
  await shot('tuning.png');
  await page.click('#tabs button[data-tab=runtime]');
  await until('the refusal in the log', async () => (await page.locator('.log [data-level=refused]').count()) > 0);
  await page.click('#panel-runtime button:has-text("Resume")');
  await until('running', async () => (await rpc(server, 'runtime.info')).state === 'running');
  await page.waitForFunction(() => !/—/.test(document.querySelector('[data-stat=p99] .value').textContent));
  await shot('runtime.png');
});

test('the task stack reorders, removes and pushes tasks', async () => {
  await page.click('#tabs button[data-tab=stack]');
  const initial = await list();
  await page.waitForSelector('#panel-stack tr[data-task=gaze]');
  // Error norm, residual and rank of a level, live.
  for (const column of [3, 4, 5]) {
    await page.waitForFunction((c) => /\d/.test(document.querySelector(`#panel-stack tr[data-task=right_hand] td:nth-child(${c})`).textContent), column);
  }
  assert.equal(await page.textContent('#panel-stack tr[data-task=com] td:nth-child(5)'), '2', 'the CoM task (x, y) has rank 2');
  await page.click('#panel-stack tr[data-task=gaze] button[data-action=down]');
  const swapped = initial.slice();
  const g = swapped.indexOf('gaze');
  [swapped[g], swapped[g + 1]] = [swapped[g + 1], swapped[g]];
  await until('gaze moved down', async () => JSON.stringify(await list()) === JSON.stringify(swapped));
  await page.waitForSelector(`#panel-stack[data-stack="${swapped.join(',')}"]`);
  await page.click('#panel-stack tr[data-task=gaze] button[data-action=up]');
  await until('gaze moved back', async () => JSON.stringify(await list()) === JSON.stringify(initial));
  await page.click('#panel-stack tr[data-task=gaze] button[data-action=remove]');
  await until('gaze removed', async () => !(await list()).includes('gaze'));
  await page.waitForSelector('#panel-stack select[aria-label="task to push"] option[value=gaze]', {state: 'attached'});
  await page.selectOption('#panel-stack select[aria-label="task to push"]', 'gaze');
  await page.click('#panel-stack button:has-text("Push")');
  await until('gaze pushed last', async () => (await list()).at(-1) === 'gaze');
  await page.click('#panel-stack tr[data-task=gaze] button[data-action=up]');
  await until('the stack as it was', async () => JSON.stringify(await list()) === JSON.stringify(initial));
  await shot('stack.png');
});

test('the 3D view draws the robot and it moves', async () => {
  await until('the robot', () => dashboard(() => window.sotDashboard.panels.view3d.robot !== null));
  const canvas = page.locator('#panel-view3d canvas');
  const first = await dashboard(() => window.sotDashboard.panels.view3d.snapshot());
  assert.ok(first.nonBackground > 0.02, `${(first.nonBackground * 100).toFixed(1)} % of the canvas is drawn`);
  const a = await canvas.screenshot({path: path.join(artifacts, 'view3d-1.png')});
  const tick = Number(await page.getAttribute('#panel-view3d', 'data-tick'));
  await until('new ticks in the view', async () => Number(await page.getAttribute('#panel-view3d', 'data-tick')) > tick + 100);
  const second = await dashboard(() => window.sotDashboard.panels.view3d.snapshot());
  const b = await canvas.screenshot({path: path.join(artifacts, 'view3d-2.png')});
  assert.notEqual(second.hash, first.hash, 'the picture changed');
  assert.ok(!a.equals(b), 'the two screenshots differ');
  await shot('dashboard.png');
  assert.deepEqual(errors, [], 'no console errors');
});

test('the page follows graph changes made by another client, as the server announces them', async () => {
  const catalog = (fn, arg) => dashboard(fn, arg);
  const nodes = await page.locator('.graph-canvas .node').count();
  await rpc(server, 'entity.create', {name: 'extra_gain', type: 'GainAdaptive'});
  const {version} = await rpc(server, 'graph.get');
  await until('the catalog at the server\'s version', () => dashboard((v) => window.sotDashboard.catalog.graph.version >= v, version));
  await page.waitForSelector('.graph-canvas .node[data-name=extra_gain]', {state: 'attached', timeout: 20000});
  await rpc(server, 'entity.delete', {name: 'extra_gain'});
  await page.waitForFunction((n) => document.querySelectorAll('.graph-canvas .node').length === n, nodes, {timeout: 20000});
  // A new op-point adds an output and no plug: only the graph's version tells the change.
  const hasProbe = () => catalog(() => {
    const d = window.sotDashboard.catalog.describe('dynamic');
    const s = d && d.signals.find((x) => x.name === 'probe');
    return s ? s.roles : null;
  });
  assert.equal(await hasProbe(), null);
  await rpc(server, 'command.call', {entity: 'dynamic', command: 'createOpPoint', args: ['probe', 'waist']});
  await until('the new op-point in the catalog', hasProbe, 20000, 50);
  assert.deepEqual(await hasProbe(), ['pose'], 'declared a pose by its entity');
});

test('without the token the dashboard reads everything and the server refuses its writes', async () => {
  const context = await browser.newContext({viewport: {width: 1280, height: 800}});
  const viewer = await context.newPage();
  const viewerErrors = watchErrors(viewer);
  await viewer.goto(server.url);
  await viewer.waitForSelector('#connection[data-state=connected]');
  assert.equal(await viewer.getAttribute('#auth', 'data-state'), 'read-only');
  const entities = (await rpc(server, 'entity.list')).length;
  await viewer.waitForFunction((n) => document.querySelectorAll('.graph-canvas .node').length === n, entities);
  await viewer.click('#tabs button[data-tab=stack]');
  await viewer.waitForSelector(`#panel-stack[data-stack="${(await list()).join(',')}"]`);
  assert.equal(await viewer.locator('#panel-stack tr[data-task=gaze] button[data-action=down]').isDisabled(), true);
  await viewer.click('#tabs button[data-tab=tuning]');
  await viewer.fill('#panel-tuning input[type=search]', 'com.controlGain');
  const before = await get('com.controlGain');
  const field = viewer.locator('input[aria-label="com.controlGain"]');
  await field.fill(String(before + 1));
  await field.press('Enter');
  const refused = viewer.locator('.tune-row[data-signal="com.controlGain"] .status.error');
  await until('the refusal', async () => /needs the token/.test(await refused.textContent().catch(() => '')));
  assert.equal(await get('com.controlGain'), before);
  // The robot's model comes through read-only commands: the 3D view needs no token.
  await until('the robot without the token', () => viewer.evaluate(() => window.sotDashboard.panels.view3d.robot !== null));
  await viewer.waitForFunction(() => Number(document.querySelector('#panel-view3d').dataset.tick) > 0);
  const picture = await viewer.evaluate(() => window.sotDashboard.panels.view3d.snapshot());
  assert.ok(picture.nonBackground > 0.02, `${(picture.nonBackground * 100).toFixed(1)} % of the canvas is drawn`);
  assert.match(await viewer.textContent('#panel-view3d .overlay'), /q from device\.state/);
  await viewer.screenshot({path: path.join(artifacts, 'read-only.png')});
  await context.close();
  assert.deepEqual(viewerErrors, []);
});

test('the dashboard reconnects by itself after a server restart', async () => {
  const port = server.port;
  await server.stop();
  await page.waitForSelector('#connection[data-state=disconnected]');
  server = await startSot(DEPLOYMENT, {port});
  await page.waitForSelector('#connection[data-state=connected]', {timeout: 20000});
  await page.waitForSelector('#auth[data-state=authenticated]');
  const before = Number(await page.getAttribute('#panel-view3d', 'data-tick'));
  await until('the view streams again', async () => Number(await page.getAttribute('#panel-view3d', 'data-tick')) !== before);
  await sleep(500);
  const unexpected = errors.filter((e) => !/ERR_CONNECTION_REFUSED|WebSocket connection to .* failed/.test(e));
  assert.deepEqual(unexpected, [], 'no console errors but the refused connections while the server was down');
});
