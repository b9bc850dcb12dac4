// The server's HTTP commands, each with the token. Returns {ok, status, body}; a refused token
// (403) is reported as such, never as a component's refusal.
import { token } from './token.js';

export async function post(path, body) {
  let response;
  try {
    response = await fetch(path, {
      method: 'POST',
      headers: { 'content-type': 'application/json', 'X-Gondola-Token': token() },
      body: JSON.stringify(body),
    });
  } catch (error) {
    return { ok: false, status: 0, body: { error: `no answer from the server: ${error.message}` } };
  }
  let parsed;
  try {
    parsed = await response.json();
  } catch {
    parsed = { error: `HTTP ${response.status} without a JSON body` };
  }
  return { ok: response.ok, status: response.status, body: parsed };
}

export const sendCommand = (body) => post('api/command', body);
export const acknowledgeAlarm = (id) => post('api/alarms/ack', { id });
export const acknowledgeAll = () => post('api/alarms/ack', { all: true });
