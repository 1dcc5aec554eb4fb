// The graph panel: entities and plugs laid out by ELK's layered algorithm, searchable, with an
// inspector for the entity clicked: its doc, its signals live, and a form per command.

import {el, svg} from './dom.js';
import {fitScale, toElk, search, NODE_HEIGHT} from '../lib/graph_model.js';
import {createInspector} from './inspector.js';

export function createGraphPanel(root, ctx) {
  const query = el('input', {type: 'search', placeholder: 'search entities, types, signals', 'aria-label': 'search'});
  const count = el('span', {class: 'muted'});
  const fit = el('button', {type: 'button', text: 'Fit'});
  const canvas = el('div', {class: 'graph-canvas'});
  const inspectorRoot = el('div', {class: 'inspector'});
  root.append(el('div', {class: 'column'},
      el('div', {class: 'toolbar'}, query, fit, count),
      el('div', {class: 'graph-split'}, canvas, inspectorRoot)));
  inspectorRoot.hidden = true;
  const inspector = createInspector(inspectorRoot, ctx, () => select(null));
  const view = {x: 0, y: 0, w: 800, h: 600, width: 800, height: 600};
  const drawing = svg('svg', {role: 'img', 'aria-label': 'the data-flow graph'});
  canvas.append(drawing);
  let nodes = new Map();
  let selected = null;
  let layoutRun = 0;

  function applyView() {
    drawing.setAttribute('viewBox', `${view.x} ${view.y} ${view.w} ${view.h}`);
  }

  function fitView() {
    view.x = -10;
    view.y = -10;
    view.w = view.width + 20;
    view.h = view.height + 20;
    applyView();
  }

  async function layout(reshow) {
    const run = ++layoutRun;
    const graph = ctx.catalog.graph;
    const elk = new window.ELK();
    // Left to right reads best, unless the panel is so narrow that top-down draws larger.
    const [right, down] = await Promise.all([elk.layout(toElk(graph, 'RIGHT')), elk.layout(toElk(graph, 'DOWN'))]);
    if (run !== layoutRun) return;
    const [w, h] = [canvas.clientWidth || 800, canvas.clientHeight || 600];
    draw(graph, fitScale(down, w, h) > 1.5 * fitScale(right, w, h) ? down : right, reshow);
  }

  function draw(graph, result, reshow) {
    drawing.replaceChildren(addArrowMarker());
    nodes = new Map();
    const types = new Map(graph.entities.map((e) => [e.name, e.type]));
    for (const edge of result.edges || []) drawEdge(edge);
    for (const child of result.children) drawNode(child, types.get(child.id));
    view.width = result.width || 800;
    view.height = result.height || 600;
    count.textContent = `${graph.entities.length} entities, ${graph.edges.length} plugs`;
    root.dataset.entities = String(graph.entities.length);
    fitView();
    highlight();
    if (selected && !nodes.has(selected)) select(null);
    else if (selected && reshow) inspector.show(selected);
    markSelected();
  }

  function drawEdge(edge) {
    for (const s of edge.sections || []) {
      const points = [s.startPoint, ...(s.bendPoints || []), s.endPoint];
      const d = points.map((p, i) => `${i ? 'L' : 'M'}${p.x},${p.y}`).join(' ');
      const path = svg('path', {class: 'edge', d, 'marker-end': 'url(#arrow)'});
      const title = svg('title');
      title.textContent = `${edge.plug.from} → ${edge.plug.to}`;
      path.append(title);
      drawing.append(path);
    }
  }

  function drawNode(child, type) {
    const g = svg('g', {class: 'node', transform: `translate(${child.x},${child.y})`, 'data-name': child.id});
    g.append(svg('rect', {width: child.width, height: NODE_HEIGHT}));
    const name = svg('text', {x: 8, y: 18});
    name.textContent = child.id;
    const t = svg('text', {x: 8, y: 34, class: 'type'});
    t.textContent = type;
    g.append(name, t);
    g.addEventListener('click', (e) => {
      e.stopPropagation();
      select(child.id);
    });
    drawing.append(g);
    nodes.set(child.id, g);
  }

  function addArrowMarker() {
    const defs = svg('defs');
    const marker = svg('marker', {id: 'arrow', viewBox: '0 0 10 10', refX: 10, refY: 5,
      markerWidth: 7, markerHeight: 7, orient: 'auto-start-reverse'});
    marker.append(svg('path', {d: 'M0,0 L10,5 L0,10 z', fill: '#8c959f'}));
    defs.append(marker);
    return defs;
  }

  function highlight() {
    const hits = search(ctx.catalog.graph, query.value);
    canvas.classList.toggle('searching', query.value.trim() !== '');
    for (const [name, g] of nodes) g.classList.toggle('hit', hits.has(name));
    const graph = ctx.catalog.graph;
    count.textContent = query.value.trim() !== '' ? `${hits.size} of ${nodes.size} entities match`
                                                  : `${graph.entities.length} entities, ${graph.edges.length} plugs`;
    return hits;
  }

  function markSelected() {
    for (const [name, g] of nodes) g.classList.toggle('selected', name === selected);
  }

  function select(name) {
    selected = name;
    markSelected();
    inspectorRoot.hidden = name === null;
    inspector.show(name);
  }

  query.addEventListener('input', highlight);
  query.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter') return;
    const hits = [...highlight()];
    if (hits.length > 0) select(hits[0]);
  });
  fit.addEventListener('click', fitView);
  // The inspector opening or the window resizing changes the canvas: lay out again for its shape.
  let resizeTimer = null;
  let lastSize = '';
  new ResizeObserver(() => {
    const size = `${canvas.clientWidth}x${canvas.clientHeight}`;
    if (size === lastSize || canvas.clientWidth === 0) return;
    lastSize = size;
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => {
      if (ctx.catalog.graph.entities.length > 0) layout(false).catch(() => {});
    }, 150);
  }).observe(canvas);
  enablePanZoom(canvas, view, applyView);
  ctx.catalog.addEventListener('change', () => {
    layout(true).catch((error) => {
      ctx.log.add('error', `graph layout: ${error.message}`);
    });
  });
  return {select, get selected() { return selected; }, nodes: () => [...nodes.keys()]};
}

function enablePanZoom(canvas, view, apply) {
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = {x: e.clientX, y: e.clientY, vx: view.x, vy: view.y};
  });
  window.addEventListener('pointerup', () => {
    drag = null;
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const scale = view.w / canvas.clientWidth;
    view.x = drag.vx - (e.clientX - drag.x) * scale;
    view.y = drag.vy - (e.clientY - drag.y) * scale;
    apply();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const factor = Math.exp(e.deltaY * 0.001);
    const rect = canvas.getBoundingClientRect();
    const fx = (e.clientX - rect.left) / rect.width;
    const fy = (e.clientY - rect.top) / rect.height;
    const w = view.w * factor;
    const h = view.h * factor;
    view.x += (view.w - w) * fx;
    view.y += (view.h - h) * fy;
    view.w = w;
    view.h = h;
    apply();
  }, {passive: false});
}
