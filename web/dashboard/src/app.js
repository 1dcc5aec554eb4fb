// The dashboard's shell: one client, the catalog, the header, the tabs and the panels.

import {SotClient, apiUrl} from './client.js';
import {Catalog} from './catalog.js';
import {Log} from './log.js';
import {createGraphPanel} from './panels/graph.js';
import {createPlotsPanel} from './panels/plots.js';
import {createTuningPanel} from './panels/tuning.js';
import {createStackPanel} from './panels/stack.js';
import {createView3dPanel} from './panels/view3d.js';
import {createRuntimePanel} from './panels/runtime.js';

const $ = (id) => document.getElementById(id);

function initialToken() {
  const hash = new URLSearchParams(location.hash.slice(1));
  const fromHash = hash.get('token');
  if (fromHash) {
    sessionStorage.setItem('sot-token', fromHash);
    history.replaceState(null, '', location.pathname + location.search);
    return fromHash;
  }
  return sessionStorage.getItem('sot-token') || '';
}

const client = new SotClient({url: apiUrl(location), token: initialToken()});
const catalog = new Catalog(client);
const log = new Log();
const ctx = {client, catalog, log};

client.addEventListener('failure', (e) => {
  const error = e.detail.error;
  log.add(error.code !== undefined ? 'refused' : 'error', error.message);
});
client.addEventListener('subscription-failed', (e) => {
  log.add('error', `subscription to ${e.detail.subscription.signals.join(', ')}: ${e.detail.error.message}`);
});

function showConnection(state, text) {
  const badge = $('connection');
  badge.dataset.state = state;
  badge.textContent = text;
}

function showAuth() {
  const badge = $('auth');
  const state = client.authenticated ? 'authenticated' : client.token ? 'refused' : 'read-only';
  badge.dataset.state = state;
  badge.textContent = {authenticated: 'writes allowed', refused: 'token refused', 'read-only': 'read-only'}[state];
  document.body.classList.toggle('writable', client.authenticated);
}

client.addEventListener('open', async () => {
  showConnection('connected', 'connected');
  showAuth();
  log.add('info', 'connected to the server');
  try {
    await catalog.refresh(true);
  } catch (error) {
    log.add('error', `loading the graph: ${error.message}`);
  }
});
client.addEventListener('auth', showAuth);
catalog.addEventListener('change', () => client.retryFailed());
client.addEventListener('close', () => {
  showConnection('disconnected', 'disconnected: reconnecting…');
  showAuth();
});

$('token-form').addEventListener('submit', (e) => {
  e.preventDefault();
  const token = $('token').value.trim();
  $('token').value = '';
  sessionStorage.setItem('sot-token', token);
  client.setToken(token);
});

for (const button of document.querySelectorAll('#tabs button')) {
  button.addEventListener('click', () => selectTab(button.dataset.tab));
}

function selectTab(name) {
  for (const b of document.querySelectorAll('#tabs button')) b.classList.toggle('active', b.dataset.tab === name);
  for (const p of document.querySelectorAll('#left > .panel')) p.classList.toggle('active', p.id === `panel-${name}`);
  const event = new Event('tab');
  event.detail = name;
  window.dispatchEvent(event);
}

// The server tells every client when the graph changed (graph.changed), whoever changed it.
client.addEventListener('graph-changed', () => {
  catalog.refresh().catch((error) => log.add('error', `reloading the graph: ${error.message}`));
});

const panels = {
  graph: createGraphPanel($('panel-graph'), ctx),
  tuning: createTuningPanel($('panel-tuning'), ctx),
  stack: createStackPanel($('panel-stack'), ctx),
  runtime: createRuntimePanel($('panel-runtime'), ctx),
  view3d: createView3dPanel($('panel-view3d'), ctx),
  plots: createPlotsPanel($('panel-plots'), ctx),
};

// For scripts and tests: the same objects the panels use.
window.sotDashboard = {client, catalog, log, panels, selectTab};
client.connect();
