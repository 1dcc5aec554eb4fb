// The tuning panel: every constant input of the graph (gains among them) as number fields and
// sliders; a change is sent with signal.set and confirmed with the tick it took effect, or
// refused with the server's message and the field put back.

import {el, errorText} from './dom.js';
import {isNonNegative, sliderRange, schemaFor} from '../lib/ranges.js';

const TUNABLE = new Set(['double', 'int', 'bool', 'string', 'vector', 'homogeneous']);
const GAIN = /gain|damping/i;

export function createTuningPanel(root, ctx) {
  const filter = el('input', {type: 'search', placeholder: 'filter: entity or signal', 'aria-label': 'filter'});
  const gainsOnly = el('input', {type: 'checkbox', id: 'gains-only'});
  const reload = el('button', {type: 'button', text: 'Reload values'});
  const summary = el('span', {class: 'muted'});
  const list = el('div', {class: 'tuning-list'});
  root.append(el('div', {class: 'column'},
      el('div', {class: 'toolbar'}, filter, gainsOnly, el('label', {for: 'gains-only', text: 'gains only'}), reload, summary),
      list));
  let rows = [];

  function tunables() {
    return ctx.catalog.signals().filter((s) => s.direction === 'in' && s.status === 'constant' && TUNABLE.has(s.type));
  }

  async function build() {
    const signals = tunables();
    const replies = await ctx.client.batch(signals.map((s) => ({method: 'signal.get', params: {signal: s.path}})));
    rows = [];
    list.replaceChildren();
    let entity = null;
    signals.forEach((s, i) => {
      const r = replies[i];
      if (!r.result) return;
      if (s.entity !== entity) {
        entity = s.entity;
        list.append(el('div', {class: 'tune-entity', 'data-entity': entity, text: `${entity} (${ctx.catalog.describe(entity).type})`}));
      }
      list.append(signalEditor(s, r.result.value));
    });
    summary.textContent = `${signals.length} constant inputs`;
    applyFilter();
  }

  function signalEditor(s, value) {
    const schema = schemaFor(ctx.catalog.factory, ctx.catalog.describe(s.entity).type, s.name);
    const state = {signal: s, value, schema};
    if (s.type === 'double' || s.type === 'int') return numberRow(state, s.name, [], s.type === 'int');
    if (s.type === 'bool') return inputRow(state, 'checkbox', 'checked');
    if (s.type === 'string') return inputRow(state, 'text', 'value');
    const group = el('details', {class: 'tune-signal', 'data-signal': s.path, open: value.length <= 6 && s.type === 'vector'});
    group.append(el('summary', {text: `${s.name} (${s.type}${s.type === 'vector' ? ` ${value.length}` : ''})`}));
    const indices = s.type === 'vector' ? value.map((_, i) => [i]) : [[0, 3], [1, 3], [2, 3]];
    const names = s.type === 'vector' ? indices.map(([i]) => `[${i}]`) : ['x', 'y', 'z'];
    indices.forEach((index, k) => group.append(numberRow(state, `${s.name} ${names[k]}`, index, false)));
    rows.push({signal: s, node: group});
    return group;
  }

  function numberRow(state, label, index, integer) {
    const current = () => index.reduce((v, i) => v[i], state.value);
    const range = sliderRange(state.signal.name, current(), state.schema);
    const number = el('input', {type: 'number', step: integer ? 1 : 'any', value: current(), 'aria-label': `${state.signal.path}${index.map((i) => `[${i}]`).join('')}`});
    const slider = el('input', {type: 'range', min: range.min, max: range.max, step: integer ? 1 : range.step, value: current(), tabindex: -1});
    const status = el('span', {class: 'status muted', text: ''});
    const row = el('div', {class: 'tune-row', 'data-signal': state.signal.path, 'data-index': index.join(',')},
        el('span', {text: label, title: state.signal.path}), number, slider, status);
    const send = async (text) => {
      const x = Number(text);
      if (text === '' || !Number.isFinite(x) || (integer && !Number.isInteger(x))) {
        showStatus(status, 'error', `not ${integer ? 'an integer' : 'a number'}`);
        number.value = current();
        return;
      }
      // A negative gain makes a task diverge: refused here (the API still takes it, on purpose).
      if (x < 0 && isNonNegative(state.signal.name, state.schema)) {
        showStatus(status, 'error', `${state.signal.name} must be >= 0, got ${x}`);
        number.value = current();
        return;
      }
      const ok = await write(state, (value) => withElement(value, index, x), status);
      number.value = current();
      slider.value = current();
      if (ok) widen(slider, current());
    };
    number.addEventListener('change', () => send(number.value));
    slider.addEventListener('input', () => {
      number.value = slider.value;
    });
    slider.addEventListener('change', () => send(slider.value));
    if (index.length === 0) rows.push({signal: state.signal, node: row});
    return row;
  }

  // A check box for a bool, a text field for a string: `field` is the input's value property.
  function inputRow(state, type, field) {
    const input = el('input', {type, 'aria-label': state.signal.path});
    input[field] = state.value;
    const status = el('span', {class: 'status muted'});
    input.addEventListener('change', async () => {
      await write(state, input[field], status);
      input[field] = state.value;
    });
    const row = el('div', {class: 'tune-row', 'data-signal': state.signal.path}, el('span', {text: state.signal.name}), input, el('span'), status);
    rows.push({signal: state.signal, node: row});
    return row;
  }

  // Writes of one signal go one after the other, each from the value the previous left, so that
  // quick edits of two elements of a vector both stay.
  function write(state, value, status) {
    const next = (state.queue || Promise.resolve()).then(() => send(state, value, status));
    state.queue = next;
    return next;
  }

  async function send(state, value, status) {
    const full = typeof value === 'function' ? value(state.value) : value;
    try {
      const r = await ctx.client.call('signal.set', {signal: state.signal.path, value: full});
      state.value = full;
      showStatus(status, 'ok', `applied at tick ${r.tick}`);
      return true;
    } catch (error) {
      showStatus(status, 'error', errorText(error));
      return false;
    }
  }

  function applyFilter() {
    const q = filter.value.trim().toLowerCase();
    let shown = 0;
    for (const r of rows) {
      const match = (q === '' || r.signal.path.toLowerCase().includes(q)) && (!gainsOnly.checked || GAIN.test(r.signal.name));
      r.node.hidden = !match;
      if (match) shown++;
    }
    for (const header of list.querySelectorAll('.tune-entity')) {
      const name = header.dataset.entity;
      header.hidden = !rows.some((r) => r.signal.entity === name && !r.node.hidden);
    }
    summary.textContent = `${shown} of ${rows.length} constant inputs`;
  }

  filter.addEventListener('input', applyFilter);
  gainsOnly.addEventListener('change', applyFilter);
  reload.addEventListener('click', () => build().catch((error) => ctx.log.add('error', error.message)));
  ctx.catalog.addEventListener('change', () => build().catch((error) => ctx.log.add('error', `tuning: ${error.message}`)));
  return {build};
}

function withElement(value, index, x) {
  if (index.length === 0) return x;
  const copy = JSON.parse(JSON.stringify(value));
  let v = copy;
  for (let k = 0; k < index.length - 1; k++) v = v[index[k]];
  v[index[index.length - 1]] = x;
  return copy;
}

function widen(slider, x) {
  if (x > Number(slider.max)) slider.max = String(x);
  if (x < Number(slider.min)) slider.min = String(x);
  slider.value = String(x);
}

function showStatus(node, kind, text) {
  node.className = `status ${kind}`;
  node.textContent = text;
  node.title = text;
}
