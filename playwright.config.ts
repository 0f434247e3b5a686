import { defineConfig } from '@playwright/test';
// Debian's Chromium where present and the SwiftShader flags: one list, shared with scripts/.
import { chromiumPath, swiftShaderArgs } from './scripts/chromium.mjs';

// PW_PORT and PW_OUT_DIR let several checkouts or sessions test side by side.
const port = Number(process.env.PW_PORT ?? 4173);
const outDir = process.env.PW_OUT_DIR ?? 'dist';

export default defineConfig({
  testDir: 'tests',
  timeout: 120_000,
  expect: { timeout: 30_000 },
  workers: 1, // SwiftShader already uses both cores
  retries: 0,
  reporter: [['list']],
  projects: [
    { name: 'unit', testDir: 'tests/unit' },
    {
      name: 'e2e',
      testDir: 'tests/e2e',
      use: {
        baseURL: `http://127.0.0.1:${port}/`,
        viewport: { width: 800, height: 600 },
        launchOptions: {
          executablePath: chromiumPath,
          args: swiftShaderArgs,
        },
      },
    },
  ],
  webServer: {
    command: `node_modules/.bin/vite build --outDir ${outDir} && node_modules/.bin/vite preview --outDir ${outDir} --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${port}/`,
    timeout: 180_000,
    reuseExistingServer: !process.env.CI,
  },
});
