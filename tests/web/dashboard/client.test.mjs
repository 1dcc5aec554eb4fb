// The protocol client against a real `sot run` of the pendulum: calls, batches, errors, the
// in-flight limit, subscriptions, authentication, and reconnection after a server restart.

import test from 'node:test';
import assert from 'node:assert/strict';
import {requireDashboard, startSot, until} from './harness.mjs';
import {SotClient, RpcError, TransportError} from '../../../web/dashboard/src/client.js';

const {WebSocket} = requireDashboard('ws');

function clientFor(server, token = server.token) {
  return new SotClient({url: `ws://127.0.0.1:${server.port}/api`, token, WebSocket, minDelayMs: 50, maxDelayMs: 200});
}

// A pendulum server and a client connected to it, both stopped when the test ends.
async function connected(t) {
  const server = await startSot('deploy/pendulum.json');
  t.after(() => server.stop());
  const client = clientFor(server);
  client.connect();
  t.after(() => client.close());
  await opened(client);
  return {server, client};
}

function opened(client) {
  return new Promise((resolve) => client.addEventListener('open', (e) => resolve(e.detail), {once: true}));
}

test('calls, batches, errors and the in-flight limit', async (t) => {
  const server = await startSot('deploy/pendulum.json');
  t.after(() => server.stop());
  const client = clientFor(server);
  const failures = [];
  client.addEventListener('failure', (e) => failures.push(e.detail.error));
  const ready = opened(client);
  await assert.rejects(client.call('runtime.info'), TransportError, 'a call before the connection fails at once');
  client.connect();
  assert.deepEqual(await ready, {authenticated: true});
  t.after(() => client.close());

  const info = await client.call('runtime.info');
  assert.equal(info.deployment, 'pendulum');
  await assert.rejects(client.call('signal.get', {signal: 'robot.ghost'}), (error) => {
    assert.ok(error instanceof RpcError);
    assert.equal(error.code, -32002);
    assert.match(error.message, /^signal\.get: .*ghost/);
    return true;
  });
  assert.equal(failures.length, 1, 'the refusal reached the log');

  const names = (await client.call('entity.list')).map((e) => e.name);
  const replies = await client.batch([...names.map((name) => ({method: 'entity.describe', params: {name}})),
    {method: 'entity.describe', params: {name: 'nobody'}}, {method: 'runtime.info'}]);
  assert.deepEqual(replies.slice(0, names.length).map((r) => r.result.name), names);
  assert.equal(replies[names.length].error.code, -32002);
  assert.equal(replies[names.length + 1].result.deployment, 'pendulum');

  const many = await Promise.all(Array.from({length: 40}, (_, i) => client.call('signal.get', {signal: 'robot.state'}).then(() => i)));
  assert.equal(many.length, 40, '40 calls at once, more than the server takes in flight, all answered');
});

test('subscriptions stream new ticks and stop when closed', async (t) => {
  const {client} = await connected(t);
  const ticks = [];
  const sub = client.subscribe(['robot.state', 'controller.force'], 50, (u) => {
    assert.equal(u.values['robot.state'].length, 4);
    assert.equal(typeof u.values['controller.force'], 'number');
    ticks.push(u.tick);
  });
  await until('10 updates', () => ticks.length >= 10);
  for (let i = 1; i < ticks.length; i++) assert.ok(ticks[i] > ticks[i - 1], 'ticks grow');
  sub.close();
  await new Promise((resolve) => setTimeout(resolve, 300));
  const count = ticks.length;
  await new Promise((resolve) => setTimeout(resolve, 300));
  assert.equal(ticks.length, count, 'no update after close');
});

test('a wrong token leaves the connection read-only', async (t) => {
  const server = await startSot('deploy/pendulum.json');
  t.after(() => server.stop());
  const client = clientFor(server, 'not-the-token');
  const ready = opened(client);
  client.connect();
  t.after(() => client.close());
  assert.deepEqual(await ready, {authenticated: false});
  assert.ok((await client.call('runtime.info')).tick >= 0, 'reads work on loopback');
  await assert.rejects(client.call('runtime.pause'), (error) => error.code === -32001);
  const authenticated = new Promise((resolve) => client.addEventListener('auth', (e) => resolve(e.detail), {once: true}));
  client.setToken(server.token);
  assert.deepEqual(await authenticated, {authenticated: true});
  await client.call('runtime.pause');
});

test('the client reconnects after a server restart and re-creates its subscriptions', async (t) => {
  let server = await startSot('deploy/pendulum.json');
  const port = server.port;
  t.after(() => server.stop());
  const client = clientFor(server);
  client.connect();
  t.after(() => client.close());
  await opened(client);
  const updates = [];
  client.subscribe(['robot.state'], 50, (u) => updates.push(u));
  await until('updates before the restart', () => updates.length >= 3);
  const closed = new Promise((resolve) => client.addEventListener('close', resolve, {once: true}));
  await server.stop();
  await closed;
  assert.equal(client.connected, false);
  const reopened = opened(client);
  server = await startSot('deploy/pendulum.json', {port});
  assert.deepEqual(await reopened, {authenticated: true});
  const before = updates.length;
  await until('updates after the restart', () => updates.length >= before + 3);
  assert.equal((await client.call('runtime.info')).deployment, 'pendulum');
});

test('graph.changed reaches every client, and a read-only command needs no token', async (t) => {
  const {server, client} = await connected(t);
  const reader = clientFor(server, '');
  const ready = opened(reader);
  reader.connect();
  t.after(() => reader.close());
  assert.deepEqual(await ready, {authenticated: false});
  const versions = [];
  reader.addEventListener('graph-changed', (e) => versions.push(e.detail.version));
  const start = (await reader.call('graph.get')).version;
  await client.call('signal.unplug', {signal: 'robot.force'});
  await until('one graph.changed', () => versions.length >= 1);
  assert.deepEqual(versions, [start + 1]);
  await client.call('signal.plug', {from: 'controller.force', to: 'robot.force'});
  await until('a second one', () => versions.length >= 2);
  assert.deepEqual(versions, [start + 1, start + 2]);

  assert.equal((await reader.call('command.call', {entity: 'robot', command: 'getCartMass'})).result, 1);
  await assert.rejects(reader.call('command.call', {entity: 'robot', command: 'setCartMass', args: [2]}),
      (error) => error.code === -32001 && /robot\.setCartMass/.test(error.message));
  const commands = (await reader.call('entity.describe', {name: 'robot'})).commands;
  assert.equal(commands.find((c) => c.name === 'getCartMass').read_only, true);
  assert.equal(commands.find((c) => c.name === 'setCartMass').read_only, false);
  assert.equal(versions.length, 2, 'reads and refused writes change no graph');
});
