// A WebSocket client for the integration tests and the load driver: queues
// what the server sends so a test can await the next message of a type.
import WebSocket from 'ws';

export class Client {
  static async connect(url) {
    const c = new Client(new WebSocket(url));
    await new Promise((resolve, reject) => { c.ws.once('open', resolve); c.ws.once('error', reject); });
    return c;
  }
  constructor(ws) {
    this.ws = ws; this.inbox = []; this.waiters = []; this.closed = null;
    ws.on('message', (data) => this.push(JSON.parse(data.toString())));
    ws.on('close', (code, reason) => { this.closed = { code, reason: reason.toString() }; this.push({ type: '_closed', code }); });
    ws.on('error', () => {});
  }
  push(msg) {
    const i = this.waiters.findIndex((w) => w.match(msg));
    if (i >= 0) { const [w] = this.waiters.splice(i, 1); clearTimeout(w.timer); w.resolve(msg); } else this.inbox.push(msg);
  }
  send(obj) { this.ws.send(typeof obj === 'string' ? obj : JSON.stringify(obj)); }
  sendRaw(buf, binary) { this.ws.send(buf, { binary }); }
  // The next message whose type is `type` (or any of them, for an array).
  next(type, timeoutMs = 5000) {
    const types = Array.isArray(type) ? type : [type];
    const match = (m) => !type || types.includes(m.type);
    const i = this.inbox.findIndex(match);
    if (i >= 0) return Promise.resolve(this.inbox.splice(i, 1)[0]);
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`no ${types} message within ${timeoutMs} ms; inbox: ${JSON.stringify(this.inbox)}`)), timeoutMs);
      this.waiters.push({ match, resolve, timer });
    });
  }
  close() { this.ws.close(); }
}
