// The WebSocket to the ground server (/ws, beside the page), reconnecting with a growing pause
// (1 s doubling to 8 s) so a restarted server is picked up without a reload.
export function connect(onMessage, onState) {
  let pause = 1000;
  const open = () => {
    const url = new URL('ws', window.location.href);
    url.protocol = url.protocol === 'https:' ? 'wss:' : 'ws:';
    url.search = '';
    const socket = new WebSocket(url);
    onState('connecting');
    socket.addEventListener('open', () => { pause = 1000; onState('connected'); });
    socket.addEventListener('message', (event) => {
      let message;
      try {
        message = JSON.parse(event.data);
      } catch {
        console.warn('ground: a message that is not JSON', event.data);
        return;
      }
      onMessage(message);
    });
    socket.addEventListener('close', () => {
      onState('disconnected');
      setTimeout(open, pause);
      pause = Math.min(pause * 2, 8000);
    });
  };
  open();
}
