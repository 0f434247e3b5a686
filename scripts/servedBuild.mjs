// The app built into node_modules/.cache/<name>-dist and served with vite preview on a free
// port, for the scripts that draw figures from it. Returns its address and the preview
// process (null when `baseUrl` was given: the caller serves it).
import { spawn, execFileSync } from 'node:child_process';
import { createServer } from 'node:net';
import { resolve } from 'node:path';

export async function servedBuild(root, name, baseUrl = null) {
  if (baseUrl) return { baseUrl, preview: null };
  const vite = resolve(root, 'node_modules/.bin/vite');
  const buildDir = resolve(root, `node_modules/.cache/${name}-dist`);
  execFileSync(vite, ['build', '--outDir', buildDir, '--emptyOutDir', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  const port = await new Promise((done) => {
    const server = createServer().listen(0, '127.0.0.1', () => {
      const { port: free } = server.address();
      server.close(() => done(free));
    });
  });
  const preview = spawn(
    vite,
    ['preview', '--outDir', buildDir, '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
    {
      cwd: root,
      stdio: 'ignore',
    },
  );
  const address = `http://127.0.0.1:${port}/`;
  for (let k = 0; k < 100; k++) {
    try {
      if ((await fetch(address)).ok) break;
    } catch {}
    await new Promise((r) => setTimeout(r, 100));
  }
  return { baseUrl: address, preview };
}
