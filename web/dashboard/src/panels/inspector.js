// The entity inspector of the graph panel: doc, signals with live values and status, and a form
// per command with typed inputs; the result or the server's error shows under the form.

import {el, errorText} from './dom.js';
import {formatValue, parseArgument} from '../lib/values.js';

const LIVE_TYPES = new Set(['double', 'int', 'bool', 'string', 'vector', 'homogeneous']);
const LIVE_RATE_HZ = 10;

export function createInspector(root, ctx, onClose) {
  let subscription = null;
  const cells = new Map();
  root.append(el('p', {class: 'muted', text: 'Click an entity to inspect it.'}));

  function stop() {
    if (subscription) subscription.close();
    subscription = null;
    cells.clear();
  }

  let shows = 0;
  async function show(name) {
    const run = ++shows;
    stop();
    root.replaceChildren();
    if (!name) {
      root.append(el('p', {class: 'muted', text: 'Click an entity to inspect it.'}));
      return;
    }
    let d;
    try {
      d = await ctx.client.call('entity.describe', {name});
    } catch (error) {
      root.append(el('p', {class: 'error', text: errorText(error)}));
      return;
    }
    if (run !== shows) return;
    root.dataset.entity = name;
    root.append(el('button', {type: 'button', class: 'close', text: '×', title: 'close', onclick: onClose}), el('h2', {text: d.name}),
        el('div', {class: 'muted', text: [d.type, ...(d.roles || [])].join(' · ')}),
        el('p', {class: 'doc', text: d.doc || ''}));
    const commands = el('div', {}, el('h3', {text: `Commands (${d.commands.length})`}), ...d.commands.map((c) => commandForm(d.name, c)));
    root.append(el('div', {class: 'columns'}, el('div', {}, el('h3', {text: `Signals (${d.signals.length})`}), signalTable(d)), commands));
    const live = d.signals.filter((s) => LIVE_TYPES.has(s.type)).map((s) => `${d.name}.${s.name}`);
    if (live.length > 0) {
      subscription = ctx.client.subscribe(live.slice(0, 256), LIVE_RATE_HZ, (u) => update(u));
    }
  }

  function signalTable(d) {
    const body = el('tbody');
    for (const s of d.signals) {
      const value = el('td', {class: 'value', text: LIVE_TYPES.has(s.type) ? '…' : ''});
      if (!LIVE_TYPES.has(s.type)) value.append(readButton(`${d.name}.${s.name}`, value));
      cells.set(`${d.name}.${s.name}`, value);
      const never = s.status === 'computed' && s.time === null ? ' (never computed: nothing needs it)' : '';
      const status = s.source ? `${s.status} ← ${s.source}` : `${s.status}${never}`;
      const roles = (s.roles || []).length ? ` · ${s.roles.join(', ')}` : '';
      body.append(el('tr', {'data-signal': s.name},
          el('td', {class: 'sig'}, s.name, el('small', {text: `${s.direction} ${s.type} · ${status}${roles}`})), value));
    }
    return el('table', {}, el('thead', {}, el('tr', {}, el('th', {text: 'signal'}), el('th', {text: 'value'}))), body);
  }

  function readButton(path, cell) {
    return el('button', {type: 'button', text: 'read', onclick: async () => {
      try {
        const r = await ctx.client.call('signal.get', {signal: path});
        cell.textContent = `${formatValue(r.value, 6)} @${r.tick ?? '—'}`;
      } catch (error) {
        cell.textContent = errorText(error);
        cell.className = 'value error';
      }
    }});
  }

  function update(u) {
    for (const [path, value] of Object.entries(u.values)) {
      const cell = cells.get(path);
      if (cell) cell.textContent = formatValue(value, 6);
    }
    root.dataset.tick = String(u.tick);
  }

  function commandForm(entity, c) {
    const inputs = c.args.map((type, i) => el('input', {type: 'text', placeholder: type, 'aria-label': `${c.name} argument ${i + 1} (${type})`, size: 10}));
    const result = el('div', {class: 'result'});
    const form = el('form', {}, el('strong', {text: c.name}), ...inputs,
        el('button', {type: 'submit', text: 'Call'}),
        el('span', {class: 'muted', text: `→ ${c.returns}${c.read_only ? ' · read-only' : ''}`}));
    form.addEventListener('submit', async (e) => {
      e.preventDefault();
      result.className = 'result';
      let args;
      try {
        args = inputs.map((input, i) => parseArgument(input.value, c.args[i]));
      } catch (error) {
        result.className = 'result error';
        result.textContent = error.message;
        return;
      }
      try {
        const r = await ctx.client.call('command.call', {entity, command: c.name, args});
        result.className = 'result ok';
        result.textContent = typeof r.result === 'string' ? r.result : JSON.stringify(r.result, null, 1) ?? 'done';
      } catch (error) {
        result.className = 'result error';
        result.textContent = errorText(error);
      }
    });
    return el('div', {class: 'command', 'data-command': c.name, 'data-read-only': c.read_only ? 'true' : null}, form, el('div', {class: 'muted', text: c.doc}), result);
  }

  return {show};
}
