// Shared by the dashboard's tests: the project's paths, the dashboard's installed packages, a
// real `sot run` on a free loopback port, and HTTP calls to it.

import {spawn} from 'node:child_process';
import {createRequire} from 'node:module';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const root = process.env.SOT_ROOT || path.resolve(here, '../../..');
export const dashboard = path.join(root, 'web/dashboard');
export const sotBin = process.env.SOT_BIN || path.join(root, 'build/bin/sot');
export const artifacts = process.env.SOT_ARTIFACTS || path.join(root, 'build/test-artifacts/dashboard');
export const requireDashboard = createRequire(path.join(dashboard, 'package.json'));
export const src = (file) => path.join(dashboard, 'src', file);

// A deterministic generator (mulberry32) for the tests' random draws.
export function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// Starts `sot run DEPLOYMENT --port PORT --token TOKEN`; resolves once it prints its URL.
export function startSot(deployment, {token = 'test-token', port = 0, args = []} = {}) {
  const proc = spawn(sotBin, ['run', path.join(root, deployment), '--port', String(port), '--token', token, ...args],
      {stdio: ['ignore', 'pipe', 'pipe']});
  let output = '';
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`sot run printed no URL in 60 s:\n${output}`)), 60000);
    const onData = (chunk) => {
      output += chunk;
      const m = /listening: (http:\/\/[^\s]+)/.exec(output);
      if (!m) return;
      clearTimeout(timer);
      proc.stdout.off('data', onData);
      proc.stdout.resume();
      const url = m[1];
      resolve({url, port: Number(new URL(url).port), token, proc, output: () => output,
        stop: () => stopProcess(proc)});
    };
    proc.stdout.setEncoding('utf8');
    proc.stdout.on('data', onData);
    proc.stderr.setEncoding('utf8');
    proc.stderr.on('data', (chunk) => {
      output += chunk;
    });
    proc.on('exit', (code) => reject(new Error(`sot run exited with ${code}:\n${output}`)));
  });
}

function stopProcess(proc) {
  if (proc.exitCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    proc.once('exit', () => resolve());
    proc.kill('SIGINT');
    setTimeout(() => proc.kill('SIGKILL'), 10000).unref();
  });
}

// One JSON-RPC call over HTTP POST /rpc; throws with the server's error.
export async function rpc(server, method, params = {}) {
  const response = await fetch(`${server.url}rpc`, {
    method: 'POST',
    headers: {'Content-Type': 'application/json', Authorization: `Bearer ${server.token}`},
    body: JSON.stringify({jsonrpc: '2.0', method, params, id: 1}),
  });
  const reply = await response.json();
  if (reply.error) throw new Error(`${method}: ${reply.error.message}`);
  return reply.result;
}

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

export async function until(what, predicate, timeoutMs = 20000, everyMs = 100) {
  const end = Date.now() + timeoutMs;
  let last;
  while (Date.now() < end) {
    last = await predicate();
    if (last) return last;
    await sleep(everyMs);
  }
  throw new Error(`timed out waiting for ${what} (last: ${JSON.stringify(last)})`);
}
