// The data of the plots panel: one time axis per series, kept for a time window, with CSV export
// of what is shown. Appending is O(1) amortised; old samples are dropped from the front in blocks.

export class Series {
  constructor(label) {
    this.label = label;
    this.t = [];
    this.y = [];
    this.start = 0;
    this.lastTick = -1;
    this.received = 0;
  }

  get length() {
    return this.t.length - this.start;
  }

  // Keeps one sample per tick: a repeated tick (the first notification again) is not added.
  push(tick, time, value) {
    if (tick === this.lastTick) return false;
    // Ticks only grow within a run: a smaller one is a restarted server, a new time line.
    if (tick < this.lastTick) this.clear();
    this.lastTick = tick;
    this.received++;
    this.t.push(time);
    this.y.push(value);
    return true;
  }

  trim(windowSeconds) {
    if (this.length === 0) return;
    const cut = this.t[this.t.length - 1] - windowSeconds;
    while (this.start < this.t.length && this.t[this.start] < cut) this.start++;
    if (this.start > 4096 && this.start > this.t.length / 2) {
      this.t = this.t.slice(this.start);
      this.y = this.y.slice(this.start);
      this.start = 0;
    }
  }

  times() {
    return this.t.slice(this.start);
  }

  values() {
    return this.y.slice(this.start);
  }

  clear() {
    this.t = [];
    this.y = [];
    this.start = 0;
    this.lastTick = -1;
  }
}

// Aligns several series on the union of their times (uPlot's data layout: [x, y1, y2, ...]),
// with null where a series has no sample at that time.
export function align(seriesList) {
  if (sameTimes(seriesList)) return [seriesList[0].times(), ...seriesList.map((s) => s.values())];
  const times = new Set();
  for (const s of seriesList) for (const t of s.times()) times.add(t);
  const x = [...times].sort((a, b) => a - b);
  const index = new Map(x.map((t, i) => [t, i]));
  const columns = seriesList.map((s) => {
    const col = new Array(x.length).fill(null);
    const ts = s.times();
    const ys = s.values();
    for (let i = 0; i < ts.length; i++) col[index.get(ts[i])] = ys[i];
    return col;
  });
  return [x, ...columns];
}

// Series of one subscription share their samples: the usual case, aligned already.
function sameTimes(seriesList) {
  if (seriesList.length === 0) return false;
  const [first] = seriesList;
  return seriesList.every((s) => s.length === first.length && s.length > 0 &&
      s.t[s.start] === first.t[first.start] && s.t[s.t.length - 1] === first.t[first.t.length - 1]);
}

function csvField(text) {
  return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export function toCsv(seriesList) {
  const data = align(seriesList);
  const header = ['time', ...seriesList.map((s) => s.label)].map(csvField).join(',');
  const lines = [header];
  for (let i = 0; i < data[0].length; i++) {
    lines.push(data.map((col) => (col[i] === null ? '' : String(col[i]))).join(','));
  }
  return lines.join('\n') + '\n';
}
