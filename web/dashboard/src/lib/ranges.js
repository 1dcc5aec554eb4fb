// Ranges of the tuning panel's sliders. A bound from a JSON Schema (a type's params schema with a
// property of the signal's name, from factory.list) wins; otherwise the name and the value decide:
// gains and damping are non-negative, other numbers move around their value.

const NON_NEGATIVE = /gain|damping|stiffness|kp|kd|ki|rate|period|mass|radius|omega|threshold/i;

function niceCeiling(x) {
  if (!(x > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(x));
  for (const m of [1, 2, 5, 10]) if (m * p >= x) return m * p;
  return 10 * p;
}

// Gains, damping and the like, or a schema minimum of 0 or more.
export function isNonNegative(name, schema) {
  const min = schemaBounds(schema).min;
  return NON_NEGATIVE.test(name) || (min !== undefined && min >= 0);
}

export function sliderRange(name, value, schema) {
  const v = Number.isFinite(value) ? value : 0;
  const fromSchema = schemaBounds(schema);
  const nonNegative = isNonNegative(name, schema);
  const span = niceCeiling(Math.max(1, 2 * Math.abs(v)));
  let min = nonNegative ? 0 : -span;
  let max = span;
  if (!nonNegative && Math.abs(v) > 0) {
    const half = niceCeiling(Math.max(Math.abs(v), 0.1));
    min = v - half;
    max = v + half;
  }
  if (fromSchema.min !== undefined) min = fromSchema.min;
  if (fromSchema.max !== undefined) max = fromSchema.max;
  if (max <= min) max = min + 1;
  const step = stepFor(max - min);
  // A slider reaches its ends: keep it off an excluded bound.
  if (fromSchema.exclusiveMin) min += step;
  if (fromSchema.exclusiveMax) max -= step;
  return {min, max, step, exclusiveMin: fromSchema.exclusiveMin === true};
}

function stepFor(span) {
  return 10 ** (Math.floor(Math.log10(span)) - 3);
}

function schemaBounds(schema) {
  const out = {};
  if (!schema || typeof schema !== 'object') return out;
  if (typeof schema.minimum === 'number') out.min = schema.minimum;
  if (typeof schema.exclusiveMinimum === 'number') {
    out.min = schema.exclusiveMinimum;
    out.exclusiveMin = true;
  }
  if (typeof schema.maximum === 'number') out.max = schema.maximum;
  if (typeof schema.exclusiveMaximum === 'number') {
    out.max = schema.exclusiveMaximum;
    out.exclusiveMax = true;
  }
  return out;
}

// The property of a params schema named like the signal, if any.
export function schemaFor(factoryTypes, type, signal) {
  const t = factoryTypes.find((f) => f.type === type);
  const props = t && t.params && t.params.properties;
  return props && props[signal] ? props[signal] : null;
}
