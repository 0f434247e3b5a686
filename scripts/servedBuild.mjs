// The app built into node_modules/.cache/<name>-dist and served with vite preview on a free
// port, for the scripts that draw figures or measure from it. Returns its address and the
// preview process (null when `baseUrl` was given: the caller serves it), which the caller kills
// when done. buildApp and previewDir are its two halves, for a caller that builds without
// serving or serves a folder it did not build.
// Options: `buildArgs` more arguments to vite build, `stdio` the build's stdio, `tries` how
// many times 100 ms to wait for the server to answer.
import { spawn, execFileSync } from 'node:child_process';
import { createServer } from 'node:net';
import { resolve } from 'node:path';

/** What the bench scripts ask: no process lock, no build output on stdout (it is their report), 15 s for the server. */
export const BENCH_SERVE = { buildArgs: ['--bypass-lock'], stdio: ['ignore', 'ignore', 'inherit'], tries: 150 };

const viteBin = (root) => resolve(root, 'node_modules/.bin/vite');

/** The cache folder `name` builds into. */
export const cacheDist = (root, name) => resolve(root, `node_modules/.cache/${name}-dist`);

/** Builds the app into `outDir` (emptied first). */
export function buildApp(root, outDir, { buildArgs = [], stdio = 'inherit' } = {}) {
  execFileSync(viteBin(root), ['build', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'warn', ...buildArgs], { cwd: root, stdio });
}

/** Serves `dir` with vite preview on a free port, once it answers (or `tries` x 100 ms have passed). */
export async function previewDir(root, dir, { tries = 100 } = {}) {
  const port = await new Promise((done) => {
    const server = createServer().listen(0, '127.0.0.1', () => {
      const { port: free } = server.address();
      server.close(() => done(free));
    });
  });
  const preview = spawn(
    viteBin(root),
    ['preview', '--outDir', dir, '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
    {
      cwd: root,
      stdio: 'ignore',
    },
  );
  // a script that throws before its own finally (a failed browser launch, say) leaves no server behind
  process.once('exit', () => preview.kill());
  const address = `http://127.0.0.1:${port}/`;
  for (let k = 0; k < tries; k++) {
    try {
      if ((await fetch(address)).ok) break;
    } catch {}
    await new Promise((r) => setTimeout(r, 100));
  }
  return { baseUrl: address, preview };
}

export async function servedBuild(root, name, baseUrl = null, options = {}) {
  if (baseUrl) return { baseUrl, preview: null };
  const buildDir = cacheDist(root, name);
  buildApp(root, buildDir, options);
  return previewDir(root, buildDir, options);
}
