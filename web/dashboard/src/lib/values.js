// Values as the protocol encodes them (docs/protocol.md, "Value encoding"): reading numbers out
// of them, element paths, formatting, and reading typed inputs for command forms.

export const NUMERIC_TYPES = new Set(['double', 'int', 'bool', 'vector', 'matrix', 'homogeneous']);

// "dynamic.com[2]" -> {signal: "dynamic.com", index: [2]}; "a.b[1][3]" -> index [1, 3].
export function parseSeriesPath(text) {
  const m = /^([^\[\]\s]+?)((?:\[\d+\])*)$/.exec(text.trim());
  if (!m || !m[1].includes('.')) throw new Error(`"${text}" is not "entity.signal" or "entity.signal[i]"`);
  const index = [...m[2].matchAll(/\[(\d+)\]/g)].map((x) => Number(x[1]));
  return {signal: m[1], index};
}

export function seriesLabel(signal, index) {
  return signal + index.map((i) => `[${i}]`).join('');
}

// The number at `index` within a value, or null when it has none there.
export function pick(value, index) {
  let v = value;
  for (const i of index) {
    if (!Array.isArray(v) || i >= v.length) return null;
    v = v[i];
  }
  if (typeof v === 'boolean') return v ? 1 : 0;
  return typeof v === 'number' && Number.isFinite(v) ? v : null;
}

export function formatNumber(x) {
  if (typeof x !== 'number') return String(x);
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e5 || a < 1e-3) return x.toExponential(3);
  return Number(x.toPrecision(5)).toString();
}

export function formatValue(value, maxItems = 8) {
  if (value === null || value === undefined) return '—';
  if (typeof value === 'number') return formatNumber(value);
  if (typeof value === 'string') return JSON.stringify(value);
  if (typeof value === 'boolean') return String(value);
  if (Array.isArray(value)) {
    const items = value.slice(0, maxItems).map((v) => formatValue(v, maxItems));
    const more = value.length > maxItems ? `, … (${value.length})` : '';
    return `[${items.join(', ')}${more}]`;
  }
  return JSON.stringify(value);
}

// Reads the text of a command argument as its declared type; throws with the reason.
export function parseArgument(text, type) {
  const t = text.trim();
  switch (type) {
    case 'string':
      return text;
    case 'bool':
      if (t === 'true' || t === '1') return true;
      if (t === 'false' || t === '0') return false;
      throw new Error(`"${text}" is not a bool (true or false)`);
    case 'int':
      if (!/^[-+]?\d+$/.test(t)) throw new Error(`"${text}" is not an integer`);
      return Number(t);
    case 'double': {
      const x = Number(t);
      if (t === '' || !Number.isFinite(x)) throw new Error(`"${text}" is not a number`);
      return x;
    }
    default:
      return parseJsonArgument(text, type);
  }
}

function parseJsonArgument(text, type) {
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new Error(`"${text}" is not JSON for a ${type}: ${error.message}`);
  }
}
