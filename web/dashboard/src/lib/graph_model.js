// From graph.get to the ELK graph that the graph panel lays out, and the search over it.

export const NODE_HEIGHT = 44;

export function nodeWidth(entity) {
  const chars = Math.max(entity.name.length, entity.type.length + 2);
  return Math.max(90, 8 + chars * 7.2);
}

export function toElk(graph, direction = 'RIGHT') {
  const names = new Set(graph.entities.map((e) => e.name));
  const children = graph.entities.map((e) => ({
    id: e.name,
    width: nodeWidth(e),
    height: NODE_HEIGHT,
  }));
  const edges = [];
  graph.edges.forEach((edge, i) => {
    const from = edge.from.split('.')[0];
    const to = edge.to.split('.')[0];
    if (!names.has(from) || !names.has(to)) return;
    edges.push({id: `e${i}`, sources: [from], targets: [to], plug: edge});
  });
  return {
    id: 'root',
    layoutOptions: {
      'elk.algorithm': 'layered',
      'elk.direction': direction,
      'elk.layered.spacing.nodeNodeBetweenLayers': '50',
      'elk.spacing.nodeNode': '18',
      'elk.edgeRouting': 'POLYLINE',
    },
    children,
    edges,
  };
}

// The scale at which a laid-out graph fits a box; the panel picks the direction that reads best.
export function fitScale(laid, width, height) {
  return Math.min(width / Math.max(1, laid.width + 20), height / Math.max(1, laid.height + 20));
}

// Entities matching a query: by name, type, or a plug's signal name; case-insensitive.
export function search(graph, query) {
  const q = query.trim().toLowerCase();
  if (q === '') return new Set();
  const hits = new Set();
  for (const e of graph.entities) {
    if (e.name.toLowerCase().includes(q) || e.type.toLowerCase().includes(q)) hits.add(e.name);
  }
  for (const edge of graph.edges) {
    for (const path of [edge.from, edge.to]) {
      const [entity, ...rest] = path.split('.');
      if (rest.join('.').toLowerCase().includes(q)) hits.add(entity);
    }
  }
  return hits;
}

// A stable key of the graph's shape, to notice when a deployment changed it.
export function graphKey(graph) {
  const e = graph.entities.map((x) => `${x.name}:${x.type}`).join(',');
  const p = graph.edges.map((x) => `${x.from}>${x.to}`).join(',');
  return `${e}|${p}`;
}
