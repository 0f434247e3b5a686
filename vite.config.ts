import { build, defineConfig, type Plugin } from 'vite';
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { threeAnimationTreeShaking } from './scripts/vite/threeAnimationTreeShaking.ts';
import { threeWithoutXR } from './scripts/vite/threeWithoutXR.ts';
import { siteUrl } from './scripts/vite/siteUrl.ts';
import { serviceWorker } from './scripts/vite/serviceWorker.ts';
import { modeIndex } from './scripts/vite/modeIndex.ts';

// Every top-level .html file is a page of the app (index.html, report.html, ...).
const pages = Object.fromEntries(
  readdirSync(import.meta.dirname)
    .filter((file) => file.endsWith('.html'))
    .map((file) => [file.replace(/\.html$/, ''), resolve(import.meta.dirname, file)]),
);
const { index, ...otherPages } = pages;

/**
 * The app (index.html) is built on its own, the other pages (report, bench, floors, ...)
 * in a second build into the same folder: one build shares a module's code between all
 * pages, so three.js and the settings would carry what the report and the benches use
 * into the app's initial download (issue 14).
 */
const OTHER_PAGES = 'SHADING_OTHER_PAGES';
function otherPagesBuild(): Plugin {
  let outDir = '';
  return {
    name: 'shading:other-pages',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle() {
      if (process.env[OTHER_PAGES]) return;
      process.env[OTHER_PAGES] = '1';
      try {
        await build({ configFile: resolve(import.meta.dirname, 'vite.config.ts'), build: { outDir, emptyOutDir: false } });
      } finally {
        delete process.env[OTHER_PAGES];
      }
    },
  };
}

/** Built shaders without comments and indentation (lines kept: the preprocessor needs them). */
function compactGlsl(): Plugin {
  return {
    name: 'shading:compact-glsl',
    apply: 'build',
    enforce: 'pre',
    load(id) {
      const [file, query] = id.split('?');
      if (!file.endsWith('.glsl') || query !== 'raw') return null;
      const source = readFileSync(file, 'utf8')
        .replace(/\/\*[\s\S]*?\*\//g, '')
        .replace(/\/\/.*$/gm, '')
        .split('\n')
        .map((line) => line.trim())
        .filter((line) => line !== '')
        .join('\n');
      return `export default ${JSON.stringify(`${source}\n`)};`;
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [modeIndex(), otherPagesBuild(), compactGlsl(), threeAnimationTreeShaking(), threeWithoutXR(), siteUrl(), serviceWorker()],
  build: {
    target: 'es2022',
    // every browser with WebGL2 and module Workers preloads modules itself
    modulePreload: false,
    cssCodeSplit: false,
    sourcemap: true,
    rollupOptions: { input: process.env[OTHER_PAGES] ? otherPages : { index } },
  },
  worker: {
    format: 'es',
  },
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
});
