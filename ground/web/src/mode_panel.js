// The observing mode as the modes component reports it (tlm/modes/status), with the pivot's and
// the elevation drive's own modes beside it.
import { valueList } from './value_list.js';
import { fixed } from './format.js';

const MODES = 'tlm/modes/status';
const PIVOT = 'tlm/pivot/telemetry';
const EL = 'tlm/el/status';

const enumOf = (topic, member) => (v, store) => String(store.enumName(topic, member, v));
const deg = (digits) => (v) => `${fixed(v, digits)}°`;

export function modePanel(container, bindings, store) {
  valueList(container, bindings, store, [
    { id: 'mode-name', label: 'mode', topic: MODES, member: 'mode', format: enumOf(MODES, 'mode') },
    { id: 'mode-region', label: 'region', topic: MODES, member: 'region', format: enumOf(MODES, 'region') },
    { id: 'mode-half-scans', label: 'half-scans', topic: MODES, member: 'half_scans', format: (v) => String(v) },
    { id: 'mode-el-steps', label: 'el steps', topic: MODES, member: 'el_steps', format: (v) => String(v) },
    { id: 'mode-el-request', label: 'el request', topic: MODES, member: 'el_request_deg', format: deg(3) },
    { id: 'mode-center', label: 'scan centre', topic: MODES, member: 'center_az_deg', format: deg(2) },
    { id: 'mode-amplitude', label: 'scan amplitude', topic: MODES, member: 'amplitude_deg', format: deg(2) },
    { id: 'mode-peak-rate', label: 'peak rate', topic: MODES, member: 'peak_rate_dps', format: (v) => `${fixed(v, 3)} °/s` },
    { id: 'mode-status', label: 'status', topic: MODES, member: 'status', format: (v) => v || '—' },
    { id: 'pivot-mode', label: 'pivot mode', topic: PIVOT, member: 'mode', format: enumOf(PIVOT, 'mode') },
    { id: 'pivot-fault', label: 'pivot fault', topic: PIVOT, member: 'fault', format: (v) => String(v) },
    { id: 'el-state', label: 'el drive', topic: EL, member: 'state', format: enumOf(EL, 'state') },
    { id: 'el-reason', label: 'el reason', topic: EL, member: 'reason', format: (v) => v || '—' },
  ]);
}
