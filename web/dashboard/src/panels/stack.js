// The task stack panel: a SOT's levels in priority order with each task's error norm, residual,
// rank and active bounds live; up, down and remove per task, and push of a task not in the stack.

import {el, errorText} from './dom.js';
import {formatNumber} from '../lib/values.js';
import {pushCandidates, stackRows, statusWords} from '../lib/stack_model.js';

const RATE_HZ = 10;

export function createStackPanel(root, ctx) {
  const sotSelect = el('select', {'aria-label': 'SOT entity'});
  const candidates = el('select', {'aria-label': 'task to push'});
  const push = el('button', {type: 'button', text: 'Push'});
  const message = el('span', {class: 'muted'});
  const status = el('div', {class: 'muted', style: 'padding: 4px 8px'});
  const body = el('tbody');
  const table = el('table', {}, el('thead', {}, el('tr', {},
      ...['level', 'task', 'error norm', 'residual', 'rank', 'active', ''].map((t, i) =>
          el('th', {text: t, class: [0, 2, 3, 4, 5].includes(i) ? 'num' : ''})))), body);
  root.append(el('div', {class: 'column'},
      el('div', {class: 'toolbar'}, el('strong', {text: 'SOT'}), sotSelect, candidates, push, message), status, table));
  let list = [];
  let reports = {};
  let norms = {};
  let subscription = null;
  let drawn = '';

  const sot = () => sotSelect.value;

  async function load() {
    const sots = ctx.catalog.ofType('SOT').map((d) => d.name);
    const before = sot();
    sotSelect.replaceChildren(...sots.map((n) => el('option', {value: n, text: n, selected: n === before})));
    if (sots.length === 0) {
      if (subscription) subscription.close();
      subscription = null;
      list = [];
      drawn = '';
      status.textContent = 'The graph has no SOT entity.';
      body.replaceChildren();
      candidates.replaceChildren();
      return;
    }
    await refreshList();
  }

  // list() is a command, which needs the token; without it the stack comes from an export (a
  // read), whose SOT params carry the stack as it is.
  async function readList() {
    if (ctx.client.authenticated) {
      return (await ctx.client.call('command.call', {entity: sot(), command: 'list'})).result;
    }
    const exported = await ctx.client.call('deployment.export');
    const entity = (exported.entities || []).find((e) => e.name === sot());
    return (entity && entity.params && entity.params.stack) || [];
  }

  async function refreshList() {
    try {
      list = await readList();
    } catch (error) {
      message.className = 'error';
      message.textContent = errorText(error);
      return;
    }
    if (!ctx.client.authenticated) {
      message.className = 'muted';
      message.textContent = 'read-only: the buttons need the token';
    } else if (message.textContent.startsWith('read-only')) {
      message.textContent = '';
    }
    drawn = '';
    root.dataset.stack = list.join(',');
    fillCandidates();
    resubscribe();
    render();
  }

  function fillCandidates() {
    const names = pushCandidates(ctx.catalog.descriptions, list).filter((n) => n !== sot());
    candidates.replaceChildren(...names.map((n) => el('option', {value: n, text: n})));
    if (names.length === 0) candidates.append(el('option', {value: '', text: '(every task is in the stack)', disabled: true, selected: true}));
    push.disabled = names.length === 0 || !ctx.client.authenticated;
  }

  function resubscribe() {
    if (subscription) subscription.close();
    const s = sot();
    const signals = [`${s}.residuals`, `${s}.ranks`, `${s}.active`, `${s}.status`, `${s}.limitsActive`];
    for (const task of list) {
      const d = ctx.catalog.describe(task);
      if (d && d.signals.some((x) => x.name === 'errorNorm')) signals.push(`${task}.errorNorm`);
    }
    subscription = ctx.client.subscribe(signals, RATE_HZ, (u) => {
      reports = {residuals: u.values[`${s}.residuals`], ranks: u.values[`${s}.ranks`], active: u.values[`${s}.active`]};
      norms = {};
      for (const task of list) norms[task] = u.values[`${task}.errorNorm`] ?? null;
      status.textContent = `tick ${u.tick}: ${statusWords(u.values[`${s}.status`] ?? 0)}; joint-limit rows at a bound: ${u.values[`${s}.limitsActive`] ?? '—'}`;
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
      cells[3].textContent = r.residual === null ? '—' : formatNumber(r.residual);
      cells[4].textContent = r.rank ?? '—';
      cells[5].textContent = r.active ?? '—';
    });
  }

  function rowFor(r, i, count) {
    const readOnly = !ctx.client.authenticated;
    const button = (text, action, disabled) => el('button', {type: 'button', text, title: `${action}: ${r.name}`,
      'data-action': action, disabled: disabled || readOnly, onclick: () => command(action, r.name)});
    return el('tr', {'data-task': r.name}, el('td', {class: 'num', text: r.level}), el('td', {text: r.name}),
        el('td', {class: 'num'}), el('td', {class: 'num'}), el('td', {class: 'num'}), el('td', {class: 'num'}),
        el('td', {}, button('↑', 'up', i === 0), button('↓', 'down', i === count - 1), button('remove', 'remove', false)));
  }

  async function command(name, task) {
    try {
      await ctx.client.call('command.call', {entity: sot(), command: name, args: [task]});
      message.className = 'ok';
      message.textContent = `${name}(${task}) done`;
    } catch (error) {
      message.className = 'error';
      message.textContent = errorText(error);
    }
    await refreshList();
  }

  push.addEventListener('click', () => {
    if (candidates.value) command('push', candidates.value);
  });
  sotSelect.addEventListener('change', refreshList);
  ctx.catalog.addEventListener('change', () => load().catch((error) => ctx.log.add('error', `stack: ${error.message}`)));
  ctx.client.addEventListener('auth', () => {
    if (sot()) refreshList();
  });
  return {refresh: refreshList, get list() { return list; }};
}
