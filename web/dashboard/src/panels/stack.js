// The task stack panel: a solver's levels in priority order with each task's error norm and the
// solver's per-level reports live; up, down and remove per task, and push of a task not in the
// stack. What a solver is, and what it reports, comes from the metadata entities declare.

import {el, errorText} from './dom.js';
import {formatNumber} from '../lib/values.js';
import {errorNormSignal, pushCandidates, solverView, stackRows, statusWords} from '../lib/stack_model.js';

const RATE_HZ = 10;

export function createStackPanel(root, ctx) {
  const sotSelect = el('select', {'aria-label': 'solver entity'});
  const candidates = el('select', {'aria-label': 'task to push'});
  const push = el('button', {type: 'button', text: 'Push'});
  const message = el('span', {class: 'muted'});
  const status = el('div', {class: 'muted', style: 'padding: 4px 8px'});
  const head = el('tr');
  const body = el('tbody');
  const table = el('table', {}, el('thead', {}, head), body);
  root.append(el('div', {class: 'column'},
      el('div', {class: 'toolbar'}, el('strong', {text: 'Solver'}), sotSelect, candidates, push, message), status, table));
  let view = null;
  let list = [];
  let reports = [];
  let norms = {};
  let subscription = null;
  let drawn = '';

  const sot = () => sotSelect.value;
  const writable = () => ctx.client.authenticated;

  async function load() {
    const solvers = ctx.catalog.withRole('solver').map((d) => d.name);
    const before = sot();
    sotSelect.replaceChildren(...solvers.map((n) => el('option', {value: n, text: n, selected: n === before})));
    if (solvers.length === 0) {
      if (subscription) subscription.close();
      subscription = null;
      view = null;
      list = [];
      drawn = '';
      status.textContent = 'The graph has no solver (no entity with the role "solver").';
      head.replaceChildren();
      body.replaceChildren();
      candidates.replaceChildren();
      return;
    }
    await refreshList();
  }

  function drawHead() {
    const labels = ['level', 'task', 'error norm', ...view.levelReports.map((r) => r.label), ''];
    head.replaceChildren(...labels.map((t, i) => el('th', {text: t, class: i === 1 || i === labels.length - 1 ? '' : 'num'})));
  }

  // The list command is read-only: it needs no token where reads need none.
  async function refreshList() {
    const d = ctx.catalog.describe(sot());
    if (!d) return;
    view = solverView(d);
    try {
      if (!view.commands.list) throw new Error(`${view.name} names no list command`);
      list = (await ctx.client.call('command.call', {entity: view.name, command: view.commands.list})).result;
    } catch (error) {
      message.className = 'error';
      message.textContent = errorText(error);
      return;
    }
    if (!writable()) {
      message.className = 'muted';
      message.textContent = 'read-only: the buttons need the token';
    } else if (message.textContent.startsWith('read-only')) {
      message.textContent = '';
    }
    drawn = '';
    drawHead();
    root.dataset.stack = list.join(',');
    fillCandidates();
    resubscribe();
    render();
  }

  function fillCandidates() {
    const names = pushCandidates(ctx.catalog.descriptions, list, view.accepts).filter((n) => n !== sot());
    candidates.replaceChildren(...names.map((n) => el('option', {value: n, text: n})));
    if (names.length === 0) candidates.append(el('option', {value: '', text: '(every task is in the stack)', disabled: true, selected: true}));
    push.disabled = names.length === 0 || !writable() || !view.commands.push;
  }

  function resubscribe() {
    if (subscription) subscription.close();
    const s = view.name;
    const path = (signal) => `${s}.${signal}`;
    const signals = [...view.levelReports, ...view.reports].map((r) => path(r.signal));
    if (view.status) signals.push(path(view.status.signal));
    const normOf = {};
    for (const task of list) {
      const signal = errorNormSignal(ctx.catalog.describe(task));
      if (signal) normOf[task] = `${task}.${signal}`;
    }
    signals.push(...Object.values(normOf));
    if (signals.length === 0) return;
    subscription = ctx.client.subscribe(signals, RATE_HZ, (u) => {
      reports = view.levelReports.map((r) => u.values[path(r.signal)]);
      norms = {};
      for (const task of list) norms[task] = normOf[task] ? u.values[normOf[task]] ?? null : null;
      const parts = [];
      if (view.status) parts.push(statusWords(u.values[path(view.status.signal)] ?? 0, view.status.properties));
      for (const r of view.reports) parts.push(`${r.label}: ${u.values[path(r.signal)] ?? '—'}`);
      status.textContent = `tick ${u.tick}: ${parts.join('; ')}`;
      render();
    });
  }

  // Rows are rebuilt only when the stack changes; live values update their cells in place, so
  // that a button is never replaced under the pointer.
  function render() {
    const rows = stackRows(list, reports, norms);
    const key = list.join(',');
    if (key !== drawn) {
      drawn = key;
      body.replaceChildren(...rows.map((r, i) => rowFor(r, i, rows.length)));
    }
    rows.forEach((r, i) => {
      const cells = body.children[i].children;
      cells[2].textContent = r.errorNorm === null ? '—' : formatNumber(r.errorNorm);
      r.reports.forEach((value, k) => {
        cells[3 + k].textContent = value === null ? '—' : formatNumber(value);
      });
    });
  }

  function rowFor(r, i, count) {
    const button = (text, use, disabled) => {
      const command = view.commands[use];
      return command ? el('button', {type: 'button', text, title: `${command}: ${r.name}`, 'data-action': use,
        disabled: disabled || !writable(), onclick: () => call(command, r.name)}) : null;
    };
    const buttons = [button('↑', 'up', i === 0), button('↓', 'down', i === count - 1), button('remove', 'remove', false)];
    return el('tr', {'data-task': r.name}, el('td', {class: 'num', text: r.level}), el('td', {text: r.name}),
        el('td', {class: 'num'}), ...view.levelReports.map(() => el('td', {class: 'num'})),
        el('td', {}, ...buttons.filter(Boolean)));
  }

  async function call(command, task) {
    try {
      await ctx.client.call('command.call', {entity: view.name, command, args: [task]});
      message.className = 'ok';
      message.textContent = `${command}(${task}) done`;
    } catch (error) {
      message.className = 'error';
      message.textContent = errorText(error);
    }
    await refreshList();
  }

  push.addEventListener('click', () => {
    if (candidates.value && view.commands.push) call(view.commands.push, candidates.value);
  });
  sotSelect.addEventListener('change', refreshList);
  ctx.catalog.addEventListener('change', () => load().catch((error) => ctx.log.add('error', `stack: ${error.message}`)));
  ctx.client.addEventListener('auth', () => {
    if (sot()) refreshList();
  });
  return {refresh: refreshList, get list() { return list; }};
}
