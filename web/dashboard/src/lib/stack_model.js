// The task stack panel's model, from the metadata that entities declare (docs/protocol.md,
// "Roles"): what makes an entity a solver, its stack commands, its per-level reports and status
// bits, and which entities it can push. No type name and no signal name is known here.

const roles = (x) => (x && Array.isArray(x.roles) ? x.roles : []);
const props = (x) => (x && x.properties ? x.properties : {});

export const hasRole = (x, role) => roles(x).includes(role);

// A solver's description read as the panel needs it: its commands by use (null when it has none
// for that use), its level reports (one value per task, in list order), its status bitfield and
// its other reports, each with the signal it comes from.
export function solverView(description) {
  const p = props(description);
  const command = (use) => p[`${use}_command`] || null;
  const out = description.signals.filter((s) => s.direction === 'out');
  const labelled = (role) => out.filter((s) => hasRole(s, role))
      .map((s) => ({signal: s.name, label: props(s).label || s.name}));
  const bitfield = out.find((s) => hasRole(s, 'bitfield'));
  return {
    name: description.name,
    commands: {list: command('list'), push: command('push'), remove: command('remove'), up: command('up'), down: command('down')},
    accepts: p.accepts || 'task',
    levelReports: labelled('level_report'),
    status: bitfield ? {signal: bitfield.name, properties: props(bitfield)} : null,
    reports: labelled('report'),
  };
}

// The rows: the solver's list in priority order joined with its level reports (`reports` holds
// one vector per level report, in the order of solverView's levelReports) and each task's error
// norm.
export function stackRows(list, reports, errorNorms) {
  return list.map((name, level) => ({
    name,
    level: level + 1,
    errorNorm: errorNorms[name] ?? null,
    reports: reports.map((vector) => at(vector, level)),
  }));
}

function at(vector, i) {
  return Array.isArray(vector) && i < vector.length ? vector[i] : null;
}

// The signal of a task that tells how far it is from being met (role error_norm), or null.
export function errorNormSignal(description) {
  const s = description && description.signals.find((x) => hasRole(x, 'error_norm'));
  return s ? s.name : null;
}

// Entities the solver can push (those with the role it accepts) that are not in the stack yet.
export function pushCandidates(descriptions, list, accepts = 'task') {
  const inStack = new Set(list);
  return descriptions.filter((d) => hasRole(d, accepts) && !inStack.has(d.name)).map((d) => d.name);
}

// A bitfield's value in words, from its properties: bitN the meaning of bit N, clear that of 0.
export function statusWords(value, properties) {
  const words = [];
  for (const [key, meaning] of Object.entries(properties || {})) {
    const m = /^bit(\d+)$/.exec(key);
    if (m && Number(m[1]) < 53 && Math.floor(value / 2 ** Number(m[1])) % 2 === 1) words.push([Number(m[1]), meaning]);
  }
  if (words.length === 0) return value ? `status ${value}` : (properties && properties.clear) || 'no flag set';
  return words.sort((a, b) => a[0] - b[0]).map((w) => w[1]).join('; ');
}
