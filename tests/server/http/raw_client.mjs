// Raw-socket clients for the HTTP limit tests: send exact bytes, collect what
// comes back until the server closes (or a deadline), and open WebSockets by
// hand so that a test can stall in the middle of a frame as an attacker would.
import net from 'node:net';

// Sends `chunks` (strings or Buffers, `gapMs` apart) and resolves with
// {data, closed, ms}: everything received, whether the server closed, elapsed.
export function exchange(port, chunks, { timeoutMs = 5000, gapMs = 0, localAddress } = {}) {
  return new Promise((resolve) => {
    const t0 = Date.now();
    const s = net.connect({ port, host: '127.0.0.1', localAddress });
    const got = [];
    let done = false;
    const finish = (closed) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      s.destroy();
      resolve({ data: Buffer.concat(got).toString('latin1'), closed, ms: Date.now() - t0 });
    };
    const timer = setTimeout(() => finish(false), timeoutMs);
    s.on('data', (d) => got.push(d));
    s.on('end', () => finish(true));
    s.on('close', () => finish(true));
    s.on('error', () => finish(true));
    s.on('connect', async () => {
      for (const c of [].concat(chunks)) {
        if (s.destroyed) return;
        s.write(c);
        if (gapMs) await new Promise((r) => setTimeout(r, gapMs));
      }
    });
  });
}

// Splits a byte stream of HTTP/1.1 responses framed by Content-Length; the
// responses whose indexes are in `noBody` (answers to HEAD) carry no body.
export function parseResponses(text, noBody = []) {
  const out = [];
  let rest = text;
  while (rest.length) {
    const end = rest.indexOf('\r\n\r\n');
    if (end < 0) { out.push({ partial: rest }); break; }
    const [statusLine, ...lines] = rest.slice(0, end).split('\r\n');
    const headers = {};
    for (const l of lines) { const i = l.indexOf(':'); headers[l.slice(0, i).toLowerCase()] = l.slice(i + 1).trim(); }
    const len = noBody.includes(out.length) ? 0 : Number(headers['content-length'] || 0);
    out.push({ status: Number(statusLine.split(' ')[1]), statusLine, headers, body: rest.slice(end + 4, end + 4 + len) });
    rest = rest.slice(end + 4 + len);
  }
  return out;
}

// Opens a WebSocket on /ws by hand; resolves with the socket once the 101 came.
export function openRawWebSocket(port, { localAddress, path = '/ws' } = {}) {
  return new Promise((resolve, reject) => {
    const s = net.connect({ port, host: '127.0.0.1', localAddress });
    let head = '';
    s.on('error', reject);
    s.on('connect', () => s.write(`GET ${path} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nUpgrade: websocket\r\n` +
      'Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n'));
    const onData = (d) => {
      head += d.toString('latin1');
      if (!head.includes('\r\n\r\n')) return;
      s.off('data', onData);
      if (!head.startsWith('HTTP/1.1 101')) { s.destroy(); return reject(new Error(head.split('\r\n')[0])); }
      resolve(s);
    };
    s.on('data', onData);
  });
}

// The header of a masked client text frame (mask key 0) announcing `length` bytes.
export function textFrameHeader(length) {
  const h = Buffer.alloc(14);
  h[0] = 0x81;
  h[1] = 0x80 | 127;
  h.writeBigUInt64BE(BigInt(length), 2);
  return h;  // bytes 10..13: the mask key, zero, so the payload goes as is
}
