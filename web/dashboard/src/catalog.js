// What the panels know of the running graph: graph.get, each entity's entity.describe and the
// factory's types (for params schemas). Reloaded when the server says the graph changed
// (graph.changed) and after each connection.

import {graphKey} from './lib/graph_model.js';

export class Catalog extends EventTarget {
  constructor(client) {
    super();
    this.client = client;
    this.graph = {entities: [], edges: []};
    this.descriptions = [];
    this.factory = [];
    this.key = '';
  }

  describe(name) {
    return this.descriptions.find((d) => d.name === name) || null;
  }

  ofType(type) {
    return this.descriptions.filter((d) => d.type === type);
  }

  // Entities that declare `role` (docs/protocol.md, "Roles"), in graph order.
  withRole(role) {
    return this.descriptions.filter((d) => (d.roles || []).includes(role));
  }

  // Signals of every entity that declare `role`, as signals() gives them.
  signalsWithRole(role) {
    return this.signals().filter((s) => (s.roles || []).includes(role));
  }

  // Every signal as {path, entity, type, direction, status, roles, properties}.
  signals() {
    const out = [];
    for (const d of this.descriptions) {
      for (const s of d.signals) out.push({...s, entity: d.name, path: `${d.name}.${s.name}`});
    }
    return out;
  }

  // Reloads when the graph differs from the last one (or always with force); true if it did.
  // One reload at a time: a call during one waits for it, then looks again; calls made while
  // one waits share it (a burst of notifications makes one reload).
  refresh(force = false) {
    this.forceNext = this.forceNext || force;
    if (!this.waiting) {
      this.waiting = (this.running || Promise.resolve()).catch(() => {}).then(() => {
        this.waiting = null;
        const again = this.forceNext;
        this.forceNext = false;
        return this.reload(again);
      });
      this.running = this.waiting;
    }
    return this.waiting;
  }

  async reload(force) {
    const graph = await this.client.call('graph.get');
    // The version moves with every change, those that leave entities and plugs as they were
    // too (an op-point created, an input turned constant).
    const key = `${graph.version ?? ''}|${graphKey(graph)}`;
    if (!force && key === this.key) return false;
    const calls = graph.entities.map((e) => ({method: 'entity.describe', params: {name: e.name}}));
    calls.push({method: 'factory.list'});
    const replies = await this.client.batch(calls);
    const factory = replies.pop();
    this.factory = factory.result || [];
    this.descriptions = replies.filter((r) => r.result).map((r) => r.result);
    this.graph = graph;
    this.key = key;
    this.dispatchEvent(new Event('change'));
    return true;
  }
}
