/** A second origin for tests: serves the built app's files on another loopback port. */
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png', '.map': 'application/json',
};

/** The folder Playwright's webServer built (PW_OUT_DIR, else dist). */
export const builtAppDir = resolve(process.env.PW_OUT_DIR ?? 'dist');

/** Port 0 picks a free one. */
export async function serveBuiltApp(port = 0): Promise<{ origin: string; close: () => Promise<void> }> {
  const server: Server = createServer(async (request, response) => {
    const path = normalize(decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    try {
      const body = await readFile(join(builtAppDir, path.endsWith('/') ? `${path}index.html` : path));
      response.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end('not found');
    }
  });
  await new Promise<void>((done) => server.listen(port, '127.0.0.1', done));
  const { port: actual } = server.address() as { port: number };
  return { origin: `http://127.0.0.1:${actual}`, close: () => new Promise((done) => server.close(() => done())) };
}
