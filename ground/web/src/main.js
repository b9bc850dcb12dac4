// Wires the dashboard: the connection feeds the store; panels redraw on a few timers (plots at
// 4 Hz, values and tables at 4 Hz) rather than at every message, to stay light on a busy host.
import { TelemetryStore } from './telemetry_store.js';
import { ValueBindings } from './value_bindings.js';
import { connect } from './connection.js';
import { byId } from './dom.js';
import { initialToken, setToken, token } from './token.js';
import { modePanel } from './mode_panel.js';
import { skyPanel } from './sky_panel.js';
import { TimePlot } from './time_plot.js';
import { PhasePlot } from './phase_plot.js';
import { PlotView } from './plot_view.js';
import { TIME_PLOTS, PHASE_PLOT } from './plot_definitions.js';
import { renderHealth } from './health_panel.js';
import { trackProcessInstances } from './process_instances.js';
import { renderLimits } from './limits_panel.js';
import { initAlarms, renderAlarms } from './alarms_panel.js';
import { initEventLog, addEvent, renderEventLog } from './event_log.js';
import { buildCommandForms, refreshCommandForms } from './command_forms.js';
import { addServerEntry, addLocalEntry } from './command_log.js';

const REFRESH_MS = 250;

const store = new TelemetryStore();
const bindings = new ValueBindings(store);
const view = new PlotView(Number(byId('plot-window').value));

initialToken();
byId('token').value = token();
byId('token-form').addEventListener('submit', (event) => {
  event.preventDefault();
  setToken(byId('token').value.trim());
  refreshAll();
});

modePanel(byId('mode-values'), bindings, store);
skyPanel(byId('sky-values'), byId('extra-topics'), bindings, store);

const plotsContainer = byId('plots');
const plots = TIME_PLOTS.map((definition) => new TimePlot(plotsContainer, definition, store, view));
const phase = new PhasePlot(plotsContainer, PHASE_PLOT, store);
const drawPlots = () => { for (const p of plots) p.draw(); phase.draw(); };
byId('plot-window').addEventListener('change', (event) => view.setWindow(Number(event.target.value)));
byId('plot-live').addEventListener('click', () => view.goLive());
view.onChange(() => { byId('plot-live').dataset.live = String(view.live); drawPlots(); });

initAlarms(() => refreshAll());
byId('links-all').addEventListener('change', () => renderHealth(store));
initEventLog();

store.on('hello', () => buildCommandForms(store, addLocalAnswer));
store.on('event', (event) => addEvent(event));
store.on('command', (message) => addServerEntry(message.entry || message));
store.on('status', (status) => { trackProcessInstances(status); renderHealth(store); renderLimits(store); renderAlarms(store, refreshAll); });

function addLocalAnswer(answer) { if (answer.local) addLocalEntry(answer); }

function refreshAll() {
  bindings.refresh();
  renderHealth(store);
  renderLimits(store);
  renderAlarms(store, refreshAll);
  renderEventLog();
  refreshCommandForms(store);
}

connect((message) => store.accept(message), (state) => {
  const badge = byId('connection');
  badge.dataset.state = state;
  badge.textContent = state;
});

setInterval(refreshAll, REFRESH_MS);
setInterval(drawPlots, REFRESH_MS);
// for the browser test and for a curious operator: window.gondola.store in the console
window.gondola = { store, view };
