// The runtime panel: state, tick, time, compute time per tick, overruns and clients, polled once a
// second; pause, step, resume and reset; a banner while a fault is latched (from the runtime.fault
// notification and the polled stats); the log of errors and refusals.

import {el} from './dom.js';
import {formatNumber} from '../lib/values.js';

export function createRuntimePanel(root, ctx) {
  const stat = (label) => {
    const value = el('div', {class: 'value', text: '—'});
    return [el('div', {class: 'stat'}, el('div', {class: 'label', text: label}), value), value];
  };
  const fields = {};
  const boxes = [];
  for (const [key, label] of [['state', 'state'], ['tick', 'tick'], ['time', 'time (s)'], ['period', 'period (ms)'],
    ['p50', 'compute p50 (µs)'], ['p99', 'compute p99 (µs)'], ['max', 'compute max (µs)'], ['cpu', 'CPU p50 (µs)'],
    ['overruns', 'overruns'], ['skipped', 'skipped'], ['clients', 'clients'], ['dropped', 'updates dropped']]) {
    const [box, value] = stat(label);
    fields[key] = value;
    box.dataset.stat = key;
    boxes.push(box);
  }
  const pause = el('button', {type: 'button', text: 'Pause'});
  const step = el('button', {type: 'button', text: 'Step'});
  const ticks = el('input', {type: 'number', min: 1, max: 10000, value: 1, style: 'width: 6em', 'aria-label': 'ticks per step'});
  const resume = el('button', {type: 'button', text: 'Resume'});
  const reset = el('button', {type: 'button', text: 'Reset', title: 'runtime.reset: every entity back to its initial state (paused only)'});
  const fault = el('div', {class: 'fault-banner', role: 'alert', hidden: true});
  const logView = el('div', {class: 'log', role: 'log'});
  root.append(el('div', {class: 'column'},
      el('div', {class: 'toolbar'}, el('strong', {text: 'Loop'}), pause, step, ticks, el('span', {text: 'ticks'}), resume, reset),
      fault, el('div', {class: 'stats'}, ...boxes), el('div', {class: 'toolbar'}, el('strong', {text: 'Log'}),
          el('button', {type: 'button', text: 'Clear', onclick: () => logView.replaceChildren()})), logView));

  async function poll() {
    if (!ctx.client.connected) return;
    const [info, stats] = await ctx.client.batch([{method: 'runtime.info'}, {method: 'runtime.stats'}]);
    let health = null;
    try {
      health = await (await fetch('/health', {cache: 'no-store'})).json();
    } catch (error) {
      health = null;
    }
    if (info.result) showInfo(info.result);
    if (stats.result) showStats(stats.result);
    fields.clients.textContent = health ? String(health.clients) : '—';
    fields.dropped.textContent = health ? String(health.updates_dropped) : '—';
  }

  function showInfo(info) {
    const state = info.faulted ? 'faulted' : info.state;
    fields.state.textContent = state;
    fields.tick.textContent = String(info.tick);
    fields.time.textContent = info.time.toFixed(3);
    fields.period.textContent = formatNumber(info.period * 1000);
    if (!info.faulted) showFault(null);
    root.dataset.state = state;
    const header = document.getElementById('clock');
    if (header) header.textContent = `${state} · tick ${info.tick} · t = ${info.time.toFixed(2)} s`;
    const deployment = document.getElementById('deployment');
    if (deployment) deployment.textContent = info.deployment;
  }

  // The latched fault ({code, message, entity, signal, tick, text}) or null.
  let shown = '';
  function showFault(f) {
    const where = f && f.entity ? (f.signal ? `${f.entity}.${f.signal}` : f.entity) : '';
    const text = f ? `Fault at tick ${f.tick ?? '—'}${where ? ` in ${where}` : ''}: ${f.message} ` +
      '— the clock goes on, devices hold; fix the cause, then Resume clears it' : '';
    fault.hidden = !f;
    fault.textContent = text;
    fault.dataset.entity = f && f.entity ? f.entity : '';
    fault.dataset.signal = f && f.signal ? f.signal : '';
    if (f && text !== shown) ctx.log.add('error', `fault: ${f.text || f.message}`);
    shown = text;
  }

  function showStats(stats) {
    if (stats.fault !== undefined) showFault(stats.fault);
    fields.p50.textContent = formatNumber(stats.compute_us.p50);
    fields.p99.textContent = formatNumber(stats.compute_us.p99);
    fields.max.textContent = formatNumber(stats.compute_us.max);
    fields.cpu.textContent = formatNumber(stats.cpu_us.p50);
    fields.overruns.textContent = String(stats.overruns);
    fields.skipped.textContent = String(stats.skipped);
  }

  async function act(method, params) {
    try {
      const r = await ctx.client.call(method, params);
      ctx.log.add('info', `${method}${params ? ` ${JSON.stringify(params)}` : ''}: tick ${r && r.tick !== undefined ? r.tick : '—'}`);
    } catch (error) {
      // The client logs every refusal already.
    }
    poll().catch(() => {});
  }

  pause.addEventListener('click', () => act('runtime.pause'));
  resume.addEventListener('click', () => act('runtime.start'));
  step.addEventListener('click', () => act('runtime.step', {ticks: Number(ticks.value)}));
  reset.addEventListener('click', () => act('runtime.reset'));
  ctx.client.addEventListener('runtime.fault', (e) => showFault(e.detail.fault));
  ctx.log.addEventListener('entry', (e) => {
    const entry = e.detail;
    const line = el('div', {class: entry.level === 'info' ? 'muted' : 'error', 'data-level': entry.level,
      text: `${entry.time.toLocaleTimeString()} ${entry.level}: ${entry.text}`});
    logView.append(line);
    while (logView.childElementCount > 500) logView.firstChild.remove();
    logView.scrollTop = logView.scrollHeight;
  });
  setInterval(() => poll().catch(() => {}), 1000);
  ctx.client.addEventListener('open', () => poll().catch(() => {}));
  return {poll};
}
