// The task stack panel's rows: the SOT's list() in priority order joined with its per-task reports
// (residuals, ranks, active: one entry per task in the same order) and each task's error norm.

export function stackRows(list, reports, errorNorms) {
  return list.map((name, level) => ({
    name,
    level: level + 1,
    errorNorm: errorNorms[name] ?? null,
    residual: at(reports.residuals, level),
    rank: at(reports.ranks, level),
    active: at(reports.active, level),
  }));
}

function at(vector, i) {
  return Array.isArray(vector) && i < vector.length ? vector[i] : null;
}

// Entities that the SOT can push: outputs jacobian and task, or jacobian, taskMin and taskMax.
export function isTask(description) {
  const outputs = new Set(
      description.signals.filter((s) => s.direction === 'out').map((s) => s.name));
  return outputs.has('jacobian') && (outputs.has('task') || (outputs.has('taskMin') && outputs.has('taskMax')));
}

export function pushCandidates(descriptions, list) {
  const inStack = new Set(list);
  return descriptions.filter((d) => isTask(d) && !inStack.has(d.name)).map((d) => d.name);
}

// The status bits of the SOT's status output, in words.
export function statusWords(status) {
  const words = [];
  if (status & 1) words.push('a task is not met');
  if (status & 2) words.push('the iteration cap stopped a level');
  if (status & 4) words.push('the joint limits cannot be met');
  return words.length ? words.join('; ') : 'every task met';
}
