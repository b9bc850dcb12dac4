// Number and time formatting shared by the panels.

export function fixed(value, digits = 2) {
  if (value === undefined || value === null || Number.isNaN(value)) return '—';
  if (typeof value !== 'number') return String(value);
  return value.toFixed(digits);
}

export function age(seconds) {
  if (seconds === undefined || seconds === null || !Number.isFinite(seconds)) return '—';
  if (seconds < 10) return `${seconds.toFixed(1)} s`;
  if (seconds < 120) return `${seconds.toFixed(0)} s`;
  if (seconds < 7200) return `${(seconds / 60).toFixed(0)} min`;
  return `${(seconds / 3600).toFixed(1)} h`;
}

export function clock(unixSeconds) {
  if (!Number.isFinite(unixSeconds)) return '—';
  return new Date(unixSeconds * 1000).toISOString().slice(11, 23);
}

export const SEVERITIES = ['diagnostic', 'info', 'warning', 'fatal'];

// Events may carry the IDL's number or its name; the page works with both.
export function severityLevel(severity) {
  if (typeof severity === 'number') return severity;
  const i = SEVERITIES.indexOf(String(severity).toLowerCase());
  return i < 0 ? 1 : i;
}
