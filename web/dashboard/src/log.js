// The runtime panel's log: errors of the connection and refusals of the server, newest last.

export class Log extends EventTarget {
  constructor(limit = 500) {
    super();
    this.limit = limit;
    this.entries = [];
  }

  add(level, text) {
    const entry = {time: new Date(), level, text};
    this.entries.push(entry);
    if (this.entries.length > this.limit) this.entries.shift();
    const event = new Event('entry');
    event.detail = entry;
    this.dispatchEvent(event);
  }
}
