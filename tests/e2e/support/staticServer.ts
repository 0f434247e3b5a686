/**
 * A plain static file server for tests (node:http, not Vite): serves the built app's files
 * on another loopback port, at the root or in a subfolder, with the headers a host sends.
 */
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.png': 'image/png',
  '.map': 'application/json',
};

/** The folder Playwright's webServer built (PW_OUT_DIR, else dist). */
export const builtAppDir = resolve(process.env.PW_OUT_DIR ?? 'dist');

export interface ServeOptions {
  /** The subfolder the app lives in, e.g. '/courses/shading/' (default '/'). */
  under?: string;
  /** Extra headers for a file, by its path inside the app (e.g. 'assets/x-1a2b.js'). */
  headers?: (path: string) => Record<string, string>;
  /** The folder served, asked on each request (a test may swap builds); default builtAppDir. */
  root?: () => string;
}

export interface StaticServer {
  origin: string;
  /** Every request: its path and the status and content type answered. */
  requests: { path: string; status: number; type: string }[];
  close: () => Promise<void>;
}

/** Port 0 picks a free one. */
export async function serveBuiltApp(
  port = 0,
  { under = '/', headers, root = () => builtAppDir }: ServeOptions = {},
): Promise<StaticServer> {
  const requests: StaticServer['requests'] = [];
  const server: Server = createServer(
    (request, response) =>
      void (async () => {
        const pathname = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
        const answer = (status: number, type: string, body: Buffer | string, extra: Record<string, string> = {}) => {
          requests.push({ path: pathname, status, type });
          response.writeHead(status, { 'content-type': type, ...extra });
          response.end(body);
        };
        if (!pathname.startsWith(under)) return answer(404, 'text/plain', 'not found');
        const path = normalize(pathname.slice(under.length)).replace(/^(\.\.[/\\])+/, '');
        const file = path === '.' || path.endsWith('/') || path === '' ? join(path === '.' ? '' : path, 'index.html') : path;
        try {
          const body = await readFile(join(root(), file));
          answer(200, TYPES[extname(file)] ?? 'application/octet-stream', body, headers?.(file) ?? {});
        } catch {
          answer(404, 'text/plain', 'not found');
        }
      })(),
  );
  await new Promise<void>((done) => server.listen(port, '127.0.0.1', done));
  const { port: actual } = server.address() as { port: number };
  return { origin: `http://127.0.0.1:${actual}`, requests, close: () => new Promise((done) => server.close(() => done())) };
}
