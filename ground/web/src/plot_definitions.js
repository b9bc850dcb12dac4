// Which plots the dashboard draws: each one topic's members against arrival time. A member the
// deployment does not publish is left out of its plot; a plot with none left says so.
export const TIME_PLOTS = [
  {
    id: 'plot-az-rate', title: 'az rate: requested vs measured', topic: 'tlm/az/telemetry', unit: '°/s',
    series: [{ member: 'rate_request_dps', label: 'requested', color: '#7aa2f7' }, { member: 'rate_measured_dps', label: 'measured', color: '#e0af68' }],
  },
  {
    id: 'plot-az-error', title: 'az rate error', topic: 'tlm/az/telemetry', unit: '°/s',
    series: [{ member: 'rate_error_dps', label: 'error', color: '#f7768e' }],
  },
  {
    id: 'plot-rw-speed', title: 'reaction wheel speed', topic: 'tlm/plant/truth', unit: '°/s',
    series: [{ member: 'rw_speed_dps', label: 'RW speed', color: '#9ece6a' }],
  },
  {
    id: 'plot-pivot-speed', title: 'pivot speed: requested vs measured', topic: 'tlm/plant/truth', unit: '°/s',
    series: [{ member: 'pivot_speed_request_dps', label: 'requested', color: '#7aa2f7' }, { member: 'pivot_speed_dps', label: 'measured', color: '#e0af68' }],
  },
  {
    id: 'plot-pivot-command', title: 'pivot command (DAC)', topic: 'tlm/pivot/telemetry', unit: 'counts',
    series: [{ member: 'dac_counts', label: 'DAC', color: '#bb9af7' }, { member: 'feedforward_term', label: 'feed-forward', color: '#7dcfff' }],
  },
  {
    id: 'plot-el', title: 'elevation: requested vs encoders', topic: 'tlm/el/status', unit: '°',
    series: [{ member: 'request_deg', label: 'requested', color: '#7aa2f7' }, { member: 'angle_deg', label: 'encoders', color: '#e0af68' }],
  },
];

// The scan in phase space: az rate against az about the scan centre (modes' centre_az_deg).
export const PHASE_PLOT = {
  id: 'plot-phase', title: 'scan phase space: az rate vs az − centre',
  sources: [
    { topic: 'tlm/pointing/solution', az: 'az_deg', rate: 'az_rate_dps', label: 'pointing solution', color: '#e0af68' },
    { topic: 'tlm/plant/truth', az: 'az_deg', rate: 'az_rate_dps', label: 'plant truth', color: '#9ece6a' },
  ],
  centre: { topic: 'tlm/modes/status', member: 'center_az_deg' },
  seconds: 120,
};
