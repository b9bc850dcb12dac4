// One topic's samples kept in columns (one array per number member) for the plots, bounded by
// age so that a long session does not grow without limit.

const KEEP_SECONDS = 15 * 60;

export class TopicHistory {
  constructor(layout) {
    this.layout = layout;
    this.t = [];
    this.columns = layout.numbers.map(() => []);
    this.received = 0; // every sample ever appended (the test watches it grow)
  }

  append(times, rows) {
    for (let r = 0; r < times.length; r++) {
      this.t.push(times[r]);
      const row = rows[r];
      for (let c = 0; c < this.columns.length; c++) this.columns[c].push(row[c]);
    }
    this.received += times.length;
    this.trim();
  }

  // Drops the oldest samples in one go once a tenth of the window is over, not at every append.
  trim() {
    const newest = this.t[this.t.length - 1];
    const cutoff = newest - KEEP_SECONDS;
    if (!(this.t[0] < cutoff - KEEP_SECONDS / 10)) return;
    let first = 0;
    while (first < this.t.length && this.t[first] < cutoff) first++;
    this.t.splice(0, first);
    for (const column of this.columns) column.splice(0, first);
  }

  column(member) {
    const i = this.layout.numbers.indexOf(member);
    return i < 0 ? null : this.columns[i];
  }
}
