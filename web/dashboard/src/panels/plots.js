// The plots panel: any numeric signal, or an element of a vector or matrix signal, as series on
// one time axis, streamed by one subscription; a time window, pause, clear and CSV export.

import uPlot from 'uplot';
import {el} from './dom.js';
import {Series, align, toCsv} from '../lib/series.js';
import {NUMERIC_TYPES, formatNumber, parseSeriesPath, pick, seriesLabel} from '../lib/values.js';

const COLOURS = ['#1f6feb', '#cf222e', '#1a7f37', '#9a6700', '#8250df', '#bf3989', '#0a7ea4', '#57606a'];
const RATE_HZ = 100;
// Indices that reach a number in a value of each type.
const DEPTH = {double: 0, int: 0, bool: 0, vector: 1, matrix: 2, homogeneous: 2};

export function createPlotsPanel(root, ctx) {
  const input = el('input', {type: 'text', list: 'plot-signals', placeholder: 'entity.signal or entity.signal[i]', 'aria-label': 'series to add'});
  const options = el('datalist', {id: 'plot-signals'});
  const add = el('button', {type: 'submit', text: 'Add'});
  const windowSelect = el('select', {'aria-label': 'time window'},
      ...[5, 10, 30, 60].map((s) => el('option', {value: s, text: `${s} s`, selected: s === 10})));
  const pause = el('button', {type: 'button', text: 'Pause'});
  const clear = el('button', {type: 'button', text: 'Clear'});
  const csv = el('button', {type: 'button', text: 'CSV'});
  const message = el('span', {class: 'muted'});
  const legend = el('div', {class: 'legend-list'});
  const area = el('div', {class: 'plot-area'});
  const hint = el('div', {class: 'plot-hint', text: 'Type a signal, as right_hand.errorNorm or dynamic.com[2], and press Enter.'});
  const form = el('form', {class: 'toolbar'}, el('strong', {text: 'Plots'}), input, options, add, windowSelect, pause, clear, csv, message);
  root.append(el('div', {class: 'column'}, form, legend, area));

  const series = [];
  let subscription = null;
  let paused = false;
  let plot = null;
  let dirty = false;

  function windowSeconds() {
    return Number(windowSelect.value);
  }

  function makePlot() {
    if (plot) plot.destroy();
    const opts = {
      width: Math.max(200, area.clientWidth),
      height: Math.max(120, area.clientHeight - 4),
      scales: {x: {time: false}},
      axes: [{label: 'time (s)'}, {size: 70, values: (u, ticks) => ticks.map(formatNumber)}],
      legend: {show: false},
      cursor: {drag: {x: false, y: false}},
      series: [{label: 'time'}, ...series.map((s, i) => ({label: s.label, stroke: COLOURS[i % COLOURS.length], width: 1.5, spanGaps: true}))],
    };
    plot = new uPlot(opts, align(series), area);
  }

  function resubscribe() {
    if (subscription) subscription.close();
    subscription = null;
    const signals = [...new Set(series.map((s) => s.signal))];
    if (signals.length > 0) subscription = ctx.client.subscribe(signals, RATE_HZ, onUpdate);
  }

  function onUpdate(u) {
    if (paused) return;
    for (const s of series) {
      const y = pick(u.values[s.signal], s.index);
      if (s.push(u.tick, u.time, y)) s.trim(windowSeconds());
    }
    root.dataset.samples = String(series.reduce((n, s) => n + s.received, 0));
    dirty = true;
  }

  function frame() {
    if (dirty && plot && !paused) {
      plot.setData(align(series));
      dirty = false;
    }
    requestAnimationFrame(frame);
  }

  async function addSeries(text) {
    const {signal, index} = parseSeriesPath(text);
    const known = ctx.catalog.signals().find((s) => s.path === signal);
    if (!known) throw new Error(`no signal ${signal} in the running graph`);
    if (!NUMERIC_TYPES.has(known.type)) throw new Error(`${signal} is a ${known.type}, not a number`);
    const depth = DEPTH[known.type];
    if (index.length !== depth) {
      const example = depth === 0 ? signal : `${signal}${depth === 1 ? '[0]' : '[0][3]'}`;
      throw new Error(`${signal} is a ${known.type}: name ${depth === 0 ? 'it without an index' : depth === 1 ? 'one element' : 'one [row][column] element'}, as ${example}`);
    }
    const label = seriesLabel(signal, index);
    if (series.some((s) => s.label === label)) throw new Error(`${label} is plotted already`);
    const {value} = await ctx.client.call('signal.get', {signal});
    if (value !== null && pick(value, index) === null) {
      throw new Error(`${label} is outside ${signal} (${shapeOf(value)})`);
    }
    const s = Object.assign(new Series(label), {signal, index});
    series.push(s);
    drawLegend();
    makePlot();
    resubscribe();
    hint.hidden = true;
    warnIfNotComputed(signal).catch(() => {});
  }

  // A subscription copies values and computes nothing: an output that the schedule does not
  // need keeps its old value. Say so rather than plot a flat line.
  async function warnIfNotComputed(path) {
    const dot = path.indexOf('.');
    const [d, info] = await ctx.client.batch([
      {method: 'entity.describe', params: {name: path.slice(0, dot)}}, {method: 'runtime.info'}]);
    if (!d.result || !info.result || info.result.state !== 'running') return;
    const s = d.result.signals.find((x) => x.name === path.slice(dot + 1));
    if (!s || s.status !== 'computed' || (s.time !== null && s.time >= info.result.tick - 2)) return;
    showMessage('error', `${path} is not computed each tick (${s.time === null ? 'never computed' : `last at tick ${s.time}`}): ` +
        'list it in the deployment\'s "evaluate" to stream it');
  }

  function removeSeries(s) {
    series.splice(series.indexOf(s), 1);
    hint.hidden = series.length > 0;
    drawLegend();
    makePlot();
    resubscribe();
  }

  function drawLegend() {
    legend.replaceChildren(...series.map((s, i) => el('span', {class: 'chip', style: `color:${COLOURS[i % COLOURS.length]}`},
        s.label, el('button', {type: 'button', title: `remove ${s.label}`, text: '×', onclick: () => removeSeries(s)}))));
  }

  function fillOptions() {
    const items = [];
    for (const s of ctx.catalog.signals()) {
      if (!NUMERIC_TYPES.has(s.type) || s.type === 'matrix') continue;
      const suffix = {vector: '[0]', homogeneous: '[0][3]'}[s.type] || '';
      items.push(el('option', {value: `${s.path}${suffix}`}));
    }
    options.replaceChildren(...items);
  }

  // addSeries waits for the server: what the user typed meanwhile stays, and only the newest
  // submission speaks in the message.
  let submissions = 0;
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    const text = input.value;
    const run = ++submissions;
    try {
      await addSeries(text);
      if (input.value === text) input.value = '';
      if (run === submissions) showMessage('muted', '');
    } catch (error) {
      if (run === submissions) showMessage('error', error.message);
    }
  });

  function showMessage(kind, text) {
    message.className = kind;
    message.textContent = text;
  }

  pause.addEventListener('click', () => {
    paused = !paused;
    pause.textContent = paused ? 'Resume' : 'Pause';
  });
  clear.addEventListener('click', () => {
    for (const s of series) s.clear();
    dirty = true;
    if (plot) plot.setData(align(series));
  });
  csv.addEventListener('click', () => download(toCsv(series)));
  windowSelect.addEventListener('change', () => {
    for (const s of series) s.trim(windowSeconds());
    dirty = true;
  });
  ctx.catalog.addEventListener('change', fillOptions);
  new ResizeObserver(() => {
    if (plot) plot.setSize({width: Math.max(200, area.clientWidth), height: Math.max(120, area.clientHeight - 4)});
  }).observe(area);
  makePlot();
  area.append(hint);
  requestAnimationFrame(frame);
  return {addSeries, series, csv: () => toCsv(series), get paused() { return paused; }};
}

function shapeOf(value) {
  if (!Array.isArray(value)) return 'a number';
  if (!Array.isArray(value[0])) return `${value.length} elements`;
  return `${value.length} x ${value[0].length}`;
}

function download(text) {
  const url = URL.createObjectURL(new Blob([text], {type: 'text/csv'}));
  const a = el('a', {href: url, download: 'sot-plot.csv'});
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
