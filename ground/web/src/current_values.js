// What a command form's fields are now, where the telemetry says: a form opens on the state the
// operator sees, so that changing one thing does not silently reset the others.
const MODES = 'tlm/modes/status';

const sources = {
  mode: {
    mode: (s) => s.enumName(MODES, 'mode', s.value(MODES, 'mode')),
    center_az_deg: (s) => s.value(MODES, 'center_az_deg'),
    amplitude_deg: (s) => s.value(MODES, 'amplitude_deg'),
    el_deg: (s) => s.value(MODES, 'el_request_deg'),
    az_deg: (s) => s.value('tlm/pointing/solution', 'az_deg'),
    // the status carries the peak rate sqrt(alpha A), not alpha itself
    accel_dps2: (s) => {
      const peak = s.value(MODES, 'peak_rate_dps');
      const amplitude = s.value(MODES, 'amplitude_deg');
      return amplitude > 0 && peak > 0 ? (peak * peak) / amplitude : undefined;
    },
  },
  pivot_mode: {
    mode: (s) => s.enumName('tlm/pivot/telemetry', 'mode', s.value('tlm/pivot/telemetry', 'mode')),
  },
};

export function currentValue(store, kind, field) {
  const source = sources[kind]?.[field];
  if (!source) return undefined;
  const value = source(store);
  return typeof value === 'number' && !Number.isFinite(value) ? undefined : value;
}
