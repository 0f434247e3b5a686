import { defineConfig } from '@playwright/test';

// The Node unit tests alone, without building or serving the app: `npm run test:unit`.
export default defineConfig({
  testDir: 'tests/unit',
  timeout: 120_000,
  workers: 1,
  reporter: [['list']],
});
