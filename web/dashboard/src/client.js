// The protocol client: JSON-RPC 2.0 over the WebSocket /api (docs/protocol.md). It reconnects by
// itself, authenticates with the token after each connection, and re-creates the subscriptions,
// so that panels hold one handle across server restarts. The server's graph.changed arrives as
// the event 'graph-changed'.

export class RpcError extends Error {
  constructor(method, error) {
    super(`${method}: ${error.message}`);
    this.method = method;
    this.code = error.code;
    this.data = error.data;
    this.serverMessage = error.message;
  }
}

export class TransportError extends Error {
  constructor(method, message) {
    super(`${method}: ${message}`);
    this.method = method;
  }
}

const UPDATE = 'signal.update';
const GRAPH_CHANGED = 'graph.changed';
// Server notifications other than updates, emitted as events of the same name.
const NOTIFICATIONS = new Set(['runtime.fault']);
const kMaxInFlight = 12;
const kMaxBatch = 256;

export function apiUrl(pageLocation) {
  const scheme = pageLocation.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${pageLocation.host}/api`;
}

export class SotClient extends EventTarget {
  // options: {url, token, WebSocket (constructor), minDelayMs, maxDelayMs}
  constructor(options) {
    super();
    this.url = options.url;
    this.token = options.token || '';
    this.WebSocket = options.WebSocket || globalThis.WebSocket;
    this.minDelayMs = options.minDelayMs ?? 250;
    this.maxDelayMs = options.maxDelayMs ?? 4000;
    this.delayMs = this.minDelayMs;
    this.socket = null;
    this.nextId = 1;
    this.pending = new Map();
    this.subscriptions = new Set();
    this.byServerId = new Map();
    this.early = new Map();
    this.authenticated = false;
    this.closed = true;
    this.timer = null;
    this.inFlight = 0;
    this.queue = [];
    this.generation = 0;
  }

  get connected() {
    return this.socket !== null && this.socket.readyState === 1;
  }

  connect() {
    this.closed = false;
    this.open();
  }

  close() {
    this.closed = true;
    clearTimeout(this.timer);
    if (this.socket) this.socket.close();
  }

  setToken(token) {
    this.token = token;
    if (this.connected) this.authenticate();
  }

  open() {
    const socket = new this.WebSocket(this.url);
    this.socket = socket;
    socket.onopen = () => this.opened();
    socket.onmessage = (event) => this.received(event.data);
    socket.onclose = () => this.lost(socket);
    socket.onerror = () => {};
  }

  async opened() {
    const socket = this.socket;
    this.delayMs = this.minDelayMs;
    this.authenticated = false;
    if (this.token) await this.authenticate();
    if (socket !== this.socket) return;
    for (const sub of this.subscriptions) this.resubscribe(sub);
    this.emit('open', {authenticated: this.authenticated});
  }

  async authenticate() {
    try {
      await this.call('auth', {token: this.token});
      this.authenticated = true;
    } catch (error) {
      // A refused token leaves the connection as it was (protocol.md, "The token").
      this.emit('failure', {error});
    }
    this.emit('auth', {authenticated: this.authenticated});
  }

  lost(socket) {
    if (socket !== this.socket) return;
    this.socket = null;
    this.authenticated = false;
    this.byServerId.clear();
    this.early.clear();
    for (const sub of this.subscriptions) sub.serverId = null;
    for (const [, p] of this.pending) p.reject(new TransportError(p.method, 'the connection closed'));
    this.pending.clear();
    this.queue = [];
    this.inFlight = 0;
    this.generation++;
    this.emit('close', {});
    if (this.closed) return;
    this.timer = setTimeout(() => this.open(), this.delayMs);
    this.delayMs = Math.min(this.maxDelayMs, this.delayMs * 2);
  }

  received(text) {
    let message;
    try {
      message = JSON.parse(text);
    } catch (error) {
      this.emit('failure', {error: new TransportError('message', `not JSON: ${error.message}`)});
      return;
    }
    const messages = Array.isArray(message) ? message : [message];
    for (const m of messages) this.dispatch(m);
  }

  dispatch(m) {
    if (m.method === UPDATE) return this.update(m.params);
    // graph.changed is emitted as the event 'graph-changed' with {version}; the notifications of
    // NOTIFICATIONS as events of their own name; other notifications are ignored.
    if (m.method === GRAPH_CHANGED) return this.emit('graph-changed', m.params || {});
    if (NOTIFICATIONS.has(m.method) && m.id === undefined) return this.emit(m.method, m.params);
    if (m.method !== undefined && m.id === undefined) return undefined;
    // An error the server could not tie to a request (id null: too many calls waiting, a
    // malformed message) answers the oldest one waiting, which the server reads first.
    const id = m.id === null && m.error ? this.pending.keys().next().value : m.id;
    const p = this.pending.get(id);
    if (!p) {
      if (m.error) this.emit('failure', {error: new RpcError('message', m.error)});
      return;
    }
    this.pending.delete(id);
    if (m.error) p.reject(new RpcError(p.method, m.error));
    else p.resolve(m.result);
  }

  update(params) {
    const sub = this.byServerId.get(params.subscription);
    if (sub) {
      sub.onUpdate(params);
      return;
    }
    // The first notification may come before the subscribe's reply; keep only a few.
    if (this.early.size > 32) this.early.clear();
    this.early.set(params.subscription, params);
  }

  call(method, params = {}) {
    if (!this.connected) {
      return Promise.reject(new TransportError(method, 'not connected to the server'));
    }
    const id = this.nextId++;
    const promise = new Promise((resolve, reject) => {
      this.pending.set(id, {method, resolve, reject});
    });
    this.send(JSON.stringify({jsonrpc: '2.0', method, params, id}), promise);
    promise.catch((error) => this.emit('failure', {error}));
    return promise;
  }

  // Many calls in one JSON-RPC batch (one message, at most 256 calls); resolves to one
  // {result} or {error} per call, in order.
  batch(calls) {
    if (calls.length === 0) return Promise.resolve([]);
    if (calls.length > kMaxBatch) {
      const chunks = [];
      for (let i = 0; i < calls.length; i += kMaxBatch) chunks.push(this.batch(calls.slice(i, i + kMaxBatch)));
      return Promise.all(chunks).then((parts) => parts.flat());
    }
    if (!this.connected) {
      const error = new TransportError('batch', 'not connected to the server');
      return Promise.resolve(calls.map(() => ({error})));
    }
    const requests = [];
    const items = calls.map((c) => {
      const id = this.nextId++;
      const params = c.params || {};
      requests.push({jsonrpc: '2.0', method: c.method, params, id});
      return new Promise((resolve) => {
        this.pending.set(id, {
          method: c.method,
          resolve: (result) => resolve({result}),
          reject: (error) => {
            this.emit('failure', {error});
            resolve({error});
          },
        });
      });
    });
    const all = Promise.all(items);
    this.send(JSON.stringify(requests), all);
    return all;
  }

  // The server takes 16 messages in flight per connection; more wait here, in order.
  send(text, settled) {
    if (this.inFlight >= kMaxInFlight) {
      this.queue.push([text, settled]);
      return;
    }
    this.inFlight++;
    this.socket.send(text);
    const generation = this.generation;
    const done = () => {
      if (generation !== this.generation) return;
      this.inFlight--;
      const next = this.queue.shift();
      if (next && this.connected) this.send(next[0], next[1]);
    };
    settled.then(done, done);
  }

  // A subscription kept across reconnects. onUpdate(params) receives each signal.update.
  subscribe(signals, rateHz, onUpdate) {
    const sub = {signals: [...signals], rateHz, onUpdate, serverId: null, client: this};
    sub.close = () => this.unsubscribe(sub);
    this.subscriptions.add(sub);
    if (this.connected) this.resubscribe(sub);
    return sub;
  }

  async resubscribe(sub) {
    try {
      const r = await this.call('signal.subscribe', {signals: sub.signals, rate_hz: sub.rateHz});
      if (!this.subscriptions.has(sub)) {
        this.early.delete(r.subscription);
        this.call('signal.unsubscribe', {subscription: r.subscription}).catch(() => {});
        return;
      }
      sub.serverId = r.subscription;
      this.byServerId.set(r.subscription, sub);
      const first = this.early.get(r.subscription);
      this.early.delete(r.subscription);
      if (first) sub.onUpdate(first);
    } catch (error) {
      sub.failed = true;
      this.emit('subscription-failed', {subscription: sub, error});
    }
  }

  // Tries the subscriptions that failed again (the graph changed: their signals may be back).
  retryFailed() {
    if (!this.connected) return;
    for (const sub of this.subscriptions) {
      if (sub.failed && sub.serverId === null) {
        sub.failed = false;
        this.resubscribe(sub);
      }
    }
  }

  unsubscribe(sub) {
    if (!this.subscriptions.delete(sub)) return;
    if (sub.serverId === null) return;
    this.byServerId.delete(sub.serverId);
    if (this.connected) {
      this.call('signal.unsubscribe', {subscription: sub.serverId}).catch(() => {});
    }
    sub.serverId = null;
  }

  emit(type, detail) {
    const event = new Event(type);
    event.detail = detail;
    this.dispatchEvent(event);
  }
}
